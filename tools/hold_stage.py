#!/usr/bin/env python3
"""Hold a drying stage: is the state the stage ended in an equilibrium that stays?

  hold_stage.py [--lmp LMP] [--np N] [--example in.drying_unitcell] [--schedule "1.0 0.8 0.6"]
                [--steps N] [--every N] [--var NAME VALUE ...] [--out DIR]
                [--check] [--turgor-tol KPA] [--shape-tol F]

The convergence test of fix plantcell/drying (force residual and mean-area change between
checks) accepts a state where the forces are small. A buckled wall can have such states that
are not minima (saddles: a symmetric buckling pattern that a slower, lower mode takes over);
the test cannot tell them from a minimum, since near a saddle the forces are small too. This
tool runs the example with its schedule ending at the stage to examine (--schedule, passed as
-var drying "schedule ..."), then goes on for --steps more steps with the same relaxation and
the same laws (no more drying), and prints the cells' mean area, roundness, elongation, mean
fluid pressure (its change is the change of the gauge turgor) and the largest force component
every --every steps. At the end it prints the drift from the stage's end to the end of the hold.
A state that stays is an equilibrium of the relaxation; one that leaves was not (the rows the
stage reported are then a transient). --check exits 1 if the turgor moved by more than
--turgor-tol kPa or the area, roundness or elongation by more than --shape-tol (relative).
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests"))
from drying_examples import REPO, example_folder  # noqa: E402

HOLD_INPUT = """include         {example}
# hold the last stage: the same laws and relaxation, no more drying (tools/hold_stage.py)
print           "hold_stage: begin"
thermo_style    custom step c_cell[1] c_cell[4] c_cell[5] c_cell[14] fmax
thermo_modify   format float %.10g
thermo          {every}
run             {steps}
print           "hold_stage: end"
"""
NAMES = ("area", "roundness", "elongation", "pressure", "fmax")


def read_hold(log):
    """the thermo rows (step, area, roundness, elongation, pressure, fmax) of the hold run"""
    rows, inside = [], False
    for line in open(log):
        if line.startswith("hold_stage: begin"):
            inside = True
        elif line.startswith("hold_stage: end"):
            break
        elif inside:
            words = line.split()
            if len(words) == 6:
                try:
                    rows.append([int(words[0])] + [float(w) for w in words[1:]])
                except ValueError:
                    pass
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    ap.add_argument("--np", type=int, default=1, help="MPI ranks")
    ap.add_argument("--example", default="in.drying_unitcell")
    ap.add_argument("--schedule", help='the schedule up to the stage to hold, e.g. "1.0 0.8 0.6" '
                    "(default: the example's)")
    ap.add_argument("--steps", type=int, default=40000, help="steps of the hold")
    ap.add_argument("--every", type=int, default=2000, help="steps between printed rows")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    ap.add_argument("--out", default=os.path.join(REPO, "build", "hold_stage"))
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--turgor-tol", type=float, default=2.0, help="kPa (default 2)")
    ap.add_argument("--shape-tol", type=float, default=5e-3, help="relative (default 5e-3)")
    args = ap.parse_args()
    lmp = os.path.abspath(args.lmp)
    if not os.path.exists(lmp):
        print(f"hold_stage: {lmp} does not exist (build first, or give --lmp)")
        return 2
    if args.steps <= 0 or args.every <= 0:
        print("hold_stage: --steps and --every must be positive")
        return 2

    src, cwd = example_folder(args.example, args.out)
    with open(os.path.join(cwd, "in.hold"), "w") as f:
        f.write(HOLD_INPUT.format(example=src, steps=args.steps, every=args.every))
    mpirun = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.np)] if args.np > 1 else []
    cmd = mpirun + [lmp, "-log", "log.lammps", "-screen", "none", "-in", "in.hold"]
    variables = list(args.var)
    if args.schedule:
        extra = [v for n, v in variables if n == "drying"]
        variables = [(n, v) for n, v in variables if n != "drying"]
        variables.append(("drying", " ".join(extra + [f"schedule {args.schedule}"])))
    for name, value in variables:
        cmd += ["-var", name, value]
    if subprocess.run(cmd, cwd=cwd).returncode != 0:
        log = os.path.join(cwd, "log.lammps")
        print(open(log).read()[-3000:] if os.path.exists(log) else "(no log)")
        print(f"hold_stage: {' '.join(cmd)} failed in {cwd}")
        return 2
    rows = read_hold(os.path.join(cwd, "log.lammps"))
    if len(rows) < 2:
        print(f"hold_stage: no thermo rows of the hold in {cwd}/log.lammps")
        return 2

    print(f"hold_stage: {os.path.basename(src)}, schedule {args.schedule or '(the example)'}, "
          f"hold of {args.steps} steps from step {rows[0][0]} (folder {cwd})")
    print(f"{'step':>8} " + " ".join(f"{n:>14}" for n in NAMES))
    for r in rows:
        print(f"{r[0]:>8} " + " ".join(f"{v:>14.7g}" for v in r[1:]))
    first, last = rows[0], rows[-1]
    shape = {n: last[k + 1] / first[k + 1] - 1.0 for k, n in enumerate(NAMES[:3])}
    turgor = last[4] - first[4]
    print("drift over the hold: " + ", ".join(f"{n} {100 * d:+.3f} %" for n, d in shape.items())
          + f", turgor {turgor:+.2f} (pressure units)")
    if args.check:
        bad = [f"{n} {100 * d:+.3f} %" for n, d in shape.items() if abs(d) > args.shape_tol]
        if abs(turgor) > args.turgor_tol:
            bad.append(f"turgor {turgor:+.2f}")
        if bad:
            print("hold_stage: the stage's state did not stay: " + ", ".join(bad))
            return 1
        print("hold_stage: the stage's state stayed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
