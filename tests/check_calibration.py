#!/usr/bin/python3
"""The headline result of the calibrated drying examples, from their stage tables:

  check_calibration.py DIR      DIR holds drying_sevencell.csv and drying_unitcell.csv (the rows
                                that the examples:drying_rows fixture wrote, full schedules)

Asserted: every stage of both converged; the cohesive seven cells within 5 % of the seed's
Table 2 seven-cell column on every entry (A/A0, D/D0, P/P0, R/R0 at x = 0.8 to 0.2); the unit
cell within 2 % of our seven cells on A/A0, P/P0 and R/R0 and within 10 kPa on the gauge turgor
at every stage. Prints each comparison; exit 1 if one fails.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
from bench_drying import METRICS, SEED_SEVEN  # noqa: E402  (the seed's Table 2)


def rows(path):
    with open(path) as f:
        return {round(float(r["x"]), 6): r for r in
                csv.DictReader(line for line in f if not line.startswith("#"))}


def main():
    folder = sys.argv[1]
    seven = rows(os.path.join(folder, "drying_sevencell.csv"))
    unit = rows(os.path.join(folder, "drying_unitcell.csv"))
    failures = []

    def check(ok, text):
        print(("  ok   " if ok else "  FAIL ") + text)
        if not ok:
            failures.append(text)

    for name, table in (("seven cells", seven), ("unit cell", unit)):
        for x, r in sorted(table.items(), reverse=True):
            check(float(r["converged"]) == 1.0, f"{name} x = {x}: converged ({int(float(r['steps']))} steps)")
    for x, target in sorted(SEED_SEVEN.items(), reverse=True):
        if x == 1.0:
            continue
        for metric, t in zip(METRICS, target):
            err = 100.0 * (float(seven[x][metric]) - t) / t
            check(abs(err) <= 5.0, f"seven cells x = {x} {metric} {float(seven[x][metric]):.4f} "
                  f"against Table 2 {t:.4f}: {err:+.2f} % (5 %)")
    for x in sorted(seven, reverse=True):
        for metric in ("A/A0", "P/P0", "R/R0"):
            a, b = float(seven[x][metric]), float(unit[x][metric])
            err = 100.0 * (b - a) / a
            check(abs(err) <= 2.0, f"unit cell x = {x} {metric} {b:.4f} against seven cells {a:.4f}: "
                  f"{err:+.2f} % (2 %)")
        a, b = float(seven[x]["turgor"]), float(unit[x]["turgor"])
        check(abs(b - a) <= 10.0, f"unit cell x = {x} turgor {b:.1f} against seven cells {a:.1f} kPa: "
              f"{b - a:+.1f} kPa (10 kPa)")
    print(f"{len(failures)} failed" if failures else "calibrated drying: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
