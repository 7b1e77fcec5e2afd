/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Per-atom reference state of the wall styles and the fetch of atoms by ID (see the header).
------------------------------------------------------------------------- */

#include "plantcell_reference.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "plantcell_compat.h"
#include "plantcell_model.h"

#include <climits>
#include <cstring>

using namespace LAMMPS_NS;
using namespace PlantCell;

/* ---------------------------------------------------------------------- */

ReferenceStore::ReferenceStore(LAMMPS *lmp, Kind kind) :
    Pointers(lmp), name(kind == BOND ? "plantcell_wall" : "plantcell_bend"),
    style(kind == BOND ? "Bond plantcell/wall" : "Angle plantcell/bend"),
    nkeys(kind == BOND ? 1 : 3), nvalues(kind == BOND ? 1 : 2), nentries(0), key_index(-1),
    value_index(-1)
{
}

/* ---------------------------------------------------------------------- */

static const char *const FIX_ID = "PLANTCELL_REST";

std::string ReferenceStore::fix_command(LAMMPS *lmp)
{
  const int nb = MAX(1, lmp->atom->bond_per_atom), na = MAX(1, lmp->atom->angle_per_atom);
  return fmt::format("fix {} all property/atom i2_plantcell_wall_key {} d2_plantcell_wall_value {} "
                     "i2_plantcell_bend_key {} d2_plantcell_bend_value {}",
                     FIX_ID, nb, nb, 3 * na, 2 * na);
}

/* ---------------------------------------------------------------------- */

void ReferenceStore::attach()
{
  if (atom->map_tag_max > INT_MAX)
    error->all(FLERR, "{}: atom IDs above {} are not supported (reference keys are int)", style,
               INT_MAX);
  if (modify->find_fix(FIX_ID) < 0) modify->add_fix(fix_command(lmp).substr(4));

  int flag, kcols, vcols;
  const int ki = atom->find_custom((name + "_key").c_str(), flag, kcols);
  const bool key_ok = ki >= 0 && flag == 0 && kcols > 0 && kcols % nkeys == 0;
  const int vi = atom->find_custom((name + "_value").c_str(), flag, vcols);
  const bool value_ok = vi >= 0 && flag == 1 && key_ok && vcols == kcols / nkeys * nvalues;
  if (!value_ok)
    error->all(FLERR,
               "{}: fix {} does not hold the per-atom reference arrays of the wall styles; "
               "create it as '{}' (or let the styles create it)",
               style, FIX_ID, fix_command(lmp));
  key_index = ki;
  value_index = vi;
  nentries = kcols / nkeys;
}

/* ---------------------------------------------------------------------- */

int **ReferenceStore::atom_keys() const
{
  return atom->iarray[key_index];
}

double **ReferenceStore::atom_values() const
{
  return atom->darray[value_index];
}

/* ---------------------------------------------------------------------- */

double *ReferenceStore::insert(int i, const tagint *keys)
{
  int *k = atom_keys()[i];
  for (int e = 0; e < nentries; e++, k += nkeys) {
    if (k[0] != 0) continue;
    for (int n = 0; n < nkeys; n++) k[n] = (int) keys[n];
    return atom_values()[i] + e * nvalues;
  }
  PlantCellCompat::error_one(
      lmp, FLERR,
      fmt::format(
          "{}: atom {} needs more than {} reference entries; the per-atom storage fix {} was "
          "created for fewer bonds/angles per atom",
          style, atom->tag[i], nentries, FIX_ID));
  return nullptr;
}

/* ---------------------------------------------------------------------- */

PlantCell::InertialMass::InertialMass(LAMMPS *lmp) : lmp(lmp), factor(lmp->atom->ntypes + 1, 1.0)
{
  if (const IntegratorModel *inertia = find_integrator_model(lmp))
    for (int t = 1; t <= lmp->atom->ntypes; t++) factor[t] = inertia->inertia_factor(t);
}

double PlantCell::InertialMass::operator()(int i) const
{
  const Atom *atom = lmp->atom;
  const int t = atom->type[i];
  return (atom->rmass ? atom->rmass[i] : atom->mass[t]) * factor[t];
}

/* ---------------------------------------------------------------------- */

