/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   angle_style plantcell/bend: bending of the DEM cell wall, an angular spring on the signed
   angle theta at each wall particle (laws in plantcell_wall.h):
     E = 1/2 k_b (theta - theta0)^2,  theta = left angle of the path atom1 -> atom2 -> atom3
   k_b given (k_b) or from the wall modulus, k_b = E_w T t^3 / (12 l_ref), l_ref = mean initial
   length of the angle's two segments; theta0 given (rest, degrees) or the initial angle. The
   initial angle and length of every angle are stored per atom (PlantCell::ReferenceStore),
   taken once when the angle is first seen, and kept by restart and data files. 2-D only.
------------------------------------------------------------------------- */

#include "angle_plantcell_bend.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "neighbor.h"
#include "plantcell_compat.h"
#include "plantcell_model.h"
#include "plantcell_reference.h"
#include "plantcell_wall.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace PlantCell;
using MathConst::MY_PI;

static const char *const COEFF_SYNTAX =
    "'angle_coeff N k_b <k_b> | modulus <E_w> <t> [<T>] [rest <theta0 (degrees)>|geometry]'";

/* ---------------------------------------------------------------------- */

AnglePlantCellBend::AnglePlantCellBend(LAMMPS *lmp) :
    Angle(lmp), k_direct(nullptr), modulus(nullptr), thickness(nullptr), depth(nullptr), fluid(nullptr), depth_used(0.0),
    modulus_moment(nullptr), theta0(nullptr), reference_ready(false)
{
  writedata = 1;
  store = new ReferenceStore(lmp, ReferenceStore::ANGLE);
}

/* ---------------------------------------------------------------------- */

AnglePlantCellBend::~AnglePlantCellBend()
{
  delete store;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k_direct);
    memory->destroy(modulus);
    memory->destroy(thickness);
    memory->destroy(depth);
    memory->destroy(modulus_moment);
    memory->destroy(theta0);
  }
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::allocate()
{
  allocated = 1;
  const int n = atom->nangletypes + 1;
  memory->create(setflag, n, "angle:setflag");
  memory->create(k_direct, n, "angle:k_direct");
  memory->create(modulus, n, "angle:modulus");
  memory->create(thickness, n, "angle:thickness");
  memory->create(depth, n, "angle:depth");
  memory->create(modulus_moment, n, "angle:modulus_moment");
  memory->create(theta0, n, "angle:theta0");
  for (int i = 0; i < n; i++) {
    setflag[i] = 0;
    k_direct[i] = modulus[i] = thickness[i] = depth[i] = modulus_moment[i] = 0.0;
    theta0[i] = -1.0;
  }
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::coeff(int narg, char **arg)
{
  if (narg < 3) error->all(FLERR, "Angle plantcell/bend: expected {}", COEFF_SYNTAX);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nangletypes, ilo, ihi, error);

  const WallStiffness stiffness =
      parse_wall_stiffness(lmp, "Angle plantcell/bend", "k_b", narg, arg, COEFF_SYNTAX);
  const double k_one = stiffness.k, e_one = stiffness.modulus;
  const double t_one = stiffness.wall_thickness, depth_one = stiffness.depth;
  int iarg = stiffness.next;

  double theta_one = -1.0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "rest") != 0)
      error->all(FLERR, "Angle plantcell/bend: unknown keyword '{}'; expected {}", arg[iarg],
                 COEFF_SYNTAX);
    if (iarg + 2 > narg)
      error->all(FLERR, "Angle plantcell/bend: keyword '{}' needs a value", arg[iarg]);
    if (strcmp(arg[iarg + 1], "geometry") == 0)
      theta_one = -1.0;
    else {
      const double degrees = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (degrees < 0.0 || degrees >= 360.0)
        error->all(FLERR, "Angle plantcell/bend: rest angle {} must be in [0, 360) degrees",
                   arg[iarg + 1]);
      theta_one = degrees / 180.0 * MY_PI;
    }
    iarg += 2;
  }

  for (int i = ilo; i <= ihi; i++) {
    k_direct[i] = k_one;
    modulus[i] = e_one;
    thickness[i] = t_one;
    depth[i] = depth_one;
    modulus_moment[i] = e_one > 0.0 && depth_one > 0.0 ? bending_stiffness(e_one, t_one, depth_one, 1.0) : 0.0;
    theta0[i] = theta_one;
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::init_style()
{
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR,
               "Angle plantcell/bend needs an atom style with per-atom angle lists "
               "(e.g. atom_style hybrid angle sph), not a molecule template");
  if (domain->dimension != 2)
    error->all(FLERR, "Angle plantcell/bend: the signed bending angle needs dimension 2");
  fluid = find_fluid_model(lmp);
  refresh_stiffness(true);
  store->attach();
  reference_ready = false;
}

