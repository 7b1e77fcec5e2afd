/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   bond_style plantcell/wall: stretching of the DEM cell wall, a linear spring plus a dashpot
   along the bond (laws in plantcell_wall.h):
     F_i = [-k (r - l0) - gamma ((v_i - v_j) . e)] e,   E = 1/2 k (r - l0)^2
   k given (k_s) or from the wall modulus, k = E_w t T / l_ref; l_ref given (rest) or the bond's
   initial length / prestretch. The drying fix scales the rest lengths and stiffnesses through
   PlantCell::WallModel: l0 = rest_factor l_ref, k = stiffness_factor k_ref, with one factor for
   all bonds or one per cell, looked up by the molecule ID of the bond's first atom (a scene
   without per-cell factors runs the loop without the look-up).
   The initial length of every bond is stored per atom (PlantCell::ReferenceStore), taken once
   when the bond is first seen, and kept by restart and data files.
   A type with `role lamella` is the middle lamella between cells (links that plantcell/create
   makes between facing wall particles): the same spring, k = E_ml w T / l0 with w the width of
   lamella a link stands for and l0 the created gap, untouched by the drying factors; with
   `break` it fails for good at a strain (r - l0)/l0 above the given one, as bond_style quartic
   does it: the bond type becomes 0 (the bond leaves the bond list, write_data and the bond count;
   the pair exclusion of its atoms stays, as the special lists are not rebuilt).
------------------------------------------------------------------------- */

#include "bond_plantcell_wall.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "plantcell_compat.h"
#include "plantcell_model.h"
#include "plantcell_reference.h"
#include "plantcell_wall.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace PlantCell;

static const char *const COEFF_SYNTAX =
    "'bond_coeff N k_s <k_s> | modulus <E_w> <t> [<T>] [rest <l0>|geometry] [prestretch <lambda>] "
    "[damping <gamma>] [role wall|lamella] [break <strain>]'";

/* ---------------------------------------------------------------------- */

BondPlantCellWall::BondPlantCellWall(LAMMPS *lmp) :
    Bond(lmp), k_direct(nullptr), modulus(nullptr), thickness(nullptr), depth(nullptr), fluid(nullptr), depth_used(0.0),
    modulus_area(nullptr), rest(nullptr), prestretch(nullptr), gamma(nullptr), lamella(nullptr), break_strain(nullptr), rest_factor(1.0),
    stiff_factor(1.0), damped(false), any_lamella(false), breakable(false), broken_total(0), broken_step(0),
    reference_ready(false), max_length(nullptr)
{
  writedata = 1;
  reinitflag = 0;
  store = new ReferenceStore(lmp, ReferenceStore::BOND);
}

/* ---------------------------------------------------------------------- */