namespace {

// one ring record: ID, found flag, position, mass
struct RingRecord {
  double tag, found, x[3], mass;
};

struct RingContext {
  LAMMPS *lmp;
  const InertialMass &inertial_mass;
};

void fill_owned(int n, char *buf, void *ptr)
{
  const RingContext &context = *static_cast<RingContext *>(ptr);
  Atom *atom = context.lmp->atom;
  auto *rec = reinterpret_cast<RingRecord *>(buf);
  for (int r = 0; r < n; r++) {
    if (rec[r].found != 0.0) continue;
    const int j = atom->map((tagint) rec[r].tag);
    if (j < 0 || j >= atom->nlocal) continue;
    rec[r].found = 1.0;
    for (int d = 0; d < 3; d++) rec[r].x[d] = atom->x[j][d];
    rec[r].mass = context.inertial_mass(j);
  }
}

}    // namespace

std::vector<AtomRecord> PlantCell::fetch_atoms(LAMMPS *lmp, const std::vector<tagint> &tags,
                                               const std::string &style)
{
  Atom *atom = lmp->atom;
  std::vector<AtomRecord> out(tags.size());
  std::vector<RingRecord> missing;
  std::vector<size_t> where;
  const InertialMass inertial_mass(lmp);
  for (size_t n = 0; n < tags.size(); n++) {
    const int j = atom->map(tags[n]);
    if (j >= 0 && j < atom->nlocal) {
      for (int d = 0; d < 3; d++) out[n].x[d] = atom->x[j][d];
      out[n].mass = inertial_mass(j);
    } else {
      missing.push_back({(double) tags[n], 0.0, {0.0, 0.0, 0.0}, 0.0});
      where.push_back(n);
    }
  }
  // collective: every rank takes part even with nothing missing (Comm::ring returns early
  // everywhere when no rank has data)
  RingContext context{lmp, inertial_mass};
  lmp->comm->ring((int) missing.size(), sizeof(RingRecord), missing.data(), 0, fill_owned,
                  missing.data(), &context, 0);
  for (size_t r = 0; r < missing.size(); r++) {
    if (missing[r].found == 0.0)
      PlantCellCompat::error_one(
          lmp, FLERR,
          fmt::format("{}: atom {} of a bond or angle does not exist (lost atom?)", style,
                      (tagint) missing[r].tag));
    AtomRecord &a = out[where[r]];
    for (int d = 0; d < 3; d++) a.x[d] = missing[r].x[d];
    a.mass = missing[r].mass;
  }
  return out;
}

/* ---------------------------------------------------------------------- */

WallStiffness PlantCell::parse_wall_stiffness(LAMMPS *lmp, const char *style, const char *k_name,
                                              int narg, char **arg, const char *syntax)
{
  Error *error = lmp->error;
  WallStiffness w;
  if (strcmp(arg[1], k_name) == 0) {
    w.k = utils::numeric(FLERR, arg[2], false, lmp);
    if (w.k <= 0.0) error->all(FLERR, "{}: {} = {} must be > 0", style, k_name, arg[2]);
    w.next = 3;
  } else if (strcmp(arg[1], "modulus") == 0) {
    if (narg < 4) error->all(FLERR, "{}: 'modulus' needs E_w t [T]; expected {}", style, syntax);
    w.modulus = utils::numeric(FLERR, arg[2], false, lmp);
    w.wall_thickness = utils::numeric(FLERR, arg[3], false, lmp);
    if (w.modulus <= 0.0) error->all(FLERR, "{}: E_w = {} must be > 0", style, arg[2]);
    if (w.wall_thickness <= 0.0)
      error->all(FLERR, "{}: wall thickness t = {} must be > 0", style, arg[3]);
    w.next = 4;
    // T is optional: pair_style plantcell/sph owns it
    if (narg > 4 && utils::is_double(arg[4])) {
      w.depth = utils::numeric(FLERR, arg[4], false, lmp);
      if (w.depth <= 0.0)
        error->all(FLERR, "{}: out-of-plane thickness T = {} must be > 0", style, arg[4]);
      w.next = 5;
    }
  } else
    error->all(FLERR, "{}: unknown stiffness '{}' ({} or modulus); expected {}", style, arg[1],
               k_name, syntax);
  return w;
}

/* ---------------------------------------------------------------------- */

double PlantCell::wall_law_depth(LAMMPS *lmp, const char *style, int type, double given,
                                 const FluidModel *fluid)
{
  if (fluid) {
    if (given > 0.0)
      check_owned(lmp, fmt::format("{} (type {})", style, type), "out-of-plane thickness T", given,
                  fluid->given_thickness());
    return fluid->slab_thickness();
  }
  if (given <= 0.0)
    lmp->error->all(FLERR,
                    "{}: type {} needs the out-of-plane thickness T: give it as 'modulus E_w t T' "
                    "or define pair_style plantcell/sph (which owns it)",
                    style, type);
  return given;
}
