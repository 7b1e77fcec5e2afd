/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   compute plantcell/rhosum/atom: SPH density by summation, rho_i = sum_j m_j W(r_ij, h),
   self term included, with the package's kernels. In 2-D the sum is an areal density (mass per
   area, as LAMMPS's SPH package has it) unless the keyword thickness T divides it by the slab
   thickness T, giving the volumetric density of the package's slab model. A diagnostic of the density that the
   continuity equation carries (atom rho), and the reference for density re-initialisation.
------------------------------------------------------------------------- */

#include "compute_plantcell_rhosum_atom.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "plantcell_compat.h"
#include "plantcell_model.h"
#include "plantcell_rhosum.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace PlantCell;

/* ---------------------------------------------------------------------- */

ComputePlantCellRhosumAtom::ComputePlantCellRhosumAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), h(0.0), h_given(0.0), kernel(KernelKind::CUBIC), kernel_given(false),
    thickness(1.0), thickness_given(0.0), nmax(0), rhosum(nullptr), list(nullptr)
{
  int iarg = 3;
  // the smoothing length may come first (without pair_style plantcell/sph it is required)
  if (iarg < narg && utils::is_double(arg[iarg])) {
    h_given = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (h_given <= 0.0)
      error->all(FLERR, "Compute plantcell/rhosum/atom smoothing length h = {} must be > 0",
                 arg[iarg]);
    iarg++;
  }
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kernel") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Compute plantcell/rhosum/atom: missing kernel name");
      if (!kernel_from_name(arg[iarg + 1], kernel))
        error->all(FLERR,
                   "Compute plantcell/rhosum/atom: unknown kernel '{}' (cubic, wendland or lucy)",
                   arg[iarg + 1]);
      kernel_given = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "thickness") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Compute plantcell/rhosum/atom: missing thickness");
      thickness_given = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (thickness_given <= 0.0)
        error->all(FLERR, "Compute plantcell/rhosum/atom thickness = {} must be > 0",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Compute plantcell/rhosum/atom: unknown keyword '{}'", arg[iarg]);
  }

  peratom_flag = 1;
  size_peratom_cols = 0;
}

/* ---------------------------------------------------------------------- */

ComputePlantCellRhosumAtom::~ComputePlantCellRhosumAtom()
{
  memory->destroy(rhosum);
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellRhosumAtom::init()
{
  // pair_style plantcell/sph owns h, the kernel and the slab thickness; without it they are
  // the keywords' (h required; areal density without thickness)
  const FluidModel *fluid = find_fluid_model(lmp);
  if (fluid) {
    const std::string command = "Compute plantcell/rhosum/atom";
    if (h_given > 0.0) check_owned(lmp, command, "h", h_given, fluid->smoothing_length());
    if (thickness_given > 0.0)
      check_owned(lmp, command, "thickness", thickness_given, fluid->given_thickness());
    if (kernel_given && kernel != fluid->kernel_kind())
      error->all(FLERR,
                 "Compute plantcell/rhosum/atom: kernel {} differs from the kernel {} of "
                 "pair_style plantcell/sph, which owns it; give it once (to the pair style)",
                 kernel_name(kernel), kernel_name(fluid->kernel_kind()));
    h = fluid->smoothing_length();
    kernel = fluid->kernel_kind();
    thickness = fluid->slab_thickness();
  } else {
    if (h_given <= 0.0)
      error->all(FLERR,
                 "Compute plantcell/rhosum/atom needs the smoothing length h: 'compute ID group "
                 "plantcell/rhosum/atom h [kernel name] [thickness T]', or pair_style "
                 "plantcell/sph (which owns it)");
    h = h_given;
    thickness = thickness_given > 0.0 ? thickness_given : 1.0;
  }
  // the list radius includes the skin, as LAMMPS's own custom-cutoff lists do
  const double list_cutoff = KERNEL_SUPPORT * h + neighbor->skin;
  // what the ghost cutoff will be (comm->init() has not run yet when computes are initialised)
  double ghost_cutoff = comm->cutghostuser;
  if (force->pair) ghost_cutoff = MAX(ghost_cutoff, force->pair->cutforce + neighbor->skin);
  if (list_cutoff > ghost_cutoff)
    error->all(FLERR,
               "Compute plantcell/rhosum/atom: kernel support 2h = {} plus skin {} exceeds the "
               "ghost cutoff {}; increase it with comm_modify cutoff",
               KERNEL_SUPPORT * h, neighbor->skin, ghost_cutoff);
  PlantCellCompat::request_list(neighbor, this, instance_me,
                                PlantCellCompat::ListKind::FULL_OCCASIONAL, list_cutoff);
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellRhosumAtom::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellRhosumAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(rhosum);
    nmax = atom->nmax;
    memory->create(rhosum, nmax, "plantcell/rhosum/atom:rhosum");
    vector_atom = rhosum;
  }
  PlantCellCompat::build_occasional(neighbor, list);
  with_kernel(kernel, h, domain->dimension, [this](const auto &k) {
    sum_density(k);
  });
}

/* ---------------------------------------------------------------------- */

template <class K> void ComputePlantCellRhosumAtom::sum_density(const BoundKernel<K> &w)
{
  const double *const *x = atom->x;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const double inv_thickness = domain->dimension == 2 ? 1.0 / thickness : 1.0;
  auto mass_of = [&](int k) {
    return rmass ? rmass[k] : mass[type[k]];
  };
  auto every_neighbor = [](int) {
    return true;
  };

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    rhosum[i] = (mask[i] & groupbit) ? inv_thickness *
            summation_density(w, i, list->firstneigh[i], list->numneigh[i], NEIGHMASK, x, mass_of,
                              every_neighbor)
                                     : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputePlantCellRhosumAtom::memory_usage()
{
  return (double) nmax * sizeof(double);
}