BondPlantCellWall::~BondPlantCellWall()
{
  delete store;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k_direct);
    memory->destroy(modulus);
    memory->destroy(thickness);
    memory->destroy(depth);
    memory->destroy(modulus_area);
    memory->destroy(rest);
    memory->destroy(prestretch);
    memory->destroy(gamma);
    memory->destroy(lamella);
    memory->destroy(break_strain);
    memory->destroy(max_length);
  }
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes + 1;
  memory->create(setflag, n, "bond:setflag");
  memory->create(k_direct, n, "bond:k_direct");
  memory->create(modulus, n, "bond:modulus");
  memory->create(thickness, n, "bond:thickness");
  memory->create(depth, n, "bond:depth");
  memory->create(modulus_area, n, "bond:modulus_area");
  memory->create(rest, n, "bond:rest");
  memory->create(prestretch, n, "bond:prestretch");
  memory->create(gamma, n, "bond:gamma");
  memory->create(lamella, n, "bond:lamella");
  memory->create(break_strain, n, "bond:break_strain");
  memory->create(max_length, n, "bond:max_length");
  for (int i = 0; i < n; i++) {
    setflag[i] = 0;
    modulus[i] = thickness[i] = depth[i] = modulus_area[i] = rest[i] = gamma[i] = 0.0;
    k_direct[i] = max_length[i] = break_strain[i] = 0.0;
    prestretch[i] = 1.0;
    lamella[i] = 0;
  }
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::coeff(int narg, char **arg)
{
  if (narg < 3) error->all(FLERR, "Bond plantcell/wall: expected {}", COEFF_SYNTAX);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const WallStiffness stiffness =
      parse_wall_stiffness(lmp, "Bond plantcell/wall", "k_s", narg, arg, COEFF_SYNTAX);
  const double k_one = stiffness.k, e_one = stiffness.modulus;
  const double t_one = stiffness.wall_thickness, depth_one = stiffness.depth;
  int iarg = stiffness.next;

  double rest_one = 0.0, lambda_one = 1.0, gamma_one = 0.0, break_one = 0.0;
  int lamella_one = 0;
  bool lambda_set = false;
  while (iarg < narg) {
    const bool known = strcmp(arg[iarg], "rest") == 0 || strcmp(arg[iarg], "prestretch") == 0 ||
        strcmp(arg[iarg], "damping") == 0 || strcmp(arg[iarg], "role") == 0 ||
        strcmp(arg[iarg], "break") == 0;
    if (!known)
      error->all(FLERR, "Bond plantcell/wall: unknown keyword '{}'; expected {}", arg[iarg],
                 COEFF_SYNTAX);
    if (iarg + 2 > narg)
      error->all(FLERR, "Bond plantcell/wall: keyword '{}' needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "rest") == 0) {
      if (strcmp(arg[iarg + 1], "geometry") == 0)
        rest_one = 0.0;
      else {
        rest_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (rest_one <= 0.0)
          error->all(FLERR, "Bond plantcell/wall: rest length {} must be > 0 (or 'geometry')",
                     arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "prestretch") == 0) {
      lambda_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (lambda_one <= 0.0)
        error->all(FLERR, "Bond plantcell/wall: prestretch {} must be > 0", arg[iarg + 1]);
      lambda_set = true;
    } else if (strcmp(arg[iarg], "role") == 0) {
      if (strcmp(arg[iarg + 1], "wall") == 0)
        lamella_one = 0;
      else if (strcmp(arg[iarg + 1], "lamella") == 0)
        lamella_one = 1;
      else
        error->all(FLERR, "Bond plantcell/wall: role '{}' must be wall or lamella", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "break") == 0) {
      break_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (break_one <= 0.0)
        error->all(FLERR, "Bond plantcell/wall: break strain {} must be > 0", arg[iarg + 1]);
    } else {
      gamma_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (gamma_one < 0.0)
        error->all(FLERR, "Bond plantcell/wall: damping {} must be >= 0", arg[iarg + 1]);
    }
    iarg += 2;
  }
  if (lambda_set && rest_one > 0.0)
    error->all(FLERR, "Bond plantcell/wall: prestretch applies to 'rest geometry' only");
  if (break_one > 0.0 && !lamella_one)
    error->all(FLERR, "Bond plantcell/wall: break applies to 'role lamella' links only");

  for (int i = ilo; i <= ihi; i++) {
    k_direct[i] = k_one;
    modulus[i] = e_one;
    thickness[i] = t_one;
    depth[i] = depth_one;
    modulus_area[i] = e_one > 0.0 && depth_one > 0.0 ? stretching_stiffness(e_one, t_one, depth_one, 1.0) : 0.0;
    rest[i] = rest_one;
    prestretch[i] = lambda_one;
    gamma[i] = gamma_one;
    lamella[i] = lamella_one;
    break_strain[i] = break_one;
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::init_style()
{
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR,
               "Bond plantcell/wall needs an atom style with per-atom bond lists "
               "(e.g. atom_style hybrid angle sph), not a molecule template");
  damped = any_lamella = breakable = false;
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (!setflag[i]) continue;
    if (gamma[i] > 0.0) damped = true;
    if (lamella[i]) any_lamella = true;
    if (break_strain[i] > 0.0) breakable = true;
  }
  if (damped && !comm->ghost_velocity)
    error->all(FLERR,
               "Bond plantcell/wall: the dashpot (damping > 0) needs ghost-atom "
               "velocities; add 'comm_modify vel yes'");
  fluid = find_fluid_model(lmp);
  refresh_stiffness(true);
  store->attach();
  reference_ready = false;
}

/* ----------------------------------------------------------------------
   store the initial length of every local bond of this style that has none yet (collective)
------------------------------------------------------------------------- */

void BondPlantCellWall::ensure_reference()
{
  if (reference_ready) return;
  if (!store->attached()) store->attach();

  const int nlocal = atom->nlocal;
  std::vector<int> owners;
  std::vector<tagint> partners;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      const tagint partner = atom->bond_atom[i][m];
      if (store->find(i, &partner)) continue;
      owners.push_back(i);
      partners.push_back(partner);
    }
  const auto found = fetch_atoms(lmp, partners, "Bond plantcell/wall");
  double **x = atom->x;
  for (size_t n = 0; n < owners.size(); n++) {
    const int i = owners[n];
    double dx = x[i][0] - found[n].x[0];
    double dy = x[i][1] - found[n].x[1];
    double dz = x[i][2] - found[n].x[2];
    PlantCellCompat::minimum_image(domain, dx, dy, dz);
    const double length = sqrt(dx * dx + dy * dy + dz * dz);
    if (length <= 0.0)
      PlantCellCompat::error_one(
          lmp, FLERR,
          fmt::format("Bond plantcell/wall: atoms {} and {} coincide; no initial length",
                      atom->tag[i], partners[n]));
    store->insert(i, &partners[n])[0] = length;
  }

  // longest initial length per type, for equilibrium_distance()
  const int ntypes = atom->nbondtypes;
  std::vector<double> longest(ntypes + 1, 0.0);
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      const tagint partner = atom->bond_atom[i][m];
      longest[type] = MAX(longest[type], store->find(i, &partner)[0]);
    }
  MPI_Allreduce(longest.data(), max_length, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  reference_ready = true;
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::reference(int type, int owner, tagint partner, double &l_ref,
                                  double &k_ref) const
{
  if (rest[type] > 0.0)
    l_ref = rest[type];
  else {
    const double *initial = store->find(owner, &partner);
    if (!initial)
      PlantCellCompat::error_one(
          lmp, FLERR,
          fmt::format("Bond plantcell/wall: bond {}-{} has no stored initial length",
                      atom->tag[owner], partner));
    l_ref = initial[0] / prestretch[type];
  }
  k_ref = k_direct[type] + modulus_area[type] / l_ref;
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  refresh_stiffness(false);
  ensure_reference();
  const bool per_cell = !cell_rest_factor.empty() || !cell_stiff_factor.empty();
  // the instantiation for the terms of this run: dashpot, per-cell factors, lamella types
  auto run = [&](auto damped_tag) {
    constexpr bool D = decltype(damped_tag)::value;
    if (any_lamella)
      per_cell ? eval<D, true, true>(eflag, vflag) : eval<D, false, true>(eflag, vflag);
    else
      per_cell ? eval<D, true, false>(eflag, vflag) : eval<D, false, false>(eflag, vflag);
  };
  damped ? run(std::true_type{}) : run(std::false_type{});

  // links broken in this step on every rank leave the bond count (write_data, restart)
  if (breakable) {
    bigint broken_now = 0;
    MPI_Allreduce(&broken_step, &broken_now, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    broken_step = 0;
    if (broken_now) {
      atom->nbonds -= broken_now;
      broken_total += broken_now;
    }
  }
}

/* ----------------------------------------------------------------------
   bond n of the bond list (atoms i1, i2) fails: type 0 in the list and in the per-atom lists of
   its owned atoms (with newton_bond off each rank that has the bond does this for its own copy,
   from the same positions); counted once, on the rank of its first atom's copy
------------------------------------------------------------------------- */

void BondPlantCellWall::break_link(int n, int i1, int i2)
{
  int **bondlist = neighbor->bondlist;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  bondlist[n][2] = 0;
  auto clear = [&](int i, tagint partner) {
    for (int m = 0; m < atom->num_bond[i]; m++)
      if (atom->bond_atom[i][m] == partner) atom->bond_type[i][m] = 0;
  };
  clear(i1, tag[i2]);
  if (i2 < nlocal) clear(i2, tag[i1]);
  if (force->newton_bond || i2 < nlocal || tag[i1] < tag[i2]) broken_step++;
}

template <bool DAMPED, bool PER_CELL, bool LAMELLA>
void BondPlantCellWall::eval(int eflag, int /*vflag*/)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const tagint *tag = atom->tag;
  const tagint *molecule = atom->molecule;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double ebond = 0.0;

  for (int n = 0; n < nbondlist; n++) {
    // the bond list's first atom is owned and stores the bond (NTopoBond*)
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    const int type = bondlist[n][2];
    if (type <= 0) continue;

    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);

    double l_ref, k_ref;
    reference(type, i1, tag[i2], l_ref, k_ref);
    double l0, k;
    if (LAMELLA && lamella[type]) {
      l0 = l_ref;
      k = k_ref;
      if (break_strain[type] > 0.0 && r > (1.0 + break_strain[type]) * l0) {
        break_link(n, i1, i2);
        continue;
      }
    } else {
      l0 = (PER_CELL ? rest_length_factor(molecule[i1]) : rest_factor) * l_ref;
      k = (PER_CELL ? stiffness_factor(molecule[i1]) : stiff_factor) * k_ref;
    }

    double fr = spring_force(k, l0, r);
    if (DAMPED) {
      const double vn = ((v[i1][0] - v[i2][0]) * delx + (v[i1][1] - v[i2][1]) * dely +
                         (v[i1][2] - v[i2][2]) * delz) /
          r;
      fr += dashpot_force(gamma[type], vn);
    }
    const double fbond = r > 0.0 ? fr / r : 0.0;
    if (eflag) ebond = spring_energy(k, l0, r);

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }
    if (evflag) ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
  }
}

