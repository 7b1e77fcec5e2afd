#!/usr/bin/env bash
# One command from a fresh machine: install what is missing, build lmp with USER-PLANTCELL, and run
# the main example (examples/unitcell/in.unitcell).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo/tools/install-deps.sh"
"$repo/tools/build.sh" "$@"
build="${PLANTCELL_BUILD_DIR:-$repo/build}"
example="$repo/examples/unitcell/in.unitcell"
cd "$(dirname "$example")"
echo "setup: running $(basename "$example") in $(pwd)"
"$build/lammps/lmp" -in "$(basename "$example")" -log none
