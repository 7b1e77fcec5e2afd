/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   fix plantcell/integrate: velocity Verlet for SPH particles in which the density is advanced
   like a position, from the drift velocity, before the forces:
     initial:   v(t+dt/2) = v(t) + dt/2 a(t);  x(t+dt) = x(t) + dt v(t+dt/2)
     pre_force: rho(t+dt) = rho(t) + dt drho/dt[x(t+dt/2), v(t+dt/2)]   (continuity sums of the
                pair at the midpoint of the drift: the midpoint rule)
                vest = v(t+dt/2) + dt/2 a(t)  (the v(t+dt) the viscous forces use, as fix sph)
     forces at x(t+dt), rho(t+dt), vest  ->  a(t+dt)
     final:     v(t+dt) = v(t+dt/2) + dt/2 a(t+dt)
   Time-reversible and second order, like Verlet for (x, rho) as positions: the acoustic modes
   keep their energy. A scheme with one pair pass per step must predict the density for the
   forces (its rate needs the new velocities, which need the forces); predictor schemes
   anti-damp the acoustic modes: fix sph (half-step density, first order), and `scheme
   predictor` of this fix (rho(t) + dt drho(t), trapezoidal corrector, second order), whose
   energy gain grows as omega^4 dt^3 and is larger than the viscous loss for stiff fluids (bulk
   modulus x100 at half its acoustic limit). The extra pass of `scheme midpoint` (the default) is
   the continuity sum alone (FluidModel::density_rate); `scheme predictor` saves it where
   damping outweighs the anti-damping (the damped drying scenes).
------------------------------------------------------------------------- */

#include "fix_plantcell_integrate.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair.h"
#include "plantcell_compat.h"
#include "plantcell_model.h"
#include "plantcell_relax.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixPlantCellIntegrate::FixPlantCellIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), scheme(MIDPOINT), fluid(nullptr), half_kick(nullptr), drho_start(nullptr),
    rate(nullptr), nmax_rate(0), fire(nullptr), fire_parts(PARTS_ALL), wall_inertia(1.0)
{
  // fix ID group plantcell/integrate [scheme midpoint|predictor] [relax none|fire]
  //     [alpha A] [delay N] [parts all|role|cell] [wall_inertia F]
  double alpha_start = 0.1;
  int delay = 5;
  bool fire_given = false, fire_option = false;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (key != "scheme" && key != "relax" && key != "alpha" && key != "delay" && key != "parts" &&
        key != "wall_inertia")
      error->all(FLERR,
                 "Fix plantcell/integrate: unknown keyword '{}' (scheme, relax, alpha, delay, "
                 "parts, wall_inertia)",
                 key);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix plantcell/integrate: keyword {} needs a value", key);
    const std::string value = arg[iarg + 1];
    if (key == "scheme") {
      if (value == "midpoint")
        scheme = MIDPOINT;
      else if (value == "predictor")
        scheme = PREDICTOR;
      else
        error->all(FLERR, "Fix plantcell/integrate: scheme '{}' must be midpoint or predictor",
                   value);
    } else if (key == "relax") {
      if (value != "none" && value != "fire")
        error->all(FLERR, "Fix plantcell/integrate: relax '{}' must be none or fire", value);
      fire_given = value == "fire";
    } else if (key == "alpha") {
      alpha_start = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(alpha_start > 0.0 && alpha_start < 1.0))
        error->all(FLERR, "Fix plantcell/integrate: alpha {} must be in (0, 1)", value);
      fire_option = true;
    } else if (key == "parts") {
      if (value == "all")
        fire_parts = PARTS_ALL;
      else if (value == "role")
        fire_parts = PARTS_ROLE;
      else if (value == "cell")
        fire_parts = PARTS_CELL;
      else
        error->all(FLERR, "Fix plantcell/integrate: parts '{}' must be all, role or cell", value);
      fire_option = true;
    } else if (key == "wall_inertia") {
      wall_inertia = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(wall_inertia >= 1.0 && wall_inertia <= 1e4))
        error->all(FLERR, "Fix plantcell/integrate: wall_inertia {} must be in [1, 1e4]", value);
    } else {
      delay = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (delay < 0) error->all(FLERR, "Fix plantcell/integrate: delay {} must be >= 0", value);
      fire_option = true;
    }
  }
  if (fire_option && !fire_given)
    error->all(FLERR, "Fix plantcell/integrate: alpha, delay and parts are options of relax fire");
  if (fire_parts == PARTS_CELL && !atom->molecule_flag)
    error->all(FLERR, "Fix plantcell/integrate: parts cell needs molecule IDs (the cells)");
  if (fire_given) {
    fire = new PlantCell::FireControl(alpha_start, delay);
    restart_global = 1;
  }
  if (!atom->rho_flag || !atom->vest_flag)
    error->all(FLERR, "Fix plantcell/integrate requires atom_style sph (or hybrid ... sph)");
  time_integrate = 1;
  maxexchange = 4;
  comm_forward = 4;
  comm_reverse = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

/* ---------------------------------------------------------------------- */

