#!/usr/bin/env bash
# One command: install what is missing, build everything, run the whole test suite with CTest.
#   tools/test.sh            all tests (unit, physics, mpi, slow)
#   tools/test.sh -L unit    any ctest selection, e.g. the quick subset: tools/test.sh -LE slow
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$repo/tools/install-deps.sh"
"$repo/tools/build.sh"
build="${PLANTCELL_BUILD_DIR:-$repo/build}"
cd "$build"
ctest --output-on-failure --timeout 1800 "$@"
