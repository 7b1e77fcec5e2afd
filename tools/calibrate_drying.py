#!/usr/bin/python3
"""Calibrate the drying scenes' laws: a grid of input variables, one LAMMPS run per point.

Scenes (examples/drying/in.drying_<scene>) and their references:
  singlecell  the seed's Table 2 "seven cells" column (DESIGN section 6)
  sevencell   the seed's Table 2 "seven cells" column
  unitcell    OUR seven-cell result: the stage CSV of examples/drying/in.drying_sevencell
              (--reference, default examples/drying/drying_sevencell.csv), so the unit cell is
              calibrated as an aggregate of our cluster, not of the seed's.
Every grid point runs the scene once (one run at a time, serial; the seven-cell scene with the
binned Verlet list, never APS), reads the stage CSV that fix plantcell/drying writes and reports
the relative error of A/A0, D/D0, P/P0, R/R0 at X/X0 = 0.8, 0.6, 0.4, 0.2.

Objective (the targets are "within 5 % on every entry"): the largest absolute relative error over
the fitted metrics of the four dried stages; the rms is printed too and breaks ties.
Fitted metrics: singlecell A, P, R (the documented calibration of that scene; D is fixed by A);
sevencell and unitcell A, D, P, R. Compute plantcell/cell's D is the equivalent diameter
sqrt(4A/pi), so D/D0 = sqrt(A/A0); the seed's D (a Feret diameter) equals sqrt(A/A0) down to
x = 0.4 but not at 0.2 (0.8301 against sqrt(0.6091) = 0.7805), so both are within 5 % there only
for A/A0 in [0.622, 0.640].

Results (14 Dec 2026, with fix plantcell/integrate, fix plantcell/drying virial_correction yes and
pair_style plantcell/sph wall_pressure mirror, the default; the example defaults come from these
grids; tables in doc/src/fix_plantcell_drying.rst "Calibration" and
doc/src/Validation_plantcell.rst). Largest error of each grid point, in the order of the grid
(the last --var varies fastest); every run at dt 0.0055 us (unit cell 0.007 us), stages of 16 us
(single cell 40 us), the built-in turgor of the inputs (relaxes to 187 kPa):
  sevencell   --var solids 0.47 0.49 --var contraction 0.17 0.18: 4.94, 6.45, 6.61, 8.14 %;
              --var solids 0.46 0.48 --var contraction 0.16 0.165: 5.02, 5.04, 4.32, 5.02 %;
              --var solids 0.475 0.485 --var contraction 0.155 0.16: 4.29, 4.31, 4.94, 4.89 %:
              chosen s 0.48, c 0.16 (largest error 4.32 %, A/A0 at 0.2; s 0.475, c 0.155 is
              0.03 % better); --var adhesion 0.0 2.0e6: 4.38, 4.32 %
  unitcell    --var solids 0.48 0.50 --var contraction 0.14 0.15: 1.33, 1.39, 1.41, 2.90 %;
              --var solids 0.48 0.49 --var contraction 0.135 0.145: 2.08, 1.36, 0.95, 1.32 %;
              --var solids 0.48 --var contraction 0.14 --var t_bend 2.5 3.5: 1.34, 1.32 %:
              chosen s 0.49, c 0.135, t_bend 3 um (largest error 0.95 %, R/R0 at 0.2)
  singlecell  --var solids 0.48 0.50 --var contraction 0.15 0.16: 4.33, 4.36, 6.60, 6.51 %:
              chosen s 0.48, c 0.16, the seven-cell laws (largest error of A, P, R 4.36 %,
              A/A0 at 0.6; rms 2.65 %)
23 Dec 2026, the examples' stop force_tol 3e-4 (stable states; the unit cell's dried stages at 3e-3
were buckled saddles), 480 us caps, the unit cell's wall_inertia 24 (t_bend/12)^3 (dt 0.0184 us):
  unitcell    --reference: the seven cells at the same stop; --var t_bend 16 16.5 17 17.5 18:
              1.30, 1.42, 1.52, 0.92, 1.03 x allowance: chosen t_bend 17.5 um (largest 1.83 %,
              R/R0 at 0.2, and 3.6 kPa at 0.6); the built-in turgor 225 kPa kept
Earlier calibrations, with the wall particles' own pressure (wall_pressure own): at dt 0.002 us
and the built-in turgor 187 kPa, singlecell s 0.50, c 0.16 (--var solids 0.48 0.50 --var
contraction 0.16 0.17: rms 2.80, 2.80, 2.60, 2.81 %); sevencell s 0.49, c 0.17 (4.67 %; from
s 0.52, c 0.16 at 6.45 % and the grid --var solids 0.50 0.52 --var contraction 0.17 0.18: 5.04,
6.67, 6.86, 8.41 %; --var gamma 1500 1000 at s 0.50, c 0.17: 4.85, 4.76 %); unitcell s 0.50,
c 0.15, t_bend 3 um (0.95 %); with those laws at the final time step and turgor: 4.36, 4.64,
1.74 %. First calibration (fix sph, no virial correction): singlecell s 0.50, c 0.16 (rms
2.7 %); sevencell s 0.52, c 0.16 (4.64 %; adhesion 0 and 2e6 fJ: 4.66, 4.64 %); unitcell s 0.53,
c 0.15, t_bend 4 um (1.51 %).

Since 18 Dec 2026 the drying laws are fix plantcell/drying keywords, no longer input variables:
a gridded NAME that is a keyword of the fix (solids, contraction, stiffening, thickness, ramp,
ke_tol, area_tol, max_steps, every, virial_correction) reaches the input as -var drying
"NAME VALUE ..." (appended to the fix, it overrides the input's value); any other NAME is an
index variable of the input (turgor, dt, stage_time, resolution, rings, neighbor_mode; unitcell
also nwall). The wall (t_w, t_bend), adhesion and damping (gamma) of the results above are
written in the inputs now: to grid them, copy the input and make them index variables.

Usage: tools/calibrate_drying.py [--scene sevencell] [--var NAME V1 V2 ...]... [--max-steps N]
                                 [--keep DIR]
  e.g. tools/calibrate_drying.py --scene sevencell --var solids 0.5 0.52 --var contraction 0.16
Without --var: one run with the input's defaults (one evaluation of the objective). Every run
is made in a scratch folder (--keep DIR: in DIR, kept), so the committed stage CSVs of
examples/drying stay as they are.
"""
import argparse
import csv
import itertools
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(REPO, "examples", "drying")
SEED_SEVEN_CELLS = {    # seed Table 2: x -> (A/A0, D/D0, P/P0, R/R0)
    0.8: (0.9363, 0.9676, 0.9731, 0.9885),
    0.6: (0.8594, 0.9270, 0.9403, 0.9720),
    0.4: (0.7251, 0.8516, 0.9027, 0.8900),
    0.2: (0.6091, 0.8301, 0.8811, 0.8876),
}
NAMES = ("A/A0", "D/D0", "P/P0", "R/R0")
# fix plantcell/drying keywords (one value each): passed as -var drying "keyword value ..."
DRYING_KEYWORDS = {"solids", "contraction", "stiffening", "thickness", "ramp", "ke_tol",
                   "area_tol", "max_steps", "every", "virial_correction"}
