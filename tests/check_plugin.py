#!/usr/bin/python3
"""USER-PLANTCELL as a plugin in a LAMMPS built without it.

  check_plugin.py --host LMP --plugin SO --out DIR --rows DIR [--rtol R] in.EXAMPLE ...

Asserted:
  - the host lmp has the PLUGIN, SPH and MOLECULE packages and neither USER-PLANTCELL nor any
    plantcell style (`lmp -h`), and the example fails there without the plugin;
  - `plugin load SO` registers exactly the styles the package's headers declare (`plugin list`);
  - each example run with `plugin load SO` + `include` gives the stage rows of the built-in
    package (DIR/<example>.csv of the 2021 build, tests/drying_examples.py), compared by column
    name within R (default 0: the same numbers).
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import drying_examples as dx    # noqa: E402
from check_docs import declared_styles, lmp_styles    # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--host", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--rows", required=True, help="folder of the built-in build's stage CSVs")
    ap.add_argument("--rtol", type=float, default=0.0)
    ap.add_argument("examples", nargs="+")
    args = ap.parse_args()
    args.host, args.plugin = os.path.abspath(args.host), os.path.abspath(args.plugin)
    failures = []
    os.makedirs(args.out, exist_ok=True)

    help_text = subprocess.run([args.host, "-h"], capture_output=True, text=True, check=True).stdout
    m = re.search(r"Installed packages:\s*\n(.*?)\n\s*\n?List of individual", help_text, re.S)
    packages = set(m.group(1).split()) if m else set()
    ours = sorted(s for s in lmp_styles(args.host) if "plantcell" in s[1])
    print(f"host {args.host}: packages {' '.join(sorted(packages))}")
    for need in ("PLUGIN", "SPH", "MOLECULE"):
        if need not in packages:
            failures.append(f"the host lacks the {need} package")
    if "USER-PLANTCELL" in packages or ours:
        failures.append(f"the host has USER-PLANTCELL built in: {ours}")

    # without the plugin the example's first plantcell command is unknown
    try:
        dx.run_example([args.host], args.examples[0], os.path.join(args.out, "without_plugin"))
        failures.append("the example ran on the host without the plugin")
    except RuntimeError as e:
        print(f"without the plugin: fails as expected ({str(e).splitlines()[-1].strip()[:100]})")

    # plugin list after plugin load: every declared style, nothing else
    listing = os.path.join(args.out, "in.plugin_list")
    with open(listing, "w") as f:
        f.write(f"plugin load {os.path.abspath(args.plugin)}\nplugin list\n")
    text = subprocess.run([args.host, "-in", listing, "-log", "none"], capture_output=True, text=True,
                          cwd=args.out).stdout
    loaded = set(re.findall(r"^\s*\d+:\s*(\w+) style plugin (\S+)", text, re.M))
    declared = declared_styles()
    print(f"plugin list: {len(loaded)} styles: {', '.join(f'{k} {n}' for k, n in sorted(loaded))}")
    if loaded != declared:
        failures.append(f"plugin registers {sorted(loaded)}, the headers declare {sorted(declared)}")

    for ex in args.examples:
        path, seconds = dx.run_example([args.host], ex, args.out, plugin=args.plugin)
        print(f"{os.path.basename(ex)} with the plugin: {seconds:.1f} s")
        ref = os.path.join(args.rows, os.path.basename(path))
        ok, _ = dx.compare_tables(path, ref, args.rtol, label=f"  plugin vs built-in {os.path.basename(path)}: ")
        if not ok:
            failures.append(f"{os.path.basename(ex)}: plugin rows differ from the built-in package's")
    for f in failures:
        print("FAIL " + f)
    print("plugin: " + ("FAILED" if failures else "ok"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
