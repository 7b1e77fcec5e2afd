#!/usr/bin/env bash
# Build USER-PLANTCELL as a LAMMPS plugin (plugin/CMakeLists.txt), or a LAMMPS to load it into.
#   tools/build-plugin.sh [BUILD_DIR] [-D NAME=value ...]
#       -> BUILD_DIR/plantcellplugin.so (default build/plugin); -D LAMMPS_ROOT=<tree> for the
#          headers of your LAMMPS (default: Debian's 29 Sep 2021 source, tools/fetch-lammps.sh)
#   tools/build-plugin.sh [--link PATH] --host HOST_DIR [LAMMPS_TREE [-D NAME=value ...]]
#       -> HOST_DIR/lmp: plain LAMMPS with PLUGIN, SPH and MOLECULE (MPI, OpenMP, shared
#          liblammps, exceptions) and without this package, as a user's LAMMPS would be.
#          HOST_DIR "cache" = $PLANTCELL_CACHE/plugin-host/<tree>-<hash of the options>
#          (default cache ~/.cache/plantcell): a host built there once is reused, since it
#          contains nothing of this repository (the CTest test plugin:host_lammps does this);
#          --link PATH makes PATH a symbolic link to the host's folder.
# The path of the result is printed last. ccache is used when present (CCACHE_DIR as
# tools/build.sh; CCACHE_BASEDIR defaults to the repository, so clones elsewhere share hits).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}"
jobs="${PLANTCELL_JOBS:-$(nproc)}"
host=no
link=""
if [ "${1:-}" = "--link" ]; then link="$2"; shift 2; fi    # also: ln -s the host's folder there
if [ "${1:-}" = "--host" ]; then host=yes; shift; fi
build="${1:-$repo/build/plugin}"
[ $# -gt 0 ] && shift
launcher=()
command -v ccache >/dev/null && launcher=(-D CMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [ $host = no ]; then
  cmake -S "$repo/plugin" -B "$build" "${launcher[@]}" "$@" >&2
  cmake --build "$build" -j "$jobs" >&2
  echo "$build/plantcellplugin.so"
  exit 0
fi

root="${1:-}"     # the LAMMPS tree (default: Debian's 29 Sep 2021 source)
[ $# -gt 0 ] && shift
[ -n "$root" ] || root=$("$repo/tools/fetch-lammps.sh" | tail -n 1)
options=(-D CMAKE_BUILD_TYPE=Release -D PKG_PLUGIN=on -D PKG_SPH=on -D PKG_MOLECULE=on
         -D BUILD_MPI=on -D BUILD_OMP=on -D BUILD_SHARED_LIBS=on -D LAMMPS_EXCEPTIONS=on
         -D WITH_JPEG=off -D WITH_PNG=off -D WITH_FFMPEG=off "$@")
if [ "$build" = cache ]; then
  key=$(printf '%s\n' "$root" "${options[@]}" | sha1sum | cut -c1-12)
  build="${PLANTCELL_CACHE:-$HOME/.cache/plantcell}/plugin-host/$(basename "$root")-$key"
  if [ -x "$build/lmp" ] && "$build/lmp" -h | grep -q "^PLUGIN\| PLUGIN"; then
    echo "build-plugin: cached host $build/lmp" >&2
    [ -z "$link" ] || { mkdir -p "$(dirname "$link")"; ln -sfn "$build" "$link"; }
    echo "$build/lmp"
    exit 0
  fi
fi
start=$(date +%s)
cmake -S "$root/cmake" -B "$build" "${options[@]}" "${launcher[@]}" >&2
cmake --build "$build" -j "$jobs" >&2
echo "build-plugin: host built in $(( $(date +%s) - start )) s" >&2
[ -z "$link" ] || { mkdir -p "$(dirname "$link")"; ln -sfn "$build" "$link"; }
echo "$build/lmp"
