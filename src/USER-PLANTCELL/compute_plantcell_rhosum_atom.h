/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(plantcell/rhosum/atom,ComputePlantCellRhosumAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_PLANTCELL_RHOSUM_ATOM_H
#define LMP_COMPUTE_PLANTCELL_RHOSUM_ATOM_H

#include "compute.h"
#include "plantcell_kernel.h"

namespace LAMMPS_NS {

class ComputePlantCellRhosumAtom : public Compute {
 public:
  ComputePlantCellRhosumAtom(class LAMMPS *, int, char **);
  ~ComputePlantCellRhosumAtom() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  double h, h_given;              // smoothing length (kernel support is 2h); as given (0: none)
  PlantCell::KernelKind kernel;
  bool kernel_given;
  double thickness;               // 2-D slab thickness the areal sum is divided by
  double thickness_given;         // as given (0: none)
  int nmax;
  double *rhosum;
  class NeighList *list;

  template <class K> void sum_density(const PlantCell::BoundKernel<K> &);
};

}    // namespace LAMMPS_NS

#endif
#endif