/* ----------------------------------------------------------------------
   energy of the spring; fforce includes the dashpot (the whole bond force / r)
------------------------------------------------------------------------- */

double BondPlantCellWall::single(int type, double rsq, int i, int j, double &fforce)
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  // the entry is at an owned atom that stores the bond
  int owner = i, partner = j;
  if (rest[type] <= 0.0 && (i >= nlocal || !store->find(i, &tag[j]))) {
    owner = j;
    partner = i;
  }
  double l_ref, k_ref;
  reference(type, owner, tag[partner], l_ref, k_ref);
  const tagint cell = atom->molecule_flag ? atom->molecule[owner] : 0;
  const double l0 = rest_factor_of(type, cell) * l_ref;
  const double k = stiffness_factor_of(type, cell) * k_ref;
  const double r = sqrt(rsq);
  double fr = spring_force(k, l0, r);
  if (gamma[type] > 0.0 && r > 0.0) {
    double **x = atom->x;
    double **v = atom->v;
    double delx = x[i][0] - x[j][0];
    double dely = x[i][1] - x[j][1];
    double delz = x[i][2] - x[j][2];
    PlantCellCompat::minimum_image(domain, delx, dely, delz);
    const double vn =
        ((v[i][0] - v[j][0]) * delx + (v[i][1] - v[j][1]) * dely + (v[i][2] - v[j][2]) * delz) / r;
    fr += dashpot_force(gamma[type], vn);
  }
  fforce = r > 0.0 ? fr / r : 0.0;
  return spring_energy(k, l0, r);
}

