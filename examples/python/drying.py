#!/usr/bin/python3
"""USER-PLANTCELL from Python: run a drying example through Debian's python3-lammps, read the
stage table of fix plantcell/drying with numpy and plot it with matplotlib.

    /usr/bin/python3 examples/python/drying.py                 # the unit cell, output in ./drying_python
    /usr/bin/python3 examples/python/drying.py --example examples/drying/in.drying_singlecell \
        --out /tmp/single --lib build/lammps

Needs the Debian packages python3-lammps, python3-numpy and python3-matplotlib (tools/install-deps.sh
installs them) and this repository's shared library build/lammps/liblammps.so (tools/build.sh).
Use Debian's /usr/bin/python3 (a python3 of pyenv, conda or a venv does not see Debian's modules).

How the module finds our library: python3-lammps (LAMMPS 29 Sep 2021, the version we build against)
loads `liblammps.so` by name through the dynamic loader. Debian 12 ships that name only in
liblammps-dev, and Debian's library lacks SPH and USER-PLANTCELL anyway, so the loader must find
ours first: LD_LIBRARY_PATH=<build>/lammps. This script sets it itself (it re-executes itself once
with --lib, default <repo>/build/lammps, put in front of LD_LIBRARY_PATH), so
`LD_LIBRARY_PATH=build/lammps /usr/bin/python3 -c "from lammps import lammps; lammps()"` is the
whole recipe for your own scripts. The module checks that the library's version equals its own.

Output (in --out): log.lammps, the fix's own CSV and dump, the data file, stages_python.csv (the
stage table as read through the library interface, full precision, same header as the fix's CSV)
and drying.png (A/A0, D/D0, P/P0, R/R0 and turgor in kPa against the moisture ratio x = X/X0).
The CTest test python:drying checks that stages_python.csv equals the fix's CSV.
"""
import argparse
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def ensure_library(libdir):
    """Re-execute once with libdir in front of LD_LIBRARY_PATH (the loader reads it at start)."""
    libdir = os.path.abspath(libdir)
    if not os.path.exists(os.path.join(libdir, "liblammps.so")):
        sys.exit(f"drying.py: no liblammps.so in {libdir}: build it (tools/build.sh) or give --lib")
    paths = os.environ.get("LD_LIBRARY_PATH", "").split(":")
    if paths[0] != libdir:
        os.environ["LD_LIBRARY_PATH"] = ":".join([libdir] + [p for p in paths if p])
        os.execv(sys.executable, [sys.executable] + sys.argv)


def run_folder(example, out):
    """The example runs in out/examples/<its folder>/, with the repository's other examples/
    folders and potentials/ linked beside it, so that its relative paths (../common,
    ../../potentials) resolve and nothing is written into the repository."""
    folder = os.path.basename(os.path.dirname(example))
    cwd = os.path.join(out, "examples", folder)
    os.makedirs(cwd, exist_ok=True)
    links = [(os.path.join(REPO, "examples", e), os.path.join(out, "examples", e))
             for e in os.listdir(os.path.join(REPO, "examples")) if e != folder]
    links.append((os.path.join(REPO, "potentials"), os.path.join(out, "potentials")))
    for src, dst in links:
        if not os.path.lexists(dst):
            os.symlink(src, dst)
    return cwd


def stage_table(lmp, fix_id):
    """The fix's global array (one row per finished stage) as a numpy array."""
    import numpy as np
    from lammps import LMP_SIZE_COLS, LMP_SIZE_ROWS, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY
    nrows = lmp.extract_fix(fix_id, LMP_STYLE_GLOBAL, LMP_SIZE_ROWS, 0, 0)
    ncols = lmp.extract_fix(fix_id, LMP_STYLE_GLOBAL, LMP_SIZE_COLS, 0, 0)
    if nrows is None:
        sys.exit(f"drying.py: no fix with ID {fix_id} and a global array")
    table = np.array([[lmp.extract_fix(fix_id, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, i, j)
                       for j in range(ncols)] for i in range(nrows)])
    return table[np.any(table != 0.0, axis=1)]    # stages not reached read as zeros


