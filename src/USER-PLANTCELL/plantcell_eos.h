/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL: weakly compressible equations of state for the cell fluid.

   Both laws have the same bulk modulus K at the reference density rho0, so c0 = sqrt(K/rho0)
   whatever the law, and both add an optional background pressure p_background:
     linear: P = K (rho/rho0 - 1)                      + p_background
     Tait:   P = (K/gamma) ((rho/rho0)^gamma - 1)       + p_background   (gamma = 7 default)
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_EOS_H
#define LMP_PLANTCELL_EOS_H

#include <cmath>

namespace PlantCell {

struct LinearEOS {
  double rho0, bulk_modulus, p_background;
  double pressure(double rho) const { return bulk_modulus * (rho / rho0 - 1.0) + p_background; }
  // dP/drho
  double sound_speed_sq(double) const { return bulk_modulus / rho0; }
  // density at which the pressure is p (inverse law)
  double density(double p) const { return rho0 * (1.0 + (p - p_background) / bulk_modulus); }
};

struct TaitEOS {
  double rho0, bulk_modulus, p_background, gamma;
  double pressure(double rho) const
  {
    return bulk_modulus / gamma * (std::pow(rho / rho0, gamma) - 1.0) + p_background;
  }
  double sound_speed_sq(double rho) const
  {
    return bulk_modulus / rho0 * std::pow(rho / rho0, gamma - 1.0);
  }
  double density(double p) const
  {
    return rho0 * std::pow(1.0 + gamma * (p - p_background) / bulk_modulus, 1.0 / gamma);
  }
};

}    // namespace PlantCell

#endif
