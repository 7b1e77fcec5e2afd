/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/integrate,FixPlantCellIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_INTEGRATE_H
#define LMP_FIX_PLANTCELL_INTEGRATE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixPlantCellIntegrate : public Fix {
 public:
  FixPlantCellIntegrate(class LAMMPS *, int, char **);
  ~FixPlantCellIntegrate() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

 private:
  double dtv, dtf;
  double *drho_start;    // drho at the start of the step, carried through a mid-step exchange
};

}    // namespace LAMMPS_NS

#endif
#endif
