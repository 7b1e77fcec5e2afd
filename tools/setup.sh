#!/usr/bin/env bash
# One command from a fresh machine: install what is missing, build lmp with USER-PLANTCELL, and run
# the main example (the unit-cell drying, examples/drying/in.drying_unitcell).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo/tools/install-deps.sh"
"$repo/tools/build.sh" "$@"
build="${PLANTCELL_BUILD_DIR:-$repo/build}"
# the package's main job: the unit cell dried through the schedule (FN-SPH), in a scratch folder
# so that the committed reference files stay as they are
example="$repo/examples/drying/in.drying_unitcell"
out="$build/setup_example"
mkdir -p "$out"
cd "$out"
echo "setup: running $(basename "$example") in $(pwd)"
"$build/lammps/lmp" -in "$example" -log log.lammps -screen none \
  -var common "$repo/examples/common" -var potentials "$repo/potentials"
echo "setup: stage table of $(pwd)/drying_unitcell.csv (turgor: gauge, kPa)"
awk -F, '/^#/ { next } n++ == 0 { for (i = 1; i <= NF; i++) col[$i] = i
    print "stage  x     A/A0    D/D0    P/P0    R/R0    turgor  converged"; next }
  { printf "%-6s %-5s %-7.4f %-7.4f %-7.4f %-7.4f %7.1f %s\n", $col["stage"], $col["x"],
    $col["A/A0"], $col["D/D0"], $col["P/P0"], $col["R/R0"], $col["turgor"], $col["converged"] }' \
  drying_unitcell.csv
echo "setup: Ovito files $(pwd)/drying_unitcell.data (walls as bonds) + drying_unitcell.lammpstrj;" \
  "log $(pwd)/log.lammps"
# Figure 5 of the unit-cell paper with these rows (Debian's python3 has matplotlib: install-deps)
/usr/bin/python3 "$repo/tools/plot_stages.py" drying_unitcell.csv --out "$(pwd)/drying_unitcell.png" \
  | sed 's|^|setup: plot |'
