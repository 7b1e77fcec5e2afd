#!/usr/bin/env python3
"""Per-step cost of the four neighbor modes (aps, cll, verlet, fn) on the same scenes, in one run.

    tools/bench_neighbor.py [--steps N] [--np P] [--lmp PATH] [--scenes sevencell unitcell]

Runs examples/<scene>/in.<scene> (unitcell: in.unitcell_turgid) with -var neighbor_mode MODE -var nsteps N and reads LAMMPS's
timing breakdown (Loop time, Pair, Neigh, Comm, Modify). Prints a markdown table with the time per
step, the Neigh share and the ratios against APS and against the binned Verlet list, and checks
that every mode ends with the same cell metrics (the modes must agree, not only run).
"""
import argparse
import os
import re
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODES = ["aps", "cll", "verlet", "fn"]
# the turgid input of a scene whose in.<scene> is not turgid (examples/unitcell/in.unitcell dries)
TURGID_INPUT = {"unitcell": "in.unitcell_turgid"}


def run(lmp, scene, mode, steps, nprocs):
    folder = os.path.join(REPO, "examples", scene)
    cmd = [lmp, "-in", TURGID_INPUT.get(scene, "in." + scene), "-var", "neighbor_mode", mode, "-var", "nsteps", str(steps),
           "-log", "none", "-echo", "none"]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    out = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"{scene}/{mode} failed:\n{out.stdout[-3000:]}\n{out.stderr[-2000:]}")
    text = out.stdout
    # the main run is the last one with steps (inputs may do a "run 0" first)
    loops = [m for m in re.finditer(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps "
                                    r"with (\d+) atoms", text) if int(m.group(3)) > 0]
    loop = loops[-1]
    text_of_run = text[loop.start():]
    parts = {}
    for name in ["Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other"]:
        m = re.search(r"^%s\s+\|\s+([0-9.eE+-]+)" % name, text_of_run, re.M)
        parts[name] = float(m.group(1)) if m else 0.0
    # the last thermo line: step and the cell metrics
    rows = [l.split() for l in text.splitlines() if re.match(r"^\s+\d+\s", l)]
    last = rows[-1] if rows else []
    return {"loop": float(loop.group(1)), "steps": int(loop.group(3)), "atoms": int(loop.group(4)),
            "parts": parts, "last": last}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    ap.add_argument("--scenes", nargs="+", default=["sevencell", "unitcell"])
    args = ap.parse_args()

    print(f"| scene | atoms | mode | steps | loop time (s) | us/step | Neigh % | Pair % "
          f"| vs APS | vs Verlet |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    status = 0
    for scene in args.scenes:
        results = {m: run(args.lmp, scene, m, args.steps, args.np) for m in MODES}
        aps, verlet = results["aps"]["loop"], results["verlet"]["loop"]
        for m in MODES:
            r = results[m]
            per_step = 1e6 * r["loop"] / max(r["steps"], 1)
            print(f"| {scene} | {r['atoms']} | {m} | {r['steps']} | {r['loop']:.3f} | {per_step:.0f} "
                  f"| {100 * r['parts']['Neigh'] / r['loop']:.2f} | {100 * r['parts']['Pair'] / r['loop']:.1f} "
                  f"| {aps / r['loop']:.2f}x | {verlet / r['loop']:.2f}x |")
        # the modes must give the same final thermo line (metrics to 6 digits)
        reference = results["verlet"]["last"]
        for m in MODES:
            got = results[m]["last"]
            same = len(got) == len(reference) and all(
                abs(float(a) - float(b)) <= 1e-6 * max(1.0, abs(float(b))) for a, b in zip(got, reference))
            if not same:
                print(f"MISMATCH {scene}/{m}: {' '.join(got)} vs verlet {' '.join(reference)}")
                status = 1
    sys.exit(status)


if __name__ == "__main__":
    main()