/* ----------------------------------------------------------------------
   store the initial angle and mean segment length of every local angle without them (collective)
------------------------------------------------------------------------- */

void AnglePlantCellBend::ensure_reference()
{
  if (reference_ready) return;
  if (!store->attached()) store->attach();

  std::vector<int> owners;
  std::vector<tagint> keys;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_angle[i]; m++) {
      const int type = atom->angle_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      const tagint key[3] = {atom->angle_atom1[i][m], atom->angle_atom2[i][m],
                             atom->angle_atom3[i][m]};
      if (store->find(i, key)) continue;
      owners.push_back(i);
      keys.insert(keys.end(), key, key + 3);
    }
  const auto found = fetch_atoms(lmp, keys, "Angle plantcell/bend");
  double **x = atom->x;
  for (size_t n = 0; n < owners.size(); n++) {
    const int i = owners[n];
    double p[3][3];    // atoms 1, 2, 3 as images closest to the owner
    for (int a = 0; a < 3; a++) {
      double d[3] = {found[3 * n + a].x[0] - x[i][0], found[3 * n + a].x[1] - x[i][1],
                     found[3 * n + a].x[2] - x[i][2]};
      PlantCellCompat::minimum_image(domain, d[0], d[1], d[2]);
      for (int c = 0; c < 3; c++) p[a][c] = x[i][c] + d[c];
    }
    const double s1x = p[1][0] - p[0][0], s1y = p[1][1] - p[0][1];
    const double s2x = p[2][0] - p[1][0], s2y = p[2][1] - p[1][1];
    const double l1 = sqrt(s1x * s1x + s1y * s1y), l2 = sqrt(s2x * s2x + s2y * s2y);
    if (l1 <= 0.0 || l2 <= 0.0)
      PlantCellCompat::error_one(
          lmp, FLERR,
          fmt::format("Angle plantcell/bend: angle {}-{}-{} has coinciding atoms", keys[3 * n],
                      keys[3 * n + 1], keys[3 * n + 2]));
    double *ref = store->insert(i, &keys[3 * n]);
    ref[0] = bend_geometry(s1x, s1y, s2x, s2y).theta;
    ref[1] = 0.5 * (l1 + l2);
  }
  reference_ready = true;
}

/* ---------------------------------------------------------------------- */

// the stored reference of an angle is at its centre atom if owned, else at an owned end atom
// (with newton_bond on the centre stores the angle and is owned; off, all three store it)
int AnglePlantCellBend::owner_of(int i1, int i2, int i3) const
{
  const int nlocal = atom->nlocal;
  if (i2 < nlocal) return i2;
  return i1 < nlocal ? i1 : i3;
}

void AnglePlantCellBend::reference(int type, int owner, const tagint *keys, double &theta_ref,
                                   double &k_ref) const
{
  if (theta0[type] >= 0.0 && modulus[type] == 0.0) {
    theta_ref = theta0[type];
    k_ref = k_direct[type];
    return;
  }
  const double *ref = store->find(owner, keys);
  if (!ref)
    PlantCellCompat::error_one(
        lmp, FLERR,
        fmt::format("Angle plantcell/bend: angle {}-{}-{} has no stored initial shape", keys[0],
                    keys[1], keys[2]));
  theta_ref = theta0[type] >= 0.0 ? theta0[type] : ref[0];
  k_ref = k_direct[type] + modulus_moment[type] / ref[1];
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  refresh_stiffness(false);
  ensure_reference();

  double **x = atom->x;
  double **f = atom->f;
  const tagint *tag = atom->tag;
  int **anglelist = neighbor->anglelist;
  const int nanglelist = neighbor->nanglelist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double eangle = 0.0;

  for (int n = 0; n < nanglelist; n++) {
    const int i1 = anglelist[n][0];
    const int i2 = anglelist[n][1];
    const int i3 = anglelist[n][2];
    const int type = anglelist[n][3];

    // the angle list holds the closest images: no minimum image needed
    const double s1x = x[i2][0] - x[i1][0], s1y = x[i2][1] - x[i1][1];
    const double s2x = x[i3][0] - x[i2][0], s2y = x[i3][1] - x[i2][1];
    const tagint keys[3] = {tag[i1], tag[i2], tag[i3]};
    double theta_ref, k;
    reference(type, owner_of(i1, i2, i3), keys, theta_ref, k);

    const BendGeometry g = bend_geometry(s1x, s1y, s2x, s2y);
    const double moment = bend_moment(k, theta_ref, g.theta);
    double f1[3] = {moment * g.ga[0], moment * g.ga[1], 0.0};
    double f3[3] = {moment * g.gb[0], moment * g.gb[1], 0.0};
    if (eflag) eangle = bend_energy(k, theta_ref, g.theta);

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += f1[0];
      f[i1][1] += f1[1];
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= f1[0] + f3[0];
      f[i2][1] -= f1[1] + f3[1];
    }
    if (newton_bond || i3 < nlocal) {
      f[i3][0] += f3[0];
      f[i3][1] += f3[1];
    }
    if (evflag)
      ev_tally(i1, i2, i3, nlocal, newton_bond, eangle, f1, f3, -s1x, -s1y, 0.0, s2x, s2y, 0.0);
  }
}

