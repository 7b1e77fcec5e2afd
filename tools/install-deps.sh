#!/usr/bin/env bash
# Install the Debian packages USER-PLANTCELL needs, if any is missing.
# Safe to run repeatedly: does nothing when everything is present.
set -euo pipefail

# Debian package -> file that proves it is installed
declare -A need=(
  [g++]=/usr/bin/g++
  [cmake]=/usr/bin/cmake
  [make]=/usr/bin/make
  [dpkg-dev]=/usr/bin/dpkg-source
  [openmpi-bin]=/usr/bin/mpirun
  [libopenmpi-dev]=/usr/include/x86_64-linux-gnu/openmpi/mpi.h
  [libeigen3-dev]=/usr/include/eigen3/Eigen/Core
  [libgtest-dev]=/usr/include/gtest/gtest.h
  [libgmock-dev]=/usr/include/gmock/gmock.h
  [ccache]=/usr/bin/ccache
  [valgrind]=/usr/bin/valgrind
  [python3]=/usr/bin/python3
  [python3-matplotlib]=/usr/lib/python3/dist-packages/matplotlib/__init__.py
  [python3-numpy]=/usr/lib/python3/dist-packages/numpy/__init__.py
  [python3-lammps]=/usr/lib/python3/dist-packages/lammps/core.py          # examples/python
  [python3-mdanalysis]=/usr/lib/python3/dist-packages/MDAnalysis/__init__.py   # Ovito file check
  [python3-sphinx]=/usr/lib/python3/dist-packages/sphinx/__init__.py       # doc build test
)
missing=()
for pkg in "${!need[@]}"; do
  # the mpi.h path is arch dependent; fall back to dpkg's view
  if [ ! -e "${need[$pkg]}" ] && ! dpkg -s "$pkg" >/dev/null 2>&1; then
    missing+=("$pkg")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all Debian packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
