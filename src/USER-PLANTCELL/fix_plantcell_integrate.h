/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/integrate,FixPlantCellIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_INTEGRATE_H
#define LMP_FIX_PLANTCELL_INTEGRATE_H

#include "fix.h"

#include "plantcell_model.h"

#include <vector>

#include "plantcell_relax.h"

namespace LAMMPS_NS {

class FixPlantCellIntegrate : public Fix, public PlantCell::IntegratorModel {
 public:
  FixPlantCellIntegrate(class LAMMPS *, int, char **);
  ~FixPlantCellIntegrate() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double memory_usage() override;
  void write_restart(FILE *) override;
  double inertia_factor(int type) const override;
  bool relaxes() const override { return fire != nullptr; }
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 private:
  enum Scheme { MIDPOINT, PREDICTOR } scheme;
  double dtv, dtf;
  PlantCell::FluidModel *fluid;    // pair plantcell/sph: the continuity sums (midpoint)
  double **half_kick;    // dt/2 a(t) of the step, carried through a mid-step exchange
  double *drho_start;    // drho(t) of the step (predictor)
  double *rate;          // drho/dt over the drift, local + ghost atoms
  int nmax_rate;
  PlantCell::FireControl *fire;    // relax fire: the settings of every part's control, else null
  enum Parts { PARTS_ALL, PARTS_ROLE, PARTS_CELL } fire_parts;
  std::vector<PlantCell::FireControl> fires;    // one per part (count_fire_parts(), steer())
  std::vector<double> sums;                     // per part: F.v, |v|^2, |F|^2
  std::vector<PlantCell::FireControl::Mix> mixes;
  std::vector<int> wall_type;    // per type: 1 for the wall role
  void steer();
  void count_fire_parts();
  double wall_inertia;            // inertia over mass of the wall types
  std::vector<double> inertia;    // per type (1..ntypes), from the fluid model's roles at init
};

}    // namespace LAMMPS_NS

#endif
#endif