/* ---------------------------------------------------------------------- */

double AnglePlantCellBend::single(int type, int i1, int i2, int i3)
{
  double **x = atom->x;
  double s1x = x[i2][0] - x[i1][0], s1y = x[i2][1] - x[i1][1], s1z = 0.0;
  double s2x = x[i3][0] - x[i2][0], s2y = x[i3][1] - x[i2][1], s2z = 0.0;
  PlantCellCompat::minimum_image(domain, s1x, s1y, s1z);
  PlantCellCompat::minimum_image(domain, s2x, s2y, s2z);
  const tagint keys[3] = {atom->tag[i1], atom->tag[i2], atom->tag[i3]};
  double theta_ref, k;
  reference(type, owner_of(i1, i2, i3), keys, theta_ref, k);
  return bend_energy(k, theta_ref, bend_geometry(s1x, s1y, s2x, s2y).theta);
}

/* ---------------------------------------------------------------------- */

double AnglePlantCellBend::equilibrium_angle(int type)
{
  return theta0[type] >= 0.0 ? theta0[type] : MY_PI;
}

/* ----------------------------------------------------------------------
   smallest stable time step over all wall angles (collective); may be called before
   init_style() and before the angle list exists: it walks the per-atom angle lists
------------------------------------------------------------------------- */

double AnglePlantCellBend::timestep_limit()
{
  if (!allocated) error->all(FLERR, "Angle plantcell/bend: coefficients are not set");
  ensure_reference();
  std::vector<int> owners, types;
  std::vector<tagint> keys;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_angle[i]; m++) {
      const int type = atom->angle_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      owners.push_back(i);
      types.push_back(type);
      keys.push_back(atom->angle_atom1[i][m]);
      keys.push_back(atom->angle_atom2[i][m]);
      keys.push_back(atom->angle_atom3[i][m]);
    }
  const auto found = fetch_atoms(lmp, keys, "Angle plantcell/bend");
  double dt = std::numeric_limits<double>::infinity();
  for (size_t n = 0; n < owners.size(); n++) {
    double theta_ref, k;
    reference(types[n], owners[n], &keys[3 * n], theta_ref, k);
    const double length = store->find(owners[n], &keys[3 * n])[1];
    const double m = MIN(found[3 * n].mass, MIN(found[3 * n + 1].mass, found[3 * n + 2].mass));
    dt = MIN(dt, bending_timestep(k, length, m));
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

void AnglePlantCellBend::refresh_stiffness(bool check)
{
  if (!check && (!fluid || fluid->slab_thickness() == depth_used)) return;
  for (int i = 1; i <= atom->nangletypes; i++)
    if (setflag[i] && modulus[i] > 0.0)
      modulus_moment[i] = bending_stiffness(modulus[i], thickness[i],
                          wall_law_depth(lmp, "Angle plantcell/bend", i, depth[i], fluid), 1.0);
  depth_used = fluid ? fluid->slab_thickness() : 0.0;
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::write_restart(FILE *fp)
{
  const int n = atom->nangletypes;
  for (double *a : {k_direct, modulus, thickness, depth, theta0})
    fwrite(&a[1], sizeof(double), n, fp);
}

void AnglePlantCellBend::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->nangletypes;
  for (double *a : {k_direct, modulus, thickness, depth, theta0}) {
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), n, fp, nullptr, error);
    MPI_Bcast(&a[1], n, MPI_DOUBLE, 0, world);
  }
  for (int i = 1; i <= n; i++) {
    modulus_moment[i] = modulus[i] > 0.0 && depth[i] > 0.0
        ? bending_stiffness(modulus[i], thickness[i], depth[i], 1.0)
        : 0.0;
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void AnglePlantCellBend::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nangletypes; i++) {
    std::string line = std::to_string(i);
    if (modulus[i] > 0.0)
      line += fmt::format(" modulus {} {} {}", modulus[i], thickness[i],
                          depth[i] > 0.0 ? depth[i] : fluid->given_thickness());
    else
      line += fmt::format(" k_b {}", k_direct[i]);
    if (theta0[i] >= 0.0)
      line += fmt::format(" rest {}\n", theta0[i] / MY_PI * 180.0);
    else
      line += " rest geometry\n";
    fputs(line.c_str(), fp);
  }
}