/* ---------------------------------------------------------------------- */

double BondPlantCellWall::equilibrium_distance(int type)
{
  // with `rest geometry`: the longest rest length once the initial lengths are known, else 0
  const double factor = lamella[type] ? 1.0
      : cell_rest_factor.empty()
      ? rest_factor
      : *std::max_element(cell_rest_factor.begin(), cell_rest_factor.end());
  if (rest[type] > 0.0) return factor * rest[type];
  return factor * max_length[type] / prestretch[type];
}

/* ---------------------------------------------------------------------- */

namespace {
void check_factor(Error *error, const char *what, double factor)
{
  if (!(factor > 0.0))
    error->all(FLERR, "Bond plantcell/wall: {} factor {} must be > 0", what, factor);
}
}    // namespace

void BondPlantCellWall::set_rest_length_factor(double factor)
{
  check_factor(error, "rest-length", factor);
  rest_factor = factor;
  cell_rest_factor.clear();
}

void BondPlantCellWall::set_stiffness_factor(double factor)
{
  check_factor(error, "stiffness", factor);
  stiff_factor = factor;
  cell_stiff_factor.clear();
}

void BondPlantCellWall::set_rest_length_factors(const std::vector<double> &per_molecule)
{
  check_cell_factors("rest-length", per_molecule);
  cell_rest_factor = per_molecule;
}

