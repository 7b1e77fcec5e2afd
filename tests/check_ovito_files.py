#!/usr/bin/python3
"""Check the Ovito file pair of a drying example (the data file with the wall topology that
write_data wrote, and the trajectory dump) with an independent reader: MDAnalysis (Debian's
python3-mdanalysis), whose LAMMPS DATA and LAMMPSDUMP readers share no code with LAMMPS or Ovito.

  check_ovito_files.py FOLDER ...     each FOLDER holds one *.data and one *.lammpstrj

Per pair, asserted:
  - atoms: the data file's count = its header = the dump's count in every frame; the atom IDs of
    data and dump are the same set;
  - walls as bonds: every bond joins two wall atoms (the type of the bonded atoms, never a fluid
    atom); the bonds within a cell: every wall atom has exactly two, and they form one closed
    ring per cell; the bonds between cells (middle-lamella links) join wall atoms of two
    different rings; the angles: one per wall atom, each centred on an atom bonded to both ends in its ring;
  - cell IDs: the molecule ID of every atom in the data file (MDAnalysis resid) equals its `mol`
    column in every dump frame (the dump's columns are taken by name); every fluid atom's cell is
    one of the rings;
  - trajectory: the dump has at least two frames; the first frame is the data file's state (the
    same positions within the dump's 6 digits, up to the constant shift MDAnalysis applies to
    move the dump's box to the origin); every ring's area is smaller in the last frame (it dried).
"""
import glob
import os
import sys
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import MDAnalysis as mda    # noqa: E402

# the Atoms line of atom_style hybrid angle sph: id type x y z molecule rho esph cv (ix iy iz);
# MDAnalysis needs only the positions of id, type, resid (= molecule) and x y z
ATOM_STYLE = "id type x y z resid"
failures = []


def check(cond, message):
    if not cond:
        failures.append(message)
        print("  FAIL " + message)
    return cond


def dump_frames(path):
    """Every frame of a text dump: (timestep, {column name: numpy array}) in file order."""
    frames = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            data = np.array([l.split() for l in lines[i + 9:i + 9 + n]], dtype=float)
            frames.append((step, {c: data[:, k] for k, c in enumerate(cols)}))
            i += 9 + n
        else:
            i += 1
    return frames


def header_count(path, word):
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2 and parts[1] == word:
                return int(parts[0])
    return 0


def ring_areas(u, rings):
    """Shoelace area of each ring (ordered atom indices) at the current frame."""
    pos = u.atoms.positions
    return [0.5 * abs(np.dot(pos[r, 0], np.roll(pos[r, 1], -1)) - np.dot(pos[r, 1], np.roll(pos[r, 0], -1)))
            for r in rings]


