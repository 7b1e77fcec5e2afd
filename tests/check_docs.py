#!/usr/bin/python3
"""Build doc/src with Sphinx (doc/conf.py, warnings as errors) and check that every
USER-PLANTCELL style that `lmp -h` lists has a page with an index entry and is in the package page.

  check_docs.py --lmp LMP --lammps-doc <lammps tree>/doc/src --out DIR [--python PY]

Asserted:
  - sphinx-build -W --keep-going (every page in a toctree, every reference resolved, LAMMPS's
    own pages only where the LAMMPS tree has them, no markup error) exits 0;
  - the package's styles in `lmp -h` (the names that start with "plantcell", the package's
    naming rule) are exactly the styles its headers declare (PairStyle(name,Class), ...);
  - for each: the built index (genindex.html) has the entry "<command> <name>" (pair_style,
    bond_style, angle_style, fix, compute, or the command's name alone), linked to a page of
    ours, and doc/src/Packages_plantcell.rst links that page and names the style.
"""
import argparse
import glob
import html
import os
import re
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SECTIONS = {"Pair styles": "pair", "Bond styles": "bond", "Angle styles": "angle",
            "Dihedral styles": "dihedral", "Improper styles": "improper", "Fix styles": "fix",
            "Compute styles": "compute", "Region styles": "region", "Command styles": "command"}
ENTRY = {"pair": "pair_style {}", "bond": "bond_style {}", "angle": "angle_style {}",
         "dihedral": "dihedral_style {}", "improper": "improper_style {}", "fix": "fix {}",
         "compute": "compute {}", "region": "region {}", "command": "{}"}


def lmp_styles(lmp):
    """(kind, name) of every style `lmp -h` lists."""
    text = subprocess.run([lmp, "-h"], capture_output=True, text=True, check=True).stdout
    styles, kind = set(), None
    for line in text.splitlines():
        m = re.match(r"^\* (.*?):?\s*$", line)
        if m:
            kind = SECTIONS.get(m.group(1))
            continue
        if kind:
            styles.update((kind, w) for w in line.split())
    return styles


def declared_styles():
    """(kind, name) of every style macro in src/USER-PLANTCELL/*.h."""
    out = set()
    for h in glob.glob(os.path.join(REPO, "src", "USER-PLANTCELL", "*.h")):
        for m in re.finditer(r"^([A-Z][a-z]+)Style\(([^,]+),", open(h).read(), re.M):
            out.add((m.group(1).lower(), m.group(2)))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--lammps-doc", required=True, help="doc/src of the LAMMPS tree we build against")
    ap.add_argument("--out", required=True)
    ap.add_argument("--python", default=sys.executable)
    args = ap.parse_args()
    failures = []

    # a fresh build: an incremental one would not repeat the warnings of unchanged pages
    shutil.rmtree(args.out, ignore_errors=True)
    cmd = [args.python, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", "-c",
           os.path.join(REPO, "doc"), "-D", f"plantcell_lammps_doc={args.lammps_doc}",
           os.path.join(REPO, "doc", "src"), args.out]
    print(" ".join(cmd), flush=True)
    if subprocess.run(cmd).returncode != 0:
        failures.append("sphinx-build reported warnings or errors (above)")

    listed = {s for s in lmp_styles(args.lmp) if s[1].startswith("plantcell")}
    declared = declared_styles()
    if listed != declared:
        failures.append(f"lmp -h lists {sorted(listed - declared)} that no header declares, and "
                        f"not {sorted(declared - listed)} that the headers declare")
    index = os.path.join(args.out, "genindex.html")
    entries = {}
    if os.path.exists(index):
        for href, text in re.findall(r'<li><a href="([^"#]+)\.html#[^"]*">([^<]*)</a>', open(index).read()):
            entries[html.unescape(text).strip()] = href
    package = open(os.path.join(REPO, "doc", "src", "Packages_plantcell.rst")).read()
    linked = set(re.findall(r":doc:`[^`<]*<([^>`]+)>`", package)) | set(re.findall(r":doc:`([^`<>]+)`", package))
    for kind, name in sorted(listed):
        entry = ENTRY[kind].format(name)
        page = entries.get(entry)
        ok = page is not None and os.path.exists(os.path.join(REPO, "doc", "src", page + ".rst"))
        in_package = ok and page in linked and name in package
        print(f"  {kind:8s} {name:24s} index entry '{entry}': {page + '.rst' if page else 'MISSING'}; "
              f"in Packages_plantcell.rst: {'yes' if in_package else 'NO'}")
        if not ok:
            failures.append(f"no index entry '{entry}' on a page of doc/src")
        elif not in_package:
            failures.append(f"Packages_plantcell.rst does not link {page} with the name {name}")
    for f in failures:
        print("FAIL " + f)
    print(f"{len(listed)} styles checked: " + ("FAILED" if failures else "ok"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