FixPlantCellIntegrate::~FixPlantCellIntegrate()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(half_kick);
  memory->destroy(drho_start);
  memory->destroy(rate);
  delete fire;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellIntegrate::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | PRE_FORCE;    // PRE_FORCE: setup_pre_force
}

/* ---------------------------------------------------------------------- */

void FixPlantCellIntegrate::init()
{
  if (force->ftm2v != 1.0)
    error->all(FLERR,
               "Fix plantcell/integrate requires a unit style with ftm2v = 1 (lj, si, cgs, "
               "micro, nano); this run has units {}",
               update->unit_style);
  fluid = PlantCell::find_fluid_model(lmp);
  if (!fluid && scheme == MIDPOINT)
    error->all(FLERR,
               "Fix plantcell/integrate requires pair_style plantcell/sph (its continuity sums "
               "advance the density)");
  if (!fluid && wall_inertia != 1.0)
    error->all(FLERR,
               "Fix plantcell/integrate: wall_inertia needs pair_style plantcell/sph (it gives "
               "the types their wall role)");
  if (fire && fire_parts != PARTS_ALL && !fluid)
    error->all(FLERR,
               "Fix plantcell/integrate: parts role and cell need pair_style plantcell/sph (it "
               "gives the types their roles)");
  inertia.assign(atom->ntypes + 1, 1.0);
  wall_type.assign(atom->ntypes + 1, 0);
  for (int t = 1; t <= atom->ntypes; t++)
    if (fluid && fluid->role(t) == PlantCell::WALL) {
      inertia[t] = wall_inertia;
      wall_type[t] = 1;
    }
  reset_dt();
}

void FixPlantCellIntegrate::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt;
}

/* ----------------------------------------------------------------------
   the SPH forces of the setup use vest: the current velocity
------------------------------------------------------------------------- */

void FixPlantCellIntegrate::setup_pre_force(int)
{
  double **v = atom->v, **vest = atom->vest;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; d++) vest[i][d] = v[i][d];
  if (fire) count_fire_parts();
}

/* ----------------------------------------------------------------------
   relax fire: one FIRE control per part (all atoms, per role, or per cell and role), counted
   at every setup (the cells do not change within a run); restored controls are kept
------------------------------------------------------------------------- */

void FixPlantCellIntegrate::count_fire_parts()
{
  int nparts = 1;
  if (fire_parts == PARTS_ROLE) nparts = 2;
  if (fire_parts == PARTS_CELL) {
    tagint local_max = 0, cells;
    for (int i = 0; i < atom->nlocal; i++) local_max = MAX(local_max, atom->molecule[i]);
    MPI_Allreduce(&local_max, &cells, 1, MPI_LMP_TAGINT, MPI_MAX, world);
    nparts = 2 * (int) (cells + 1);    // molecule 0: atoms outside a cell
  }
  if ((int) fires.size() != nparts) fires.assign(nparts, *fire);
  sums.assign(3 * nparts, 0.0);
  mixes.resize(nparts);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellIntegrate::initial_integrate(int)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **vest = atom->vest;
  double *rho = atom->rho, *drho = atom->drho;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const bool predictor = scheme == PREDICTOR;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / ((rmass ? rmass[i] : mass[type[i]]) * inertia[type[i]]);
    if (predictor) {
      // the density the forces see predicted to the full step
      drho_start[i] = drho[i];
      rho[i] += dtv * drho[i];
    }
    for (int d = 0; d < 3; d++) {
      const double kick = dtfm * f[i][d];
      if (predictor)
        vest[i][d] = v[i][d] + 2.0 * kick;    // v(t) + dt a(t), as fix sph
      else
        half_kick[i][d] = kick;
      v[i][d] += kick;
      x[i][d] += dtv * v[i][d];
      if (!predictor) vest[i][d] = v[i][d];    // the drift velocity, sent to the ghosts with x
    }
  }
}

/* ----------------------------------------------------------------------
   after the communication of x and vest: the density over the drift, then vest = v(t+dt)
   estimated for the forces; ghosts get both
------------------------------------------------------------------------- */

void FixPlantCellIntegrate::pre_force(int)
{
  if (scheme == PREDICTOR) return;
  if (atom->nmax > nmax_rate) {
    nmax_rate = atom->nmax;
    memory->destroy(rate);
    memory->create(rate, nmax_rate, "plantcell/integrate:rate");
  }
  fluid->density_rate(rate, 0.5 * dtv);
  if (force->newton_pair) PlantCellCompat::reverse_comm(comm, this);
  double **v = atom->v, **vest = atom->vest;
  double *rho = atom->rho;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    rho[i] += dtv * rate[i];
    for (int d = 0; d < 3; d++) vest[i][d] = v[i][d] + half_kick[i][d];
  }
  PlantCellCompat::forward_comm(comm, this);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellIntegrate::final_integrate()
{
  double **v = atom->v, **f = atom->f;
  double *rho = atom->rho;
  const double *drho = atom->drho;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const bool predictor = scheme == PREDICTOR;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / ((rmass ? rmass[i] : mass[type[i]]) * inertia[type[i]]);
    // predictor: the trapezoidal density replaces the full Euler step of the prediction
    if (predictor) rho[i] += dtf * (drho[i] - drho_start[i]);
    for (int d = 0; d < 3; d++) v[i][d] += dtfm * f[i][d];
  }
  if (fire) steer();
}

