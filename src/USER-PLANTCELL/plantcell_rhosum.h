/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   SPH summation density of one particle,
       S_i = m_i W(0) + sum_j m_j W(r_ij)     (areal in 2-D: divide by the slab thickness T),
   over the neighbors j of i that `include(j)` admits, with any kernel of plantcell_kernel.h.
   Used by compute plantcell/rhosum/atom (all neighbors) and by fix plantcell/drying (the ratio
   of S_i after/before a mass change rescales atom rho).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_RHOSUM_H
#define LMP_PLANTCELL_RHOSUM_H

#include "plantcell_kernel.h"

#include <cmath>

namespace PlantCell {

// jlist/jnum: neighbor indices of i (special bits removed with neighmask); mass_of(k): mass of
// atom k; include(j): whether neighbor j counts
template <class K, class MassOf, class Include>
inline double summation_density(const BoundKernel<K> &w, int i, const int *jlist, int jnum,
                                int neighmask, const double *const *x, const MassOf &mass_of,
                                const Include &include)
{
  double sum = mass_of(i) * w.w(0.0);
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & neighmask;
    const double dx = x[i][0] - x[j][0];
    const double dy = x[i][1] - x[j][1];
    const double dz = x[i][2] - x[j][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (rsq < w.cutoff_sq && include(j)) sum += mass_of(j) * w.w(std::sqrt(rsq));
  }
  return sum;
}

}    // namespace PlantCell

#endif
