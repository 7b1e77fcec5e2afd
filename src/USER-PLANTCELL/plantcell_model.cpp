/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_model.h"

#include "error.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace PlantCell {

FluidModel *find_fluid_model(LAMMPS *lmp)
{
  Pair *pair = lmp->force->pair;
  if (!pair) return nullptr;
  if (auto model = dynamic_cast<FluidModel *>(pair)) return model;
  return dynamic_cast<FluidModel *>(lmp->force->pair_match("plantcell/sph", 1));
}

IntegratorModel *find_integrator_model(LAMMPS *lmp)
{
  Modify *modify = lmp->modify;
  for (int i = 0; i < modify->nfix; i++)
    if (auto model = dynamic_cast<IntegratorModel *>(modify->fix[i])) return model;
  return nullptr;
}

void check_owned(LAMMPS *lmp, const std::string &command, const std::string &what, double given,
                 double owned)
{
  if (std::fabs(given - owned) <= 1e-12 * std::fabs(owned)) return;
  lmp->error->all(FLERR,
                  "{}: {} = {} differs from the {} = {} of pair_style plantcell/sph, which owns "
                  "it; give it once (to the pair style) or give the same value",
                  command, what, given, what, owned);
}

}    // namespace PlantCell
