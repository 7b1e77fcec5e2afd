#!/usr/bin/env bash
# Per-pair cost of pair_style plantcell/sph against LAMMPS's sph/taitwater/morris on the same
# particles, cutoff (kernel support 2h = 12 um) and neighbor list, in one lmp invocation:
# a periodic 2-D patch of fluid (60 x 60 = 3600 particles, spacing 5 um, density perturbed by
# 0.3 %), 300 steps each, one core. Reported: the Pair time of LAMMPS's timing breakdown divided by
# (steps x half-list pairs); the list is the same for every style. Each style runs 3 times,
# interleaved, and the fastest run counts (the machine is shared).
#   tools/bench_pair.sh [path/to/lmp]          (default: build/lammps/lmp)
# Not a test: numbers depend on the machine; keep it short on shared machines.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
lmp="${1:-$repo/build/lammps/lmp}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
steps=300

# one block per style: setup lines differ only in the pair style and the mass convention
block() {    # $1 = label, $2 = mass (pg), $3 = pair_style + pair_coeff lines
  cat <<IN
clear
units           micro
dimension       2
atom_style      sph
atom_modify     map array
boundary        p p p
lattice         sq 5.0
region          box block 0 60 0 60 -0.5 0.5
create_box      1 box
create_atoms    1 box
mass            1 $2
variable        rho atom 1.0+0.003*sin(0.7*id)
set             group all sph/rho v_rho
$3
neighbor        1.0 bin
neigh_modify    every 1 delay 0 check yes
timestep        0.002
fix             integrate all sph
fix             plane all enforce2d
thermo          $steps
print           "BENCH $1"
run             $steps
IN
}
for repeat in 1 2 3; do
  # plantcell/sph: slab masses (T = 100 um), volumetric density 1 pg/um^3
  block "plantcell/sph cubic" 2500.0 "pair_style plantcell/sph h 6.0 thickness 100.0
pair_coeff 1 1 fluid 1.0 1.9e4 viscosity 1.0"
  block "plantcell/sph lucy" 2500.0 "pair_style plantcell/sph h 6.0 kernel lucy thickness 100.0
pair_coeff 1 1 fluid 1.0 1.9e4 viscosity 1.0"
  # sph/taitwater/morris: areal masses and densities (LAMMPS's 2-D convention), cutoff 12 um
  block "sph/taitwater/morris" 25.0 "pair_style sph/taitwater/morris
pair_coeff 1 1 1.0 137.8 1.0 12.0"
done > "$work/in.bench"
(cd "$work" && "$lmp" -in in.bench -log log.bench -screen none)

/usr/bin/python3 - "$work/log.bench" "$steps" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
steps = int(sys.argv[2])
best = {}
for block in re.split(r"^BENCH ", text, flags=re.M)[1:]:
    label = block.splitlines()[0].strip()
    pair = float(re.search(r"^Pair\s*\|\s*([0-9.eE+-]+)", block, re.M).group(1))
    pairs = int(re.search(r"Total # of neighbors = (\d+)", block).group(1))
    if label not in best or pair < best[label][0]:
        best[label] = (pair, pairs)
results = []
for label, (pair, pairs) in best.items():
    ns = pair / (steps * pairs) * 1e9
    results.append((label, pair, pairs, ns))
    print(f"{label:24s} Pair {pair:8.4f} s  list pairs {pairs:7d}  {ns:6.2f} ns per pair and step")
ref = dict((r[0], r[3]) for r in results)["sph/taitwater/morris"]
for r in results:
    if r[0] != "sph/taitwater/morris":
        print(f"ratio {r[0]} / sph/taitwater/morris = {r[3] / ref:.3f}")
PY