FITTED = {"singlecell": ("A/A0", "P/P0", "R/R0"), "sevencell": NAMES, "unitcell": ("A/A0", "P/P0", "R/R0")}
# unitcell: the gauge turgor is in the objective too, as the absolute difference (kPa) over this
# allowance, beside the relative errors over theirs (the targets: 2 % and 10 kPa at every stage)
UNIT_RELATIVE, UNIT_TURGOR_KPA = 0.02, 10.0


def read_rows(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return {round(float(r["x"]), 6): r for r in rows}


def reference(scene, path):
    """x -> the reference metrics (NAMES), and for the unit cell x -> the reference turgor"""
    if scene != "unitcell":
        return SEED_SEVEN_CELLS, {}
    rows = read_rows(path)
    return ({x: tuple(float(rows[x][n]) for n in NAMES) for x in SEED_SEVEN_CELLS},
            {x: float(rows[x]["turgor"]) for x in rows})


def lammps_args(scene, variables, max_steps):
    """the command line of one run: input variables as -var NAME VALUE, the fix's keywords
    gathered into -var drying"""
    args = ["-in", os.path.join(EXAMPLE, f"in.drying_{scene}"), "-log", "log.lammps",
            "-screen", "none", "-var", "common", os.path.join(REPO, "examples", "common"),
            "-var", "potentials", os.path.join(REPO, "potentials")]
    keywords = []
    for k, v in variables.items():
        if k in DRYING_KEYWORDS:
            keywords += [k, str(v)]
        else:
            args += ["-var", k, str(v)]
    if max_steps is not None:
        keywords += ["max_steps", str(max_steps)]
    if keywords:
        args += ["-var", "drying", " ".join(keywords)]
    return args


def index_variables(scene):
    """the names an input takes from the command line: its index variables (and its includes')"""
    names = set()
    paths = [os.path.join(EXAMPLE, f"in.drying_{scene}")]
    common = os.path.join(REPO, "examples", "common")
    paths += [os.path.join(common, f) for f in sorted(os.listdir(common))]
    for path in paths:
        with open(path) as f:
            for line in f:
                words = line.split()
                if len(words) >= 3 and words[0] == "variable" and words[2] == "index":
                    names.add(words[1])
    return names


def run(lmp, scene, variables, max_steps, keep=None):
    folder = keep or tempfile.mkdtemp(prefix=f"calibrate_{scene}_")
    os.makedirs(folder, exist_ok=True)
    start = time.time()
    try:
        proc = subprocess.run([lmp] + lammps_args(scene, variables, max_steps), cwd=folder,
                              capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            log = os.path.join(folder, "log.lammps")
            tail = open(log).read().splitlines()[-10:] if os.path.exists(log) else []
            sys.exit(f"run {variables} failed ({proc.returncode}):\n" + "\n".join(tail)
                     + proc.stderr[-2000:])
        return read_rows(os.path.join(folder, f"drying_{scene}.csv")), time.time() - start
    finally:
        if not keep:
            shutil.rmtree(folder, ignore_errors=True)


def errors(rows, ref):
    return {(x, n): (float(rows[x][n]) - t) / t for x, target in ref.items()
            for n, t in zip(NAMES, target)}


def objective(err, fitted, turgor_diff):
    """(worst, rms): over the fitted relative errors; with turgor differences (unit cell) both
    in units of their allowances (1 = on the target)"""
    e = [abs(v) for (x, n), v in err.items() if n in fitted]
    if turgor_diff:
        e = [v / UNIT_RELATIVE for v in e] + [abs(d) / UNIT_TURGOR_KPA for d in turgor_diff.values()]
    return max(e), math.sqrt(sum(v * v for v in e) / len(e))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", choices=sorted(FITTED), default="singlecell")
    p.add_argument("--var", nargs="+", action="append", default=[], metavar=("NAME", "V"),
                   help="input variable and its grid values (repeatable)")
    p.add_argument("--max-steps", type=int, default=None,
                   help="step cap per stage (default: the input's)")
    p.add_argument("--reference", default=os.path.join(EXAMPLE, "drying_sevencell.csv"),
                   help="unitcell: our seven-cell stage CSV")
    p.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    p.add_argument("--keep", default=None, metavar="DIR",
                   help="run in DIR and keep its outputs (log, CSV, dump; the last point's)")
    a = p.parse_args()
    ref, ref_turgor = reference(a.scene, a.reference)
    fitted = FITTED[a.scene]
    names = [v[0] for v in a.var]
    known = index_variables(a.scene) - {"drying"}
    unknown = [n for n in names if n not in DRYING_KEYWORDS and n not in known]
    if unknown:
        # LAMMPS would define them and never read them: the grid would vary nothing
        p.error(f"in.drying_{a.scene} has no input variable or fix keyword {', '.join(unknown)} "
                f"(fix keywords: {', '.join(sorted(DRYING_KEYWORDS))}; index variables: "
                f"{', '.join(sorted(known))})")
    grids = [v[1:] for v in a.var]
    best = None
    for point in itertools.product(*grids):
        variables = dict(zip(names, point))
        rows, seconds = run(a.lmp, a.scene, variables, a.max_steps, a.keep)
        err = errors(rows, ref)
        turgor_diff = {x: float(rows[x]["turgor"]) - t for x, t in ref_turgor.items() if x in rows}
        worst, rms = objective(err, fitted, turgor_diff)
        label = " ".join(f"{k} {v}" for k, v in variables.items()) or "defaults"
        scale = "x allowance" if turgor_diff else "%"
        factor = 1.0 if turgor_diff else 100.0
        print(f"{label}: max {factor * worst:.2f} {scale}, rms {factor * rms:.2f} ({seconds:.0f} s)  "
              + " ".join(f"{n}@{x}:{100 * err[(x, n)]:+.1f}%" for x in ref for n in NAMES)
              + "".join(f" turgor@{x}:{d:+.1f}kPa" for x, d in turgor_diff.items()),
              flush=True)
        if best is None or (worst, rms) < best[0]:
            best = ((worst, rms), label, rows, err)
    (worst, rms), label, rows, err = best
    unit = "x allowance (2 %, 10 kPa)" if ref_turgor else "%"
    factor = 1.0 if ref_turgor else 100.0
    print(f"\nbest: {label}, max {factor * worst:.2f} {unit}, rms {factor * rms:.2f}")
    print("x    " + "  ".join(f"{n:>7}     ref  err%" for n in NAMES)
          + "  turgor consist leaks dmin neigh steps conv")
    for x, target in ref.items():
        r = rows[x]
        print(f"{x:.1f}  " + "  ".join(f"{float(r[n]):7.4f} {t:7.4f} {100 * err[(x, n)]:+5.1f}"
                                      for n, t in zip(NAMES, target))
              + f"  {float(r['turgor']):6.1f} {float(r['consistency']):+7.3f} "
              f"{int(float(r['leaks']))} {float(r['dmin/spacing']):.3f} "
              f"{int(float(r['neigh_max']))} {int(float(r['steps']))} "
              f"{int(float(r['converged']))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
