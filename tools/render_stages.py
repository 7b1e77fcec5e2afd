#!/usr/bin/env python3
"""Render a drying run's dump to PNG, one panel per stage (like Figure 4 of the unit-cell paper):
each cell's wall ring drawn as a closed line in its own colour, its fluid as points, and the
middle-lamella links (bonds between cells) as short black lines.

  render_stages.py --run DUMP STAGES.csv DATA [--run ...] --out PNG [--title TEXT]
                   [--labels A,B] [--fluid-every N] [--window all|XLO,XHI,YLO,YHI ...]
  render_stages.py --run DUMP - DATA --frames 0,-1 --out PNG

One row of panels per --run. DUMP: a text dump with columns id mol type x y (dump custom, as the
drying examples write). STAGES.csv: the fix plantcell/drying table; each stage is drawn at the
last dump frame at or before its end step (the steps column summed). DATA: the write_data file of
the same atoms, atom_style hybrid angle sph as in the examples (its bonds: those within a cell
are the wall ring, those between cells the middle-lamella links). Prints, per panel, the number
of cells and lamella links and the longest link. --window (one per --run, in order): draw only
that rectangle of the row's scene (e.g. a corner of a large tissue, as a second row of the same
run); "all" is the whole scene.
Needs matplotlib (Debian's python3-matplotlib).
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def read_frames(path, wanted=None):
    """Yield (step, {id: (mol, type, x, y)}) for each frame (only the wanted steps if given)."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(4):
                f.readline()
            header = f.readline().split()[2:]
            col = {name: k for k, name in enumerate(header)}
            if wanted is not None and step not in wanted:
                for _ in range(n):
                    f.readline()
                continue
            atoms = {}
            for _ in range(n):
                v = f.readline().split()
                atoms[int(v[col["id"]])] = (int(v[col["mol"]]), int(v[col["type"]]),
                                            float(v[col["x"]]), float(v[col["y"]]))
            yield step, atoms


def frame_steps(path):
    steps = []
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                steps.append(int(next(f)))
    return steps


def read_bonds(path):
    """(ring bonds, lamella bonds) as lists of (id1, id2), told apart by the cells of their atoms
    (the Atoms section's molecule column)."""
    mol, bonds, section = {}, [], None
    with open(path) as f:
        for line in f:
            s = line.split("#")[0].strip()
            if not s:
                continue
            if s in ("Atoms", "Bonds", "Velocities", "Angles", "Masses") or s.endswith("Coeffs"):
                section = s
                continue
            v = s.split()
            if section == "Atoms" and len(v) >= 3:
                mol[int(v[0])] = int(v[5]) if len(v) > 8 else int(v[1])
            elif section == "Bonds" and len(v) == 4:
                bonds.append((int(v[2]), int(v[3])))
    ring = [b for b in bonds if mol.get(b[0]) == mol.get(b[1])]
    lamella = [b for b in bonds if mol.get(b[0]) != mol.get(b[1])]
    return ring, lamella


def stage_steps(csv_path, first_step):
    with open(csv_path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    ends, total = [], first_step
    for r in rows:
        total += int(float(r["steps"]))
        ends.append((float(r["x"]), total))
    return ends


def draw(ax, atoms, ring, lamella, fluid_every, title):
    cmap = plt.get_cmap("tab10")
    walls = {}
    for a, b in ring:
        if a in atoms and b in atoms:    # (a --window keeps whole cells only)
            walls.setdefault(atoms[a][0], set()).update((a, b))
    for m, ids in walls.items():
        ids = sorted(ids)
        xs = [atoms[i][2] for i in ids] + [atoms[ids[0]][2]]
        ys = [atoms[i][3] for i in ids] + [atoms[ids[0]][3]]
        ax.plot(xs, ys, "-", lw=1.0, color=cmap((m - 1) % 10))
    wall_ids = set().union(*walls.values()) if walls else set()
    fluid = [v for i, v in sorted(atoms.items()) if i not in wall_ids][::fluid_every]
    ax.scatter([v[2] for v in fluid], [v[3] for v in fluid], s=0.3,
               c=[cmap((v[0] - 1) % 10) for v in fluid], alpha=0.35, linewidths=0)
    segs = [((atoms[a][2], atoms[a][3]), (atoms[b][2], atoms[b][3])) for a, b in lamella
            if a in atoms and b in atoms]
    ax.add_collection(LineCollection(segs, colors="k", linewidths=0.8))
    longest = max((math.dist(p, q) for p, q in segs), default=0.0)
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return longest, len(walls)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", nargs=3, action="append", required=True, metavar=("DUMP", "CSV", "DATA"))
    p.add_argument("--labels", default="", help="comma-separated row labels")
    p.add_argument("--out", required=True)
    p.add_argument("--frames", help="comma-separated frame indices instead of the stages (e.g. 0,-1)")
    p.add_argument("--title", default="")
    p.add_argument("--fluid-every", type=int, default=1, help="draw every Nth fluid particle")
    p.add_argument("--dpi", type=int, default=130)
    p.add_argument("--window", action="append", default=[],
                   help="per --run: all or XLO,XHI,YLO,YHI (distance units)")
    args = p.parse_args()
    windows = [None if w == "all" else [float(v) for v in w.split(",")] for w in args.window]
    if len(windows) > len(args.run) or any(w is not None and len(w) != 4 for w in windows):
        sys.exit("render_stages: --window takes all or XLO,XHI,YLO,YHI, at most one per --run")
    windows += [None] * (len(args.run) - len(windows))

    labels = args.labels.split(",") if args.labels else [""] * len(args.run)
    rows = []
    for dump, csv_path, data in args.run:
        steps = frame_steps(dump)
        if not steps:
            sys.exit(f"render_stages: no frames in {dump}")
        if args.frames:
            panels = [(f"step {steps[int(k)]}", steps[int(k)]) for k in args.frames.split(",")]
        else:
            panels = [(f"x = {x:g}", max(s for s in steps if s <= end))
                      for x, end in stage_steps(csv_path, steps[0])]
        rows.append((dump, data, panels, windows[len(rows)]))
    ncols = max(len(p) for _, _, p, _ in rows)
    fig, axes = plt.subplots(len(rows), ncols, figsize=(3.2 * ncols, 3.4 * len(rows)), squeeze=False)
    for r, (dump, data, panels, window) in enumerate(rows):
        ring, lamella = read_bonds(data)
        frames = dict(read_frames(dump, {s for _, s in panels}))
        if window:    # the cells with a wall particle in the window
            for step, atoms in frames.items():
                inside = {a[0] for a in atoms.values() if window[0] <= a[2] <= window[1]
                          and window[2] <= a[3] <= window[3]}
                frames[step] = {i: a for i, a in atoms.items() if a[0] in inside}
        for c, (label, step) in enumerate(panels):
            title = f"{labels[r]}, {label}" if labels[r] else label
            longest, ncells = draw(axes[r][c], frames[step], ring, lamella, args.fluid_every, title)
            print(f"{title}: step {step}, {ncells} cells, {len(lamella)} lamella links, longest "
                  f"{longest:.3f} (distance units)")
        # one frame of reference per row: the window, or its first panel's extent
        x0, x1 = window[:2] if window else axes[r][0].get_xlim()
        y0, y1 = window[2:] if window else axes[r][0].get_ylim()
        for c in range(ncols):
            if c >= len(panels):
                axes[r][c].axis("off")
                continue
            axes[r][c].set_xlim(x0, x1)
            axes[r][c].set_ylim(y0, y1)
    if args.title:
        fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print(f"render_stages: wrote {args.out}")


if __name__ == "__main__":
    main()