void BondPlantCellWall::set_stiffness_factors(const std::vector<double> &per_molecule)
{
  check_cell_factors("stiffness", per_molecule);
  cell_stiff_factor = per_molecule;
}

/* ----------------------------------------------------------------------
   per-cell factors: positive, and one for the molecule ID of every atom that stores a bond (the
   bond list's first atom) on any rank (collective)
------------------------------------------------------------------------- */

void BondPlantCellWall::check_cell_factors(const char *what,
                                           const std::vector<double> &per_molecule)
{
  if (!atom->molecule_flag)
    error->all(FLERR, "Bond plantcell/wall: per-cell {} factors need molecule IDs (cells)", what);
  tagint local = -1, largest = -1;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->num_bond[i] > 0) local = MAX(local, atom->molecule[i]);
  MPI_Allreduce(&local, &largest, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (largest >= (tagint) per_molecule.size())
    error->all(FLERR,
               "Bond plantcell/wall: {} per-cell {} factors (molecule IDs 0 to {}) do not "
               "cover the bonds of molecule ID {}",
               per_molecule.size(), what, (bigint) per_molecule.size() - 1, largest);
  for (double factor : per_molecule) check_factor(error, what, factor);
}

/* ----------------------------------------------------------------------
   smallest stable time step over all wall bonds, each with its own (cell's) stiffness factor
   (collective); may be called before init_style() and before the bond list exists: it walks the
   per-atom bond lists
------------------------------------------------------------------------- */

double BondPlantCellWall::timestep_limit()
{
  if (!allocated) error->all(FLERR, "Bond plantcell/wall: coefficients are not set");
  ensure_reference();
  std::vector<int> owners;
  std::vector<tagint> partners;
  std::vector<int> types;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      owners.push_back(i);
      partners.push_back(atom->bond_atom[i][m]);
      types.push_back(type);
    }
  const auto found = fetch_atoms(lmp, partners, "Bond plantcell/wall");
  const InertialMass inertial_mass(lmp);
  double dt = std::numeric_limits<double>::infinity();
  for (size_t n = 0; n < owners.size(); n++) {
    double l_ref, k_ref;
    reference(types[n], owners[n], partners[n], l_ref, k_ref);
    const double mi = inertial_mass(owners[n]);
    const double mj = found[n].mass;
    const tagint cell = atom->molecule_flag ? atom->molecule[owners[n]] : 0;
    dt = MIN(dt, spring_timestep(stiffness_factor_of(types[n], cell) * k_ref, mi, mj));
    if (gamma[types[n]] > 0.0) dt = MIN(dt, dashpot_timestep(gamma[types[n]], mi, mj));
  }
  double dt_all;
  MPI_Allreduce(&dt, &dt_all, 1, MPI_DOUBLE, MPI_MIN, world);
  return dt_all;
}