/* ----------------------------------------------------------------------
   relax fire: the FIRE velocity control of the group after the step (plantcell_relax.h)
------------------------------------------------------------------------- */

void FixPlantCellIntegrate::steer()
{
  double **v = atom->v;
  const double *const *f = atom->f;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *molecule = atom->molecule;
  const int nparts = (int) fires.size();    // count_fire_parts() at setup
  // the part of an atom: one for all, or its role (fluid 0, wall 1), or its cell's and role's
  auto part = [&](int i) {
    if (fire_parts == PARTS_ALL) return 0;
    const int role = wall_type[type[i]];
    return fire_parts == PARTS_ROLE ? role : 2 * (int) molecule[i] + role;
  };
  std::fill(sums.begin(), sums.end(), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *sum = &sums[3 * part(i)];
    for (int d = 0; d < 3; d++) {
      sum[0] += f[i][d] * v[i][d];
      sum[1] += v[i][d] * v[i][d];
      sum[2] += f[i][d] * f[i][d];
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), 3 * nparts, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < nparts; k++)
    mixes[k] = sums[3 * k + 1] > 0.0 ? fires[k].step(sums[3 * k], sums[3 * k + 1], sums[3 * k + 2])
                                     : PlantCell::FireControl::Mix{1.0, 0.0, false};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const PlantCell::FireControl::Mix &mix = mixes[part(i)];
    for (int d = 0; d < 3; d++) v[i][d] = mix.v_scale * v[i][d] + mix.f_scale * f[i][d];
  }
}

/* ----------------------------------------------------------------------
   relax fire: its state (alpha, the downhill count), so that a restart continues identically
------------------------------------------------------------------------- */

void FixPlantCellIntegrate::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  std::vector<double> buf{(double) fires.size()};
  for (const PlantCell::FireControl &control : fires) {
    const PlantCell::FireControl::State s = control.state();
    buf.insert(buf.end(), {s.alpha, (double) s.n_downhill, (double) s.stops});
  }
  const int size = (int) (buf.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(buf.data(), sizeof(double), buf.size(), fp);
}

void FixPlantCellIntegrate::restart(char *raw)
{
  if (!fire) return;    // the restarted run relaxes otherwise
  const double *buf = reinterpret_cast<const double *>(raw);
  fires.assign((size_t) buf[0], *fire);
  for (size_t k = 0; k < fires.size(); k++)
    fires[k].restore({buf[1 + 3 * k], (long long) buf[2 + 3 * k], (long long) buf[3 + 3 * k]});
}

/* ---------------------------------------------------------------------- */

double FixPlantCellIntegrate::inertia_factor(int type) const
{
  if (wall_inertia == 1.0) return 1.0;
  // also before init() (the pair style's time-step check may come first): from the roles
  const PlantCell::FluidModel *model = PlantCell::find_fluid_model(lmp);
  return model && model->role(type) == PlantCell::WALL ? wall_inertia : 1.0;
}

/* ---------------------------------------------------------------------- */

double FixPlantCellIntegrate::memory_usage()
{
  return 4.0 * atom->nmax * sizeof(double) + (double) nmax_rate * sizeof(double);
}

void FixPlantCellIntegrate::grow_arrays(int nmax)
{
  memory->grow(half_kick, nmax, 3, "plantcell/integrate:half_kick");
  memory->grow(drho_start, nmax, "plantcell/integrate:drho_start");
}

void FixPlantCellIntegrate::copy_arrays(int i, int j, int)
{
  for (int d = 0; d < 3; d++) half_kick[j][d] = half_kick[i][d];
  drho_start[j] = drho_start[i];
}

int FixPlantCellIntegrate::pack_exchange(int i, double *buf)
{
  for (int d = 0; d < 3; d++) buf[d] = half_kick[i][d];
  buf[3] = drho_start[i];
  return 4;
}

int FixPlantCellIntegrate::unpack_exchange(int nlocal, double *buf)
{
  for (int d = 0; d < 3; d++) half_kick[nlocal][d] = buf[d];
  drho_start[nlocal] = buf[3];
  return 4;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellIntegrate::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  const double *rho = atom->rho;
  double **vest = atom->vest;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    buf[m++] = rho[i];
    for (int d = 0; d < 3; d++) buf[m++] = vest[i][d];
  }
  return m;
}

void FixPlantCellIntegrate::unpack_forward_comm(int n, int first, double *buf)
{
  double *rho = atom->rho;
  double **vest = atom->vest;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    rho[i] = buf[m++];
    for (int d = 0; d < 3; d++) vest[i][d] = buf[m++];
  }
}

int FixPlantCellIntegrate::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) buf[m++] = rate[i];
  return m;
}

void FixPlantCellIntegrate::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) rate[list[k]] += buf[k];
}
