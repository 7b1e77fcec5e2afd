#!/usr/bin/env bash
# Fetch Debian's `lammps` source package (29 Sep 2021 Update 2 in Debian 12) into a cache folder
# outside any build tree and print the path of the extracted tree on the last line.
#
#   tools/fetch-lammps.sh [suite]        suite defaults to the machine's own Debian suite
#
# The deb-src entry is derived at run time from the machine's own Debian source list, so that no
# package host is written into this repository. Cache: $PLANTCELL_CACHE (default ~/.cache/plantcell).
set -euo pipefail

cache="${PLANTCELL_CACHE:-$HOME/.cache/plantcell}"
suite="${1:-}"
mkdir -p "$cache"

find_tree() {  # an extracted tree with src/version.h under $1
  local d
  for d in "$1"/lammps-*/; do
    [ -f "$d/src/version.h" ] && [ -f "$d/cmake/CMakeLists.txt" ] && { echo "${d%/}"; return 0; }
  done
  return 1
}

dest="$cache/debian-${suite:-default}"
if tree=$(find_tree "$dest" 2>/dev/null); then
  echo "fetch-lammps: cached tree $tree" >&2
  echo "$tree"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

# Derive a deb-src list from the machine's own binary source list (deb822 or one-line format).
srcdir="$cache/apt"
mkdir -p "$srcdir/lists/partial" "$srcdir/sources.list.d"
list="$srcdir/sources.list.d/plantcell-src.sources"
: > "$list"
shopt -s nullglob
for f in /etc/apt/sources.list.d/*.sources; do
  awk -v want="$suite" '
    function flush() {
      if (types ~ /(^| )deb( |$)/ && uris != "" && suites != "") {
        s = suites
        # another suite: keep only the main suite of entries that have one (no -updates/-security)
        if (want != "") { n = split(suites, a, " "); s = ""; for (i = 1; i <= n; i++) if (a[i] !~ /-/) s = want }
        if (s == "") { types = uris = suites = comps = signed = ""; return }
        printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents: %s\n", uris, s, comps
        if (signed != "") printf "Signed-By: %s\n", signed
        printf "\n"
      }
      types = uris = suites = comps = signed = ""
    }
    /^[[:space:]]*#/ { next }
    /^[[:space:]]*$/ { flush(); next }
    /^Types:/ { sub(/^Types:[[:space:]]*/, ""); types = $0 }
    /^URIs:/ { sub(/^URIs:[[:space:]]*/, ""); uris = $0 }
    /^Suites:/ { sub(/^Suites:[[:space:]]*/, ""); suites = $0 }
    /^Components:/ { sub(/^Components:[[:space:]]*/, ""); comps = $0 }
    /^Signed-By:/ { sub(/^Signed-By:[[:space:]]*/, ""); signed = $0 }
    END { flush() }' "$f" >> "$list"
done
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  awk -v want="$suite" '$1 == "deb" { $1 = "deb-src"; if (want != "" && $3 !~ /-/) $3 = want; if (want == "" || $3 !~ /-/) print }' "$f" \
    | sed 's/^/# one-line: /' >> "$srcdir/oneline.tmp" || true
done
if [ -s "$srcdir/oneline.tmp" ]; then
  sed 's/^# one-line: //' "$srcdir/oneline.tmp" > "$srcdir/sources.list.d/plantcell-src.list"
fi
rm -f "$srcdir/oneline.tmp"
if ! grep -q . "$list" && [ ! -s "$srcdir/sources.list.d/plantcell-src.list" ]; then
  echo "fetch-lammps: no Debian 'deb' entry found in /etc/apt/sources.list*; cannot derive deb-src" >&2
  exit 1
fi
[ -s "$list" ] || rm -f "$list"

# A private apt configuration: the system's own lists are not touched. No dpkg status either:
# with Debian's `lammps` binary package installed, apt-get source would look for the installed
# version's source in the other suite and fail.
aptopts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$srcdir/sources.list.d"
         -o "Dir::State::Lists=$srcdir/lists" -o "Dir::State::status=/dev/null"
         -o "APT::Sandbox::User=root")
echo "fetch-lammps: apt-get update (deb-src, private lists in $srcdir)" >&2
$SUDO apt-get "${aptopts[@]}" update -qq >&2
mkdir -p "$dest"
cd "$dest"
echo "fetch-lammps: apt-get source --download-only lammps into $dest" >&2
# Only the upstream tarball is needed (Debian's packaging patches are not); a mirror that lacks the
# packaging part of a newer release still serves the tarball, so a failed download is checked below.
$SUDO apt-get "${aptopts[@]}" source --download-only -qq lammps >&2 || true
orig=$(ls lammps_*.orig.tar.* 2>/dev/null | head -n 1 || true)
if [ -z "$orig" ]; then
  echo "fetch-lammps: could not download the lammps source package" >&2
  exit 1
fi
echo "fetch-lammps: extracting $orig" >&2
rm -rf unpack && mkdir unpack && tar -xf "$orig" -C unpack
rm -f ./*.dsc ./*.tar.* 2>/dev/null || true
# upstream tarballs unpack either as one top folder or flat
top=$(dirname "$(find unpack -maxdepth 3 -path '*/src/version.h' | head -n 1)")
top=$(dirname "$top")
name=$(basename "${orig%%.orig.tar.*}")
mv "$top" "$dest/lammps-${name#lammps_}"
rm -rf unpack
tree=$(find_tree "$dest") || { echo "fetch-lammps: no LAMMPS tree was extracted in $dest" >&2; exit 1; }
echo "fetch-lammps: extracted $tree" >&2
echo "$tree"