/* ----------------------------------------------------------------------
   the stiffness of the modulus laws at the slab thickness T of now: the fluid model's (which
   owns T and may change it while drying) or the given one; `check`: compare given values with
   the model's (init)
------------------------------------------------------------------------- */

void BondPlantCellWall::refresh_stiffness(bool check)
{
  if (!check && (!fluid || fluid->slab_thickness() == depth_used)) return;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && modulus[i] > 0.0)
      modulus_area[i] = stretching_stiffness(modulus[i], thickness[i],
                          wall_law_depth(lmp, "Bond plantcell/wall", i, depth[i], fluid), 1.0);
  depth_used = fluid ? fluid->slab_thickness() : 0.0;
}

/* ---------------------------------------------------------------------- */

void BondPlantCellWall::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->nbondtypes;
  for (double *a : {k_direct, modulus, thickness, depth, rest, prestretch, gamma, break_strain})
    fwrite(&a[1], sizeof(double), n, fp);
  fwrite(&lamella[1], sizeof(int), n, fp);
}

void BondPlantCellWall::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->nbondtypes;
  for (double *a : {k_direct, modulus, thickness, depth, rest, prestretch, gamma, break_strain}) {
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), n, fp, nullptr, error);
    MPI_Bcast(&a[1], n, MPI_DOUBLE, 0, world);
  }
  if (comm->me == 0) utils::sfread(FLERR, &lamella[1], sizeof(int), n, fp, nullptr, error);
  MPI_Bcast(&lamella[1], n, MPI_INT, 0, world);
  for (int i = 1; i <= n; i++) {
    modulus_area[i] = modulus[i] > 0.0 && depth[i] > 0.0
        ? stretching_stiffness(modulus[i], thickness[i], depth[i], 1.0)
        : 0.0;
    setflag[i] = 1;
  }
}

void BondPlantCellWall::write_restart_settings(FILE *fp)
{
  fwrite(&rest_factor, sizeof(double), 1, fp);
  fwrite(&stiff_factor, sizeof(double), 1, fp);
  fwrite(&broken_total, sizeof(bigint), 1, fp);
}

void BondPlantCellWall::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &rest_factor, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &stiff_factor, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &broken_total, sizeof(bigint), 1, fp, nullptr, error);
  }
  MPI_Bcast(&rest_factor, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&stiff_factor, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&broken_total, 1, MPI_LMP_BIGINT, 0, world);
}

/* ----------------------------------------------------------------------
   Bond Coeffs lines, read back by coeff(); the initial lengths are in the section of the
   storage fix, the drying factors are not kept (restart files keep the global ones; the drying
   fix sets the per-cell ones again at init)
------------------------------------------------------------------------- */

void BondPlantCellWall::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    std::string line = std::to_string(i);
    if (modulus[i] > 0.0)
      line += fmt::format(" modulus {} {} {}", modulus[i], thickness[i],
                          depth[i] > 0.0 ? depth[i] : fluid->given_thickness());
    else
      line += fmt::format(" k_s {}", k_direct[i]);
    if (rest[i] > 0.0)
      line += fmt::format(" rest {}", rest[i]);
    else
      line += fmt::format(" rest geometry prestretch {}", prestretch[i]);
    line += fmt::format(" damping {}", gamma[i]);
    if (lamella[i]) line += " role lamella";
    if (break_strain[i] > 0.0) line += fmt::format(" break {}", break_strain[i]);
    line += "\n";
    fputs(line.c_str(), fp);
  }
}
