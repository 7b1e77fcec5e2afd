#!/usr/bin/env python3
"""Run the drying examples and compare their stage tables (the CSV of fix plantcell/drying).

Used by the CTest tests of tests/integration.cmake (the list of examples is kept there, in
PLANTCELL_DRYING_EXAMPLES); nothing here names an example or a column except `walltime`, which
is a measured time and never compared.

  drying_examples.py run --lmp LMP [--plugin SO] --out DIR [--var NAME VALUE] in.EXAMPLE ...
      runs each example in DIR/<example>/examples/<folder>/ (the repository's other examples/
      folders and top-level folders such as potentials/ are linked beside it, so the example's
      relative paths ../common and ../../potentials resolve) and copies the one CSV it wrote to
      DIR/<example>.csv. With --plugin, the run is `plugin load SO` + `include <example>`.
  drying_examples.py compare [--rtol R] [--ignore COL] A.csv B.csv | DIR_A DIR_B in.EXAMPLE ...
      compares two stage tables column by column (matched by header name); every column's
      difference is taken relative to that column's largest magnitude over both tables (so a
      turgor that passes through 0 kPa is compared at its scale); exit 1 if one exceeds R or the
      tables differ in rows or columns.
  drying_examples.py python --lib DIR --out DIR [--rtol R] [--python PY] [--example in.EXAMPLE]
      runs examples/python/drying.py and compares the stage table it read through the library
      interface (stages_python.csv) with the CSV the fix wrote in the same run; checks its plot.
  drying_examples.py run ... --reference RTOL [--against DIR]  also compares each CSV with the CSV
      of the same name beside the example in the repository (its committed reference rows, if
      there is one), or in DIR. An lmp path that does not exist: exit 77 (CTest: skipped).
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIME_COLUMNS = ("walltime",)


def read_table(path):
    """(header, rows) of a stage CSV; '#' lines are comments; values as floats."""
    with open(path) as f:
        lines = [line for line in f if line.strip() and not line.startswith("#")]
    reader = csv.reader(lines)
    header = [h.strip() for h in next(reader)]
    rows = [[float(v) for v in row] for row in reader]
    for row in rows:
        if len(row) != len(header):
            raise ValueError(f"{path}: a row has {len(row)} values for {len(header)} columns")
    return header, rows


def compare_tables(a, b, rtol, ignore=TIME_COLUMNS, label=""):
    """Print the column-wise differences of two tables; return (ok, largest relative difference)."""
    ha, ra = read_table(a)
    hb, rb = read_table(b)
    ok = True
    if set(ha) != set(hb):
        print(f"{label}columns differ: only in {a}: {sorted(set(ha) - set(hb))}, "
              f"only in {b}: {sorted(set(hb) - set(ha))}")
        ok = False
    if len(ra) != len(rb):
        print(f"{label}{len(ra)} rows in {a}, {len(rb)} in {b}")
        ok = False
    worst, worst_col = 0.0, None
    for name in ha:
        if name not in hb or name in ignore:
            continue
        ia, ib = ha.index(name), hb.index(name)
        va = [r[ia] for r in ra[:len(rb)]]
        vb = [r[ib] for r in rb[:len(ra)]]
        scale = max([abs(v) for v in va + vb] + [0.0])
        diff = max([abs(x - y) for x, y in zip(va, vb)] + [0.0])
        rel = diff / scale if scale > 0 else 0.0
        if rel > worst:
            worst, worst_col = rel, name
        if rel > rtol:
            print(f"{label}column {name}: largest difference {diff:.6g} = {rel:.3g} of the "
                  f"column's largest magnitude {scale:.6g} (tolerance {rtol:g})")
            ok = False
    print(f"{label}{len(ra)} rows x {len(ha)} columns; largest relative difference "
          f"{worst:.3g}" + (f" (column {worst_col})" if worst_col else "") +
          f"; tolerance {rtol:g}: {'ok' if ok else 'FAILED'}")
    return ok, worst


def example_path(name):
    """An example given as a path, or as a file name under examples/*/."""
    if os.path.exists(name):
        return os.path.abspath(name)
    for folder in sorted(os.listdir(os.path.join(REPO, "examples"))):
        p = os.path.join(REPO, "examples", folder, name)
        if os.path.isfile(p):
            return p
    raise FileNotFoundError(f"no example {name} under {REPO}/examples")


def stem(example):
    return os.path.basename(example).replace("in.", "", 1)


def example_folder(example, top):
    """(the example's path, a fresh folder to run it in): TOP/examples/<its folder>/, with the
    repository's other examples/ folders and top-level folders linked beside it, so that the
    example's relative paths (../common, ../../potentials) resolve."""
    src = example_path(example)
    folder = os.path.basename(os.path.dirname(src))
    shutil.rmtree(top, ignore_errors=True)
    cwd = os.path.join(top, "examples", folder)
    os.makedirs(cwd)
    for entry in os.listdir(REPO):
        if entry not in ("examples", "build") and not entry.startswith("."):
            os.symlink(os.path.join(REPO, entry), os.path.join(top, entry))
    for entry in os.listdir(os.path.join(REPO, "examples")):
        if entry != folder:
            os.symlink(os.path.join(REPO, "examples", entry), os.path.join(top, "examples", entry))
    return src, cwd


def run_example(lmp, example, out, plugin=None, variables=()):
    """Run one example in a fresh folder; return (path of the CSV it wrote, wall time in s)."""
    src, cwd = example_folder(example, os.path.join(out, stem(example_path(example))))
    # a relative lmp path is taken from the caller's folder, not the run folder
    lmp = [os.path.abspath(w) if os.sep in w and os.path.exists(w) else w for w in lmp]
    cmd = lmp + ["-log", "log.lammps", "-screen", "none"]
    if plugin:
        with open(os.path.join(cwd, "in.plugin"), "w") as f:
            f.write(f"plugin load {os.path.abspath(plugin)}\ninclude {src}\n")
        cmd += ["-in", "in.plugin"]
    else:
        cmd += ["-in", src]
    for name, value in variables:
        cmd += ["-var", name, value]
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=cwd)
    seconds = time.time() - t0
    if proc.returncode != 0:
        log = os.path.join(cwd, "log.lammps")
        tail = open(log).read()[-3000:] if os.path.exists(log) else "(no log)"
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}) in {cwd}:\n{tail}")
    csvs = sorted(f for f in os.listdir(cwd) if f.endswith(".csv"))
    if len(csvs) != 1:
        raise RuntimeError(f"{src} wrote {len(csvs)} CSV files in {cwd} (expected one): {csvs}")
    dest = os.path.join(out, stem(src) + ".csv")
    shutil.copyfile(os.path.join(cwd, csvs[0]), dest)
    return dest, seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--lmp", required=True, help="lmp command (split at spaces)")
    r.add_argument("--plugin", help="plugin .so to load before the example")
    r.add_argument("--out", required=True)
    r.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    r.add_argument("--reference", type=float, metavar="RTOL",
                   help="compare with the committed CSV beside each example (or in --against)")
    r.add_argument("--against", metavar="DIR", help="the reference CSVs are DIR/<example>.csv")
    r.add_argument("examples", nargs="+")
    p = sub.add_parser("python")
    p.add_argument("--lib", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--rtol", type=float, default=1e-9)
    p.add_argument("--python", default=sys.executable)
    p.add_argument("--example", help="the example drying.py runs (its default if not given)")
    c = sub.add_parser("compare")
    c.add_argument("--rtol", type=float, default=0.0)
    c.add_argument("--ignore", action="append", default=list(TIME_COLUMNS))
    c.add_argument("paths", nargs="+", help="A.csv B.csv, or DIR_A DIR_B in.EXAMPLE ...")
    args = ap.parse_args()

    if args.cmd == "run":
        lmp = args.lmp.split()
        if os.sep in lmp[0] and not os.path.exists(lmp[0]):
            print(f"{lmp[0]} does not exist (its build was skipped?): skipped")
            return 77
        os.makedirs(args.out, exist_ok=True)
        ok = True
        for ex in args.examples:
            path, seconds = run_example(args.lmp.split(), ex, args.out, args.plugin, args.var)
            _, rows = read_table(path)
            print(f"{os.path.basename(ex)}: {len(rows)} stage rows in {seconds:.1f} s -> {path}")
            ref = os.path.join(args.against or os.path.dirname(example_path(ex)), os.path.basename(path))
            if args.reference is not None and (os.path.exists(ref) or args.against):
                what = f"against {ref}" if args.against else f"against the committed {os.path.relpath(ref, REPO)}"
                ok &= compare_tables(path, ref, args.reference, label=f"  {what}: ")[0]
        return 0 if ok else 1
    if args.cmd == "python":
        shutil.rmtree(args.out, ignore_errors=True)
        script = os.path.join(REPO, "examples", "python", "drying.py")
        t0 = time.time()
        extra = ["--example", example_path(args.example)] if args.example else []
        subprocess.run([args.python, script, "--lib", args.lib, "--out", args.out] + extra, check=True)
        print(f"drying.py ran in {time.time() - t0:.1f} s")
        own = os.path.join(args.out, "stages_python.csv")
        fix = [f for f in sorted(os.listdir(args.out)) if f.endswith(".csv") and f != "stages_python.csv"]
        if len(fix) != 1:
            print(f"expected one CSV of the fix in {args.out}, found {fix}")
            return 1
        ok = compare_tables(own, os.path.join(args.out, fix[0]), args.rtol, label="stages_python.csv "
                            f"against the fix's {fix[0]}: ")[0]
        png = os.path.join(args.out, "drying.png")
        with open(png, "rb") as f:
            head = f.read(8)
        size = os.path.getsize(png)
        print(f"drying.png: {size} bytes")
        return 0 if ok and head == b"\x89PNG\r\n\x1a\n" and size > 10000 else 1
    if len(args.paths) == 2:
        pairs = [tuple(args.paths)]
    else:
        pairs = [(os.path.join(args.paths[0], stem(e) + ".csv"),
                  os.path.join(args.paths[1], stem(e) + ".csv")) for e in args.paths[2:]]
    ok = True
    for a, b in pairs:
        ok &= compare_tables(a, b, args.rtol, tuple(args.ignore), f"{os.path.basename(a)}: ")[0]
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
