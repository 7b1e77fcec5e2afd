/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef ANGLE_CLASS
// clang-format off
AngleStyle(plantcell/bend,AnglePlantCellBend);
// clang-format on
#else

#ifndef LMP_ANGLE_PLANTCELL_BEND_H
#define LMP_ANGLE_PLANTCELL_BEND_H

#include "angle.h"
#include "plantcell_model.h"

namespace PlantCell {
class ReferenceStore;
}

namespace LAMMPS_NS {

class AnglePlantCellBend : public Angle, public PlantCell::BendingModel {
 public:
  AnglePlantCellBend(class LAMMPS *);
  ~AnglePlantCellBend() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_angle(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, int, int, int) override;

  // PlantCell::BendingModel
  double timestep_limit() override;

 private:
  // per angle type; the stiffness is k_direct + modulus_moment / l_ref (one of the two is zero)
  double *k_direct;          // k_b given directly (energy/radian^2)
  double *modulus;           // E_w (pressure), 0 with `k_b`
  double *thickness;         // wall thickness t (distance)
  double *depth;             // out-of-plane thickness T as given (distance), 0: the fluid model's
  PlantCell::FluidModel *fluid;    // owner of T, or nullptr
  double depth_used;               // the model's T that the stiffnesses were computed with
  double *modulus_moment;    // E_w I = E_w T t^3 / 12 (energy distance)
  double *theta0;            // rest angle (radians) given; negative: from the initial shape
  bool reference_ready;
  PlantCell::ReferenceStore *store;    // initial angle and mean segment length of every angle

  void allocate();
  void refresh_stiffness(bool check);
  void ensure_reference();
  // rest angle and stiffness of an angle (atoms a, k, b); owner: a local atom storing it
  void reference(int type, int owner, const tagint *keys, double &theta_ref, double &k_ref) const;
  int owner_of(int i1, int i2, int i3) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
