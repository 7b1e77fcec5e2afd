#!/usr/bin/env python3
"""Cost at tissue scale: time per cell and step, memory per particle, 1 vs 2 MPI ranks.

    tools/bench_tissue.py [--steps N] [--mode fn|verlet] [--lmp PATH] [--quick]

Runs examples/tissue/in.tissue (turgid periodic tissues, full physics) for tissues of real cells
(8, 100 and 728 cells) and of unit cells (4, 16 and 100 unit cells = 28, 112 and 700 real cells),
N steps each on 1 rank, and the largest of each on 2 ranks. Reads LAMMPS's loop time and the
per-rank memory, and prints a markdown table. --quick runs only the two smallest sizes.
A 1 cm x 1 cm tissue projection uses the measured time per real cell and step.
"""
import argparse
import os
import re
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIZES = [("single", 4, 2), ("single", 10, 10), ("single", 28, 26),
         ("unit", 2, 2), ("unit", 4, 4), ("unit", 10, 10)]


def run(lmp, cells, nx, ny, steps, mode, nprocs):
    cmd = [lmp, "-in", "in.tissue", "-var", "cells", cells, "-var", "nx", str(nx), "-var", "ny",
           str(ny), "-var", "nsteps", str(steps), "-var", "neighbor_mode", mode, "-log", "none"]
    if nprocs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    out = subprocess.run(cmd, cwd=os.path.join(REPO, "examples", "tissue"), capture_output=True,
                         text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"{cells} {nx}x{ny} failed:\n{out.stdout[-3000:]}\n{out.stderr[-2000:]}")
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms",
                       out.stdout)
    loop, nsteps, atoms = [(float(a), int(b), int(c)) for a, b, c in loops if int(b) > 0][-1]
    mem = [float(m) for m in re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = "
                                        r"[0-9.]+ \| ([0-9.]+) \|", out.stdout)]
    return loop, nsteps, atoms, max(mem) * nprocs if mem else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--mode", default="fn")
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    sizes = [s for s in SIZES if not args.quick or s[1] * s[2] <= 16]
    print("| tissue | real cells | atoms | ranks | steps | loop (s) | us per real cell and step "
          "| MB per 1000 atoms |")
    print("|---|---|---|---|---|---|---|---|")
    per_cell = {}
    for cells, nx, ny in sizes:
        largest = (cells, nx, ny) == max((s for s in sizes if s[0] == cells), key=lambda s: s[1] * s[2])
        for nprocs in ([1, 2] if largest else [1]):
            loop, nsteps, atoms, mem = run(args.lmp, cells, nx, ny, args.steps, args.mode, nprocs)
            real = nx * ny * (7 if cells == "unit" else 1)
            cost = 1e6 * loop / nsteps / real
            per_cell[(cells, nx * ny, nprocs)] = cost
            print(f"| {cells} {nx}x{ny} | {real} | {atoms} | {nprocs} | {nsteps} | {loop:.3f} "
                  f"| {cost:.2f} | {1000 * mem / atoms:.3f} |")
    # 1 cm x 1 cm of tissue: cells of 20,000 um^2 -> 5000 cells
    for cells in ("single", "unit"):
        keys = [k for k in per_cell if k[0] == cells and k[2] == 1]
        if keys:
            big = max(keys, key=lambda k: k[1])
            print(f"projection, 1 cm^2 = 5000 real cells, {cells} cells, 1 rank: "
                  f"{per_cell[big] * 5000 * 1e-6:.3f} s per step")


if __name__ == "__main__":
    main()
