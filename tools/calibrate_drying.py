#!/usr/bin/python3
"""Calibrate the single cell's drying laws against the seed's Table 2 "seven cells" column.

Runs examples/drying/in.drying_singlecell (one run at a time, each about 12 s on one core) for
every point of a coarse grid of (solids fraction s, wall contraction c), reads the stage CSV that
fix plantcell/drying writes, and reports the relative error of every entry A/A0, D/D0, P/P0, R/R0
at X/X0 = 0.8, 0.6, 0.4, 0.2 against DESIGN section 6.

Objective: the root mean square of the 12 relative errors of A/A0, P/P0 and R/R0 (the targets the
laws can move). D/D0 is reported but not fitted: compute plantcell/cell's D is the equivalent
diameter sqrt(4A/pi), so D/D0 = sqrt(A/A0) is fixed by A; the seed's D is a Feret diameter, which
exceeds sqrt(4A/pi) once the wall wrinkles.

Fixed physics of the runs (why: doc/src/fix_plantcell_drying.rst, "Calibration"):
  Wendland C2 kernel (the cubic spline pairs up under the background pressure), background
  pressure 200 kPa with the same ambient pressure on the walls, damping gamma 3000 pg/us (the
  wall must be able to buckle within a stage), wall perturbation 0.1 um (buckling seed), 20
  increments per stage, plane strain.

Result (14 Dec 2026, `tools/calibrate_drying.py --solids 0.50 0.58 --contraction 0.12 0.16`,
48 s): rms 4.20 % (0.50, 0.12), 2.73 % (0.50, 0.16), 4.10 % (0.58, 0.12), 4.97 % (0.58, 0.16);
chosen s = 0.5, c = 0.16, the example's defaults. Largest errors there: R/R0 -5.3 % and D/D0
-5.1 % at x = 0.2, A/A0 -5.1 % at x = 0.6; every other entry within 2.7 %. Table in
doc/src/fix_plantcell_drying.rst ("Calibration of the single cell").

Usage: tools/calibrate_drying.py [--solids 0.5 0.54] [--contraction 0.1 0.14] [--max-steps N]
"""
import argparse
import csv
import math
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(REPO, "examples", "drying")
SEVEN_CELLS = {    # seed Table 2: x -> (A/A0, D/D0, P/P0, R/R0)
    0.8: (0.9363, 0.9676, 0.9731, 0.9885),
    0.6: (0.8594, 0.9270, 0.9403, 0.9720),
    0.4: (0.7251, 0.8516, 0.9027, 0.8900),
    0.2: (0.6091, 0.8301, 0.8811, 0.8876),
}
NAMES = ("A/A0", "D/D0", "P/P0", "R/R0")
FITTED = ("A/A0", "P/P0", "R/R0")
FIXED = {"kernel": "wendland", "p_background": "200.0", "gamma": "3000.0", "perturb": "0.1",
         "ramp": "20"}


def run(lmp, solids, contraction, max_steps, csv_name):
    args = [lmp, "-in", "in.drying_singlecell", "-log", "none", "-screen", "none",
            "-var", "solids", str(solids), "-var", "contraction", str(contraction),
            "-var", "max_steps", str(max_steps)]
    for k, v in FIXED.items():
        args += ["-var", k, v]
    subprocess.run(args, cwd=EXAMPLE, check=True)
    with open(os.path.join(EXAMPLE, csv_name)) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return {round(float(r["x"]), 6): r for r in rows}


def errors(rows):
    err = {}
    for x, target in SEVEN_CELLS.items():
        r = rows[x]
        for name, t in zip(NAMES, target):
            err[(x, name)] = (float(r[name]) - t) / t
    return err


def objective(err):
    fitted = [e for (x, name), e in err.items() if name in FITTED]
    return math.sqrt(sum(e * e for e in fitted) / len(fitted))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--solids", type=float, nargs="+", default=[0.50, 0.58])
    p.add_argument("--contraction", type=float, nargs="+", default=[0.12, 0.16])
    p.add_argument("--max-steps", type=int, default=20000)
    p.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    a = p.parse_args()
    best = None
    for s in a.solids:
        for c in a.contraction:
            rows = run(a.lmp, s, c, a.max_steps, "drying_singlecell.csv")
            err = errors(rows)
            obj = objective(err)
            print(f"s = {s:.3f} c = {c:.3f}: rms error (A, P, R) {100 * obj:.2f} %  "
                  + " ".join(f"{n}@{x}:{100 * err[(x, n)]:+.1f}%" for x in SEVEN_CELLS
                             for n in NAMES), flush=True)
            if best is None or obj < best[0]:
                best = (obj, s, c, rows, err)
    obj, s, c, rows, err = best
    print(f"\nbest: solids {s} contraction {c}, rms error {100 * obj:.2f} %")
    print("x    " + "  ".join(f"{n:>7} seed    err%" for n in NAMES)
          + "  turgor consist leaks dmin neigh steps")
    for x, target in SEVEN_CELLS.items():
        r = rows[x]
        print(f"{x:.1f}  " + "  ".join(f"{float(r[n]):7.4f} {t:.4f} {100 * err[(x, n)]:+5.1f}"
                                      for n, t in zip(NAMES, target))
              + f"  {float(r['turgor']):6.1f} {float(r['consistency']):+7.3f} "
              f"{int(float(r['leaks']))} {float(r['dmin/spacing']):.3f} "
              f"{int(float(r['neigh_max']))} {int(float(r['steps']))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
