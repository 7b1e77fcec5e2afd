#!/usr/bin/env bash
# Full build of lmp with USER-PLANTCELL against Debian's lammps source of another suite (trixie =
# LAMMPS 4 Feb 2025, sid = the newest), without the test programs; prints the lmp path last.
#   tools/build-compat.sh SUITE BUILD_DIR
# Exit 77 (CTest: skipped) when this machine cannot fetch that suite's source. Used by the CTest
# tests compat:build-SUITE (tests/integration.cmake); BUILD_DIR/lmp is the result.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}"    # clones elsewhere share ccache hits
suite="$1"
build="$2"
tree=$("$repo/tools/fetch-lammps.sh" "$suite" | tail -n 1) || { echo "no lammps source for $suite: skipped"; exit 77; }
echo "build-compat: $suite = LAMMPS $(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$tree/src/version.h") ($tree)"
start=$(date +%s)
mkdir -p "$(dirname "$build")"    # the log sits beside the build folder
PLANTCELL_BUILD_DIR="$build" "$repo/tools/build.sh" -D LAMMPS_ROOT="$tree" -D PLANTCELL_TESTS=off \
  > "$build.log" 2>&1 || { tail -n 60 "$build.log"; echo "build-compat: build failed (log $build.log)"; exit 1; }
echo "build-compat: built in $(( $(date +%s) - start )) s (log $build.log)"
# LAMMPS 2021 puts lmp into the LAMMPS sub-build, current LAMMPS into the top build folder; the
# tests run $build/lmp
lmp="$build/lammps/lmp"
[ -x "$lmp" ] || lmp="$build/lmp"
[ "$lmp" = "$build/lmp" ] || ln -sf "$lmp" "$build/lmp"
"$lmp" -h | sed -n '/^Installed packages:/,/^List of individual/p' | grep -q "USER-PLANTCELL" \
  || { echo "build-compat: $lmp does not list USER-PLANTCELL"; exit 1; }
echo "$lmp"