def csv_header(path):
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                return [h.strip() for h in line.split(",")]
    return []


def plot(names, table, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    col = {n: i for i, n in enumerate(names)}
    x = table[:, col["x"]]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for name, label in (("A/A0", "area A/A0"), ("D/D0", "Feret diameter D/D0"),
                        ("P/P0", "perimeter P/P0"), ("R/R0", "roundness R/R0")):
        if name in col:
            ax.plot(x, table[:, col[name]], "o-", label=label)
    ax.set_xlabel("moisture ratio x = X/X0")
    ax.set_ylabel("ratio to the fresh cell")
    ax.invert_xaxis()    # drying goes from x = 1 to x = 0.2
    ax.grid(alpha=0.3)
    if "turgor" in col:
        ax2 = ax.twinx()
        ax2.plot(x, table[:, col["turgor"]], "k--", label="turgor (kPa)")
        ax2.set_ylabel("turgor (kPa)")
        ax2.legend(loc="upper right")
    ax.legend(loc="lower left")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--example", default=os.path.join(REPO, "examples/drying/in.drying_unitcell"))
    ap.add_argument("--out", default="drying_python")
    ap.add_argument("--lib", default=os.path.join(REPO, "build/lammps"), help="folder of liblammps.so")
    ap.add_argument("--fix", default="dry", help="ID of the fix plantcell/drying in the example")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="-var NAME VALUE for the input (e.g. --var schedule '1.0 0.6')")
    args = ap.parse_args()
    ensure_library(args.lib)

    import numpy as np
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, lammps

    example = os.path.abspath(args.example)
    out = os.path.abspath(args.out)
    cwd = run_folder(example, out)
    os.chdir(cwd)
    cmdargs = ["-log", os.path.join(out, "log.lammps"), "-screen", "none"]
    for name, value in args.var:
        cmdargs += ["-var", name, value]
    lmp = lammps(cmdargs=cmdargs)
    print(f"LAMMPS {lmp.version()} from {os.environ['LD_LIBRARY_PATH'].split(':')[0]}; "
          f"USER-PLANTCELL installed: {'USER-PLANTCELL' in lmp.installed_packages}")
    lmp.file(example)

    table = stage_table(lmp, args.fix)
    csvs = sorted(f for f in os.listdir(cwd) if f.endswith(".csv"))
    names = csv_header(os.path.join(cwd, csvs[0])) if len(csvs) == 1 else []
    if len(names) != table.shape[1]:
        names = [f"c{j + 1}" for j in range(table.shape[1])]
    # a global vector of compute plantcell/cell (numpy wrapper): the final state of cell 1
    cells = [c for c in ("cell",) if lmp.extract_compute(c, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)]
    if cells:
        final = lmp.numpy.extract_compute(cells[0], LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
        print(f"compute {cells[0]}: {len(final)} global values at the end, c_{cells[0]}[1] = {final[0]:.6g}")
    lmp.close()

    os.makedirs(out, exist_ok=True)
    np.savetxt(os.path.join(out, "stages_python.csv"), table, delimiter=",", fmt="%.17g",
               header=",".join(names), comments="")
    plot(names, table, os.path.join(out, "drying.png"), os.path.basename(example))
    for f in os.listdir(cwd):
        if not os.path.lexists(os.path.join(out, f)):
            os.symlink(os.path.join(cwd, f), os.path.join(out, f))
    print(f"{table.shape[0]} stages x {table.shape[1]} columns -> {out}/stages_python.csv, "
          f"{out}/drying.png (fix's own table: {', '.join(csvs)})")
    col = {n: i for i, n in enumerate(names)}
    if "x" in col and "A/A0" in col:
        for row in table:
            print(f"  x = {row[col['x']]:.2f}  A/A0 = {row[col['A/A0']]:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
