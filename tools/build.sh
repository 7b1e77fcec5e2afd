#!/usr/bin/env bash
# Configure (once) and build lmp and the tests of USER-PLANTCELL.
#   tools/build.sh [extra cmake -D options]
# Build folder: $PLANTCELL_BUILD_DIR (default ./build). LAMMPS tree: -D LAMMPS_ROOT=... or, by
# default, Debian's lammps source package fetched once into ~/.cache/plantcell.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PLANTCELL_BUILD_DIR:-$repo/build}"
jobs="${PLANTCELL_JOBS:-$(nproc)}"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
if [ ! -f "$build/CMakeCache.txt" ] || [ $# -gt 0 ]; then
  cmake -S "$repo" -B "$build" -D CMAKE_BUILD_TYPE="${PLANTCELL_BUILD_TYPE:-Release}" "$@"
fi
cmake --build "$build" -j "$jobs"
# LAMMPS 2021 puts lmp into the LAMMPS sub-build (build/lammps/lmp), current LAMMPS into build/
lmp="$build/lammps/lmp"
[ -x "$lmp" ] || lmp="$build/lmp"
echo "build: lmp is $lmp"
