/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.

   fix plantcell/integrate: velocity Verlet for SPH particles (x, v, rho) with the density at the
   force evaluation predicted to the full step. LAMMPS's fix sph evaluates the forces at
   x(t+dt) with rho(t+dt/2): the pressure lags the positions by half a step, which makes the
   scheme first order in dt for the energy and anti-damps acoustic modes (an undamped turgid cell
   gains energy exponentially at time steps well below the acoustic limit). Here
     initial: rho* = rho(t) + dt drho(t);  v(t+dt/2) = v(t) + dt/2 a(t);  x(t+dt) = x + dt v(t+dt/2)
              vest = v(t) + dt a(t) (the velocity the SPH forces use, as fix sph)
     forces at x(t+dt), rho*, vest  ->  a(t+dt), drho(t+dt)
     final:   rho(t+dt) = rho(t) + dt/2 (drho(t) + drho(t+dt));  v(t+dt) = v(t+dt/2) + dt/2 a(t+dt)
   which is second order (trapezoidal density, predicted for the forces).
------------------------------------------------------------------------- */

#include "fix_plantcell_integrate.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixPlantCellIntegrate::FixPlantCellIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), drho_start(nullptr)
{
  if (narg != 3)
    error->all(FLERR,
               "Illegal fix plantcell/integrate command: expected 'fix ID group "
               "plantcell/integrate' (no arguments)");
  if (!atom->rho_flag || !atom->vest_flag)
    error->all(FLERR, "Fix plantcell/integrate requires atom_style sph (or hybrid ... sph)");
  time_integrate = 1;
  maxexchange = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

/* ---------------------------------------------------------------------- */

FixPlantCellIntegrate::~FixPlantCellIntegrate()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(drho_start);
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
}

/* ---------------------------------------------------------------------- */

void FixPlantCellIntegrate::initial_integrate(int)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **vest = atom->vest;
  double *rho = atom->rho, *drho = atom->drho;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    drho_start[i] = drho[i];
    rho[i] += dtv * drho[i];    // predicted to the full step for the force evaluation
    for (int d = 0; d < 3; d++) {
      vest[i][d] = v[i][d] + 2.0 * dtfm * f[i][d];
      v[i][d] += dtfm * f[i][d];
      x[i][d] += dtv * v[i][d];
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellIntegrate::final_integrate()
{
  double **v = atom->v, **f = atom->f;
  double *rho = atom->rho, *drho = atom->drho;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    // trapezoidal density: the predictor's full Euler step is replaced by the average rate
    rho[i] += dtf * (drho[i] - drho_start[i]);
    for (int d = 0; d < 3; d++) v[i][d] += dtfm * f[i][d];
  }
}

/* ---------------------------------------------------------------------- */

double FixPlantCellIntegrate::memory_usage()
{
  return (double) atom->nmax * sizeof(double);
}

void FixPlantCellIntegrate::grow_arrays(int nmax)
{
  memory->grow(drho_start, nmax, "plantcell/integrate:drho_start");
}

void FixPlantCellIntegrate::copy_arrays(int i, int j, int)
{
  drho_start[j] = drho_start[i];
}

int FixPlantCellIntegrate::pack_exchange(int i, double *buf)
{
  buf[0] = drho_start[i];
  return 1;
}

int FixPlantCellIntegrate::unpack_exchange(int nlocal, double *buf)
{
  drho_start[nlocal] = buf[0];
  return 1;
}
