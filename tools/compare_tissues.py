#!/usr/bin/python3
"""Dry a patch of real cells and the patch of unit cells of about the same area, one after the
other in one invocation (same ranks, same machine), and compare them stage by stage.

  tools/compare_tissues.py [--np 2] [--out build/compare_tissues] [--lmp PATH]
  tools/compare_tissues.py --reuse DIR      tabulate and plot the runs already in DIR

Runs examples/tissue/in.drying_tissue_cells (127 real cells, 6 rings) and
in.drying_tissue_unitcells (19 unit cells = 133 real cells, 2 rings) in DIR/cells and
DIR/unitcells, then writes DIR/compare_tissues.md (the side-by-side table: bulk area A_t/A_t0,
porosity, mean cell A/A0 and R/R0, the unit-cell patch's error against the real-cell patch,
steps, converged flags, broken links, wall times and the cost ratio) and DIR/compare_tissues.png
(the four quantities against x). The target of the tissue issue: the unit-cell patch within 5 %
of the real-cell patch on A_t/A_t0 at every stage, at least 4 x cheaper. Needs matplotlib
(Debian's python3-matplotlib) for the plot.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TISSUES = {"cells": "in.drying_tissue_cells", "unitcells": "in.drying_tissue_unitcells"}
LABELS = {"cells": "127 real cells", "unitcells": "19 unit cells (133 real cells)"}
QUANTITIES = [("A_t/A_t0", "bulk area A_t/A_t0"), ("porosity", "porosity"),
              ("A/A0", "mean cell A/A0"), ("R/R0", "mean cell R/R0")]


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def run(kind, folder, lmp, nprocs):
    os.makedirs(folder, exist_ok=True)
    example = os.path.join(REPO, "examples", "tissue", TISSUES[kind])
    cmd = [lmp, "-in", example, "-log", "log.lammps", "-screen", "none",
           "-var", "common", os.path.join(REPO, "examples", "common"),
           "-var", "potentials", os.path.join(REPO, "potentials"),
           "-var", "drying_inputs", os.path.join(REPO, "examples", "drying")]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    start = time.time()
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, check=False)
    seconds = time.time() - start
    if proc.returncode != 0:
        sys.exit(f"compare_tissues: {kind} failed ({proc.returncode}):\n{proc.stdout[-2000:]}"
                 f"\n{proc.stderr[-2000:]}")
    with open(os.path.join(folder, "seconds"), "w") as f:
        f.write(f"{seconds:.1f}\n")


def wall_seconds(folder):
    path = os.path.join(folder, "seconds")
    if os.path.exists(path):
        return float(open(path).read())
    log = open(os.path.join(folder, "log.lammps")).read()
    h, m, s = re.findall(r"Total wall time: (\d+):(\d+):(\d+)", log)[-1]
    return 3600 * int(h) + 60 * int(m) + int(s)


def table(out):
    data = {k: rows(os.path.join(out, k, f"drying_tissue_{k}.csv")) for k in TISSUES}
    secs = {k: wall_seconds(os.path.join(out, k)) for k in TISSUES}
    lines = ["| x | " + " | ".join(f"{q} cells | unit | err %" for q, _ in QUANTITIES)
             + " | steps cells/unit | converged | broken |",
             "|---" * (1 + 3 * len(QUANTITIES) + 3) + "|"]
    worst = 0.0
    for a, b in zip(data["cells"], data["unitcells"]):
        cells = []
        for q, _ in QUANTITIES:
            va, vb = float(a[q]), float(b[q])
            err = 100.0 * (vb - va) / va if va else 0.0
            if q == "A_t/A_t0":
                worst = max(worst, abs(err))
            cells.append(f"{va:.4f} | {vb:.4f} | {err:+.2f}")
        lines.append(f"| {float(a['x']):g} | " + " | ".join(cells) +
                     f" | {int(float(a['steps']))}/{int(float(b['steps']))} | "
                     f"{int(float(a['converged']))}/{int(float(b['converged']))} | "
                     f"{int(float(a['broken']))}/{int(float(b['broken']))} |")
    lines.append("")
    lines.append(f"Largest error of A_t/A_t0: {worst:.2f} % (target 5 %). Wall time: real cells "
                 f"{secs['cells']:.0f} s, unit cells {secs['unitcells']:.0f} s, ratio "
                 f"{secs['cells'] / secs['unitcells']:.2f} (target 4).")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "compare_tissues.md"), "w") as f:
        f.write(text)
    print(text)
    return data


def plot(out, data):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(QUANTITIES), figsize=(15, 3.4))
    for ax, (q, title) in zip(axes, QUANTITIES):
        for kind, style in (("cells", "k-o"), ("unitcells", "r--s")):
            xs = [float(r["x"]) for r in data[kind]]
            ax.plot(xs, [float(r[q]) for r in data[kind]], style, ms=4, label=LABELS[kind])
        ax.set_xlabel("X/X0")
        ax.set_title(title, fontsize=10)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out, "compare_tissues.png")
    fig.savefig(path, dpi=120)
    print(f"compare_tissues: wrote {path}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--np", type=int, default=2, help="MPI ranks of both runs")
    p.add_argument("--out", default=os.path.join(REPO, "build", "compare_tissues"))
    p.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    p.add_argument("--reuse", metavar="DIR", help="tabulate the runs in DIR/cells, DIR/unitcells")
    a = p.parse_args()
    out = a.reuse or a.out
    if not a.reuse:
        for kind in TISSUES:
            run(kind, os.path.join(out, kind), os.path.abspath(a.lmp), a.np)
    plot(out, table(out))


if __name__ == "__main__":
    main()