def check_pair(folder):
    datas = glob.glob(os.path.join(folder, "*.data"))
    dumps = glob.glob(os.path.join(folder, "*.lammpstrj"))
    if not check(len(datas) == 1 and len(dumps) == 1,
                 f"{folder}: expected one *.data and one *.lammpstrj, found {datas} {dumps}"):
        return
    data, dump = datas[0], dumps[0]
    print(f"{os.path.basename(data)} + {os.path.basename(dump)}")
    u = mda.Universe(data, dump, topology_format="DATA", format="LAMMPSDUMP", atom_style=ATOM_STYLE)
    ref = mda.Universe(data, atom_style=ATOM_STYLE)    # the data file's own coordinates
    frames = dump_frames(dump)
    n = u.atoms.n_atoms
    ids = u.atoms.ids
    types = u.atoms.types
    cell = u.atoms.resids
    check(n == header_count(data, "atoms"), f"{n} atoms read, header says {header_count(data, 'atoms')}")
    check(len(u.bonds) == header_count(data, "bonds") > 0, f"{len(u.bonds)} bonds read")
    check(len(u.angles) == header_count(data, "angles") > 0, f"{len(u.angles)} angles read")
    check(u.trajectory.n_frames == len(frames) >= 2, f"{u.trajectory.n_frames} frames read by "
          f"MDAnalysis, {len(frames)} in the file (at least 2 expected)")

    # walls as bonds: closed rings of wall atoms, one per cell, and the lamella links between them
    all_bonds = u.bonds.indices
    wall_types = set(types[np.unique(all_bonds)])
    check(len(wall_types) == 1, f"bonded atoms have types {wall_types} (one wall type expected)")
    between = cell[all_bonds[:, 0]] != cell[all_bonds[:, 1]]
    links, b = all_bonds[between], all_bonds[~between]
    bonded = np.unique(b)
    check(set(np.unique(links)) <= set(bonded), "a lamella link ends at an atom outside the rings")
    degree = np.bincount(b.ravel(), minlength=n)
    check(np.all(degree[bonded] == 2), f"wall atoms with other than 2 bonds: {np.sum(degree[bonded] != 2)}")
    neighbours = {i: [] for i in bonded}
    for i, j in b:
        neighbours[i].append(j)
        neighbours[j].append(i)
    rings, seen = [], set()
    for start in bonded:
        if start in seen:
            continue
        ring, prev, cur = [start], None, start
        while True:
            nxt = [k for k in neighbours[cur] if k != prev][0] if prev is not None else neighbours[cur][0]
            if nxt == start:
                break
            ring.append(nxt)
            prev, cur = cur, nxt
        seen.update(ring)
        rings.append(ring)
    ring_cells = sorted(int(cell[r[0]]) for r in rings)
    check(len(set(ring_cells)) == len(rings), f"{len(rings)} rings for cells {ring_cells} (one per cell)")
    a = u.angles.indices
    check(len(a) == len(bonded), f"{len(a)} angles for {len(bonded)} wall atoms")
    check(all(a[k, 0] in neighbours[a[k, 1]] and a[k, 2] in neighbours[a[k, 1]] for k in range(len(a))),
          "an angle is not centred on an atom bonded to both ends")

    # cell IDs: data file (MDAnalysis) against every dump frame's mol column (by name)
    fluid = np.setdiff1d(np.arange(n), bonded)
    check(set(cell[fluid]) <= set(ring_cells), f"fluid cells {set(cell[fluid])} outside the rings {ring_cells}")
    for step, cols in frames:
        order = np.argsort(cols["id"])
        check(np.array_equal(cols["id"][order].astype(int), ids), f"step {step}: atom IDs differ")
        check(np.array_equal(cols["mol"][order].astype(int), cell), f"step {step}: mol differs from the data file")
        check(np.array_equal(cols["type"][order].astype(int).astype(str), types), f"step {step}: types differ")

    # trajectory: frame 0 = the data file's state; the rings shrink
    u.trajectory[0]
    shift = u.atoms.positions - ref.atoms.positions
    spread = np.abs(shift - shift[0]).max()
    scale = np.abs(ref.atoms.positions).max()
    check(spread <= 1e-5 * scale, f"first frame differs from the data file by {spread:.3g} (scale {scale:.3g})")
    first = ring_areas(u, rings)
    u.trajectory[-1]
    last = ring_areas(u, rings)
    check(all(l < f for f, l in zip(first, last)), "a ring does not shrink from the first to the last frame")
    print(f"  {n} atoms, {len(b)} ring bonds, {len(links)} lamella links, {len(a)} angles, {len(rings)} wall rings = cells {ring_cells}, "
          f"{len(frames)} frames (steps {frames[0][0]}-{frames[-1][0]}); first frame = data file "
          f"(spread {spread:.2g} um); ring area last/first {min(l / f for f, l in zip(first, last)):.4f}"
          f"-{max(l / f for f, l in zip(first, last)):.4f}")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for folder in sys.argv[1:]:
        check_pair(folder)
    print(f"{len(sys.argv) - 1} file pairs: " + ("FAILED" if failures else "ok"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
