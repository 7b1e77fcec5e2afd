#!/usr/bin/env bash
# Compile every USER-PLANTCELL source against another LAMMPS tree's headers (syntax and types,
# no link), to check the plantcell_compat.h branch for that version without a full build.
#   tools/check-lammps-api.sh <lammps tree> [...]     e.g. a current LAMMPS release
#   tools/check-lammps-api.sh --debian SUITE          Debian's lammps source of another suite
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
trees=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--debian" ]; then
    # exit 77 (CTest: skipped) when this machine cannot get that suite's source
    tree=$("$repo/tools/fetch-lammps.sh" "$2" | tail -n 1) || { echo "no lammps source for $2: skipped"; exit 77; }
    trees+=("$tree"); shift 2
  else trees+=("$1"); shift; fi
done
[ ${#trees[@]} -gt 0 ] || { echo "usage: $0 <lammps tree> | --debian SUITE" >&2; exit 2; }
mpiflags="-DOMPI_SKIP_MPICXX -DMPICH_SKIP_MPICXX $(mpicxx --showme:incdirs | tr " " "\n" | sed "s/^/-isystem /" | tr "\n" " ")"
# instantiates every plantcell_compat.h template, so each version branch is really compiled
probe=$(mktemp --suffix=.cpp)
trap 'rm -f "$probe"' EXIT
cat > "$probe" <<'CPP'
#include "plantcell_compat.h"
#include "compute.h"
#include "fix.h"
#include "pair.h"
using namespace LAMMPS_NS;
void probe(Neighbor *nb, Comm *c, Domain *d, Pair *p, Fix *f, Compute *q)
{
  using namespace PlantCellCompat;
  request_list(nb, p, 0, ListKind::HALF);
  request_list(nb, f, 0, ListKind::FULL_OCCASIONAL, 2.0);
  request_list(nb, q, 0, ListKind::FULL);
  forward_comm(c, p); forward_comm(c, f); forward_comm(c, q);
  reverse_comm(c, p); reverse_comm(c, f); reverse_comm(c, q);
  double dx = 0, dy = 0, dz = 0;
  minimum_image(d, dx, dy, dz);
}
CPP
status=0
for tree in "${trees[@]}"; do
  version=$(sed -n 's/^#define LAMMPS_VERSION "\([0-9]*\) \([A-Za-z]*\) \([0-9]*\)"/\3 \2 \1/p' "$tree/src/version.h" \
    | awk '{ m = index("JanFebMarAprMayJunJulAugSepOctNovDec", $2); printf "%04d%02d%02d", $1, (m + 2) / 3, $3 }')
  echo "== LAMMPS $version ($tree)"
  for src in "$probe" "$repo"/src/USER-PLANTCELL/*.cpp; do
    if g++ -std=c++17 -fsyntax-only -Wall -Wextra -DLAMMPS_SMALLBIG -DPLANTCELL_LAMMPS_VERSION="$version" \
        $mpiflags -I/usr/include/eigen3 -I"$repo/src/USER-PLANTCELL" -I"$tree/src" "$src"; then
      echo "   ok   $(basename "$src" | sed 's/^tmp.*/plantcell_compat.h (all branches instantiated)/')"
    else
      echo "   FAIL $(basename "$src")"; status=1
    fi
  done
done
exit $status
