/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Per-bond / per-angle reference state (initial lengths, initial angles) of the
   wall styles, kept per atom so that it migrates with the atoms, survives restarts and is written
   to data files.

   Storage: ONE internal fix property/atom, ID PLANTCELL_REST, shared by both wall styles (one
   data-file section: LAMMPS 2021's read_data cannot read two fix sections in a row), with two
   per-atom arrays per style, `nentries` entries per atom:
     i2_<name>_key    nkeys  ints per entry: atom IDs that identify the bond/angle (0 = empty)
     d2_<name>_value  nvals doubles per entry
     bond plantcell/wall:  name plantcell_wall, key (partner), value (initial length);
                           entries = bonds per atom
     angle plantcell/bend: name plantcell_bend, key (atom1 atom2 atom3), values (initial angle,
                           mean initial segment length); entries = angles per atom
   An entry lives at every owned atom that stores the bond/angle in its topology arrays (with
   newton_bond on: the bond's first atom, the angle's centre atom; with newton_bond off: all its
   atoms), so a lookup never needs ghost data. Entries are found by key, not by topology slot:
   read_data may reorder the slots of an atom.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_REFERENCE_H
#define LMP_PLANTCELL_REFERENCE_H

#include "lmptype.h"
#include "pointers.h"

#include <string>
#include <vector>

namespace PlantCell {

class FluidModel;

class ReferenceStore : protected LAMMPS_NS::Pointers {
 public:
  enum Kind { BOND, ANGLE };
  ReferenceStore(LAMMPS_NS::LAMMPS *lmp, Kind kind);

  // find the fix (made by the user before read_data, or by the other style) or create it;
  // idempotent. Call when the box exists (e.g. at init).
  void attach();
  bool attached() const { return key_index >= 0; }
  // the line that creates the storage fix for this box (documented for read_data ... fix)
  static std::string fix_command(LAMMPS_NS::LAMMPS *lmp);

  // values of the entry of local atom i with these keys, nullptr if none
  const double *find(int i, const LAMMPS_NS::tagint *keys) const
  {
    const int *k = atom_keys()[i];
    for (int e = 0; e < nentries; e++, k += nkeys) {
      int n = 0;
      while (n < nkeys && (LAMMPS_NS::tagint) k[n] == keys[n]) n++;
      if (n == nkeys) return atom_values()[i] + e * nvalues;
    }
    return nullptr;
  }
  // new entry of local atom i (error if all entries are used); returns its values
  double *insert(int i, const LAMMPS_NS::tagint *keys);

 private:
  std::string name, style;
  int nkeys, nvalues, nentries;
  int key_index, value_index;    // indices of the custom arrays in atom->iarray / atom->darray
  int **atom_keys() const;
  double **atom_values() const;
};

// Position and mass of atoms by ID, wherever they are owned: collective over the world
// communicator. Owned atoms answer locally, the others through one pass of a ring of the
// (few) IDs missing on each rank, so it works before ghost atoms exist and never reads stale
// ghosts. Positions are the owners' (wrapped) coordinates: use minimum-image displacements.
struct AtomRecord {
  double x[3];
  double mass;    // inertial mass (InertialMass)
};
std::vector<AtomRecord> fetch_atoms(LAMMPS_NS::LAMMPS *lmp,
                                    const std::vector<LAMMPS_NS::tagint> &tags,
                                    const std::string &style);

// inertial masses of local atoms: the mass (per-atom rmass if the atom style has it, else
// per-type mass) times the integrator's inertia factor of the type (IntegratorModel); what the
// stable time steps of springs depend on. The integrator and its per-type factors are looked up
// once, when the table is made
class InertialMass {
 public:
  explicit InertialMass(LAMMPS_NS::LAMMPS *lmp);
  double operator()(int i) const;

 private:
  LAMMPS_NS::LAMMPS *lmp;
  std::vector<double> factor;    // per type (1..ntypes)
};

// The stiffness part of a wall style's coeff line, "<k_name> k" or "modulus E_w t T" at arg[1..]:
// either k > 0 (modulus 0) or the modulus and wall thickness t, both > 0, and optionally the
// out-of-plane thickness T > 0 (depth 0: not given).
// `style` ("Bond plantcell/wall") starts every error message; `next` is the first unread index.
struct WallStiffness {
  double k = 0.0, modulus = 0.0, wall_thickness = 0.0, depth = 0.0;
  int next = 0;
};
WallStiffness parse_wall_stiffness(LAMMPS_NS::LAMMPS *lmp, const char *style, const char *k_name,
                                   int narg, char **arg, const char *syntax);

// the out-of-plane thickness T of a modulus law of `type` now: the fluid model's (it owns T; a
// given value must equal its given thickness) or, without one, the given value (required)
double wall_law_depth(LAMMPS_NS::LAMMPS *lmp, const char *style, int type, double given,
                      const FluidModel *fluid);

}    // namespace PlantCell

#endif
