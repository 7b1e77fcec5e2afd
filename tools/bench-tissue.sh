#!/usr/bin/env bash
# Time and memory to create a large periodic tissue with plantcell/create and evaluate
# compute plantcell/cell once (no dump). Default 40 x 26 = 1040 cells of 96 + 656 particles.
#   tools/bench-tissue.sh [NX NY [lmp]]     (PLANTCELL_BUILD_DIR selects the build)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
nx=${1:-40}; ny=${2:-26}
lmp=${3:-${PLANTCELL_BUILD_DIR:-$repo/build}/lammps/lmp}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/in.bench" <<IN
units           micro
dimension       2
atom_style      hybrid angle sph
boundary        p p p
variable        pitch equal 175.0             # um
region          box block 0 \$(${nx}*v_pitch) 0 \$(${ny}*v_pitch*sqrt(3)/2) -0.5 0.5 units box
create_box      2 box bond/types 1 angle/types 1
variable        t0 equal time
timer           full
# geometry only: pair_style zero (no fluid model: plantcell/create's defaults, density
# 1 pg/um^3, slab thickness 100 um, types 1 fluid and 2 wall; the compute's h)
pair_style      zero 14.0                     # um, ghost cutoff > 2h + skin
pair_coeff      * *
plantcell/create tissue ${nx} ${ny} periodic yes pitch \${pitch}
bond_style      zero
bond_coeff      * 5.351479                    # um, the wall spacing
angle_style     zero
angle_coeff     *
compute         cell all plantcell/cell h 6.563    # um
# cells with a wall ring, mean area (um^2), total leaks, mean interactions within 2h
thermo_style    custom step atoms bonds c_cell[22] c_cell[1] c_cell[21] c_cell[25] cpu
run             0
IN
cd "$dir"
/usr/bin/time -v "$lmp" -in in.bench -log none 2> time.txt | grep -E "plantcell/create|special bonds CPU|Step|^ +0 |memory"
grep -E "Elapsed|Maximum resident" time.txt
