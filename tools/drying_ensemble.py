#!/usr/bin/env python3
"""Dry one drying example with several buckling seeds and report the spread of its stage rows.

  drying_ensemble.py [--lmp LMP] [--np N] [--jobs J] [--example in.drying_sevencell]
                     [--seeds S1 S2 ...] [--var NAME VALUE ...] [--out DIR] [--csv FILE] [--check]

A drying stage of a cohesive cluster can end in one of several equilibria (doc/src/
Validation_plantcell.rst, "two equilibrium branches"): which one a run reaches depends on the
random wall perturbation that seeds the buckling (-var wall_seed of the drying examples) and on
the relaxation's knobs. A single run's row is then one sample; this tool runs the example once
per seed (each in its own folder under DIR, J runs at a time, N MPI ranks each) and prints per
stage the mean, standard deviation, minimum and maximum of A/A0, P/P0, R/R0, the gauge turgor and
the bulk area A_t/A_t0, with the steps and how many runs converged. --csv writes the same
statistics, one row per stage and column. --var passes input variables to every run (e.g.
--var stage_time 8.0 for short stages). --check exits 1 unless a repeated seed gives identical
rows (the runs are deterministic) and distinct seeds give distinct rows (the seed reaches the
run); give the seeds for it, e.g. --seeds 1 1 2.
"""
import argparse
import concurrent.futures
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests"))
from drying_examples import REPO, read_table, run_example  # noqa: E402

COLUMNS = ("A/A0", "P/P0", "R/R0", "turgor", "A_t/A_t0")


def statistics(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, sd, min(values), max(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time")
    ap.add_argument("--example", default="in.drying_sevencell")
    ap.add_argument("--seeds", type=int, nargs="+", default=[20261214, 11, 22, 33])
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    ap.add_argument("--out", default=os.path.join(REPO, "build", "drying_ensemble"))
    ap.add_argument("--csv", help="write the statistics to this file")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    lmp = os.path.abspath(args.lmp)
    if not os.path.exists(lmp):
        print(f"drying_ensemble: {lmp} does not exist (build first, or give --lmp)")
        return 2
    if any(s <= 0 for s in args.seeds):
        print("drying_ensemble: the seeds must be positive integers (displace_atoms random)")
        return 2

    mpirun = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.np)] if args.np > 1 else []

    def run_seed(k):
        """the stage CSV of run k (its own folder, wall seed args.seeds[k])"""
        out = os.path.join(os.path.abspath(args.out), f"run{k}_seed{args.seeds[k]}")
        variables = [("wall_seed", str(args.seeds[k]))] + [tuple(v) for v in args.var]
        return run_example(mpirun + [lmp], args.example, out, variables=variables)[0]

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        paths = list(pool.map(run_seed, range(len(args.seeds))))
    tables = [read_table(p) for p in paths]
    header = tables[0][0]
    col = {name: header.index(name) for name in header}
    stages = min(len(rows) for _, rows in tables)

    print(f"{args.example}: {len(args.seeds)} runs (wall seeds {' '.join(map(str, args.seeds))}), "
          f"{args.np} rank(s) each; per stage: mean +- sd [min, max]")
    out_rows = []
    for s in range(stages):
        rows = [t[1][s] for t in tables]
        x = rows[0][col["x"]]
        steps = [int(r[col["steps"]]) for r in rows]
        converged = sum(int(r[col["converged"]]) for r in rows)
        parts = []
        for name in COLUMNS:
            mean, sd, lo, hi = statistics([r[col[name]] for r in rows])
            out_rows.append({"stage": s + 1, "x": x, "column": name, "mean": mean, "sd": sd,
                             "min": lo, "max": hi, "runs": len(rows), "converged": converged})
            parts.append(f"{name} {mean:.5g} +- {sd:.2g} [{lo:.5g}, {hi:.5g}]")
        print(f"x = {x:g}: " + "; ".join(parts) + f"; steps {min(steps)}-{max(steps)}, "
              f"{converged}/{len(rows)} converged")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(out_rows[0]))
            writer.writeheader()
            writer.writerows(out_rows)

    if not args.check:
        return 0
    ok = True
    groups = {}
    for seed, (_, rows) in zip(args.seeds, tables):
        groups.setdefault(seed, []).append(rows)
    data_columns = [col[name] for name in COLUMNS]
    def rows_of(rows):
        return [[r[c] for c in data_columns] for r in rows]
    for seed, runs in groups.items():
        if any(rows_of(r) != rows_of(runs[0]) for r in runs[1:]):
            print(f"check: seed {seed} run twice gave different rows")
            ok = False
    firsts = [rows_of(runs[0]) for runs in groups.values()]
    if len(firsts) > 1 and all(f == firsts[0] for f in firsts[1:]):
        print("check: distinct seeds gave identical rows (the seed does not reach the run)")
        ok = False
    print("check: ok" if ok else "check: FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
