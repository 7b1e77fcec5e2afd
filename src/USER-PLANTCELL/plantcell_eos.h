/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Weakly compressible equations of state for the cell fluid.
   Both laws have the same bulk modulus K at the reference density rho0, so c0 = sqrt(K/rho0)
   whatever the law, and both add an optional background pressure p_background:
     linear: P = K (rho/rho0 - 1)                      + p_background
     Tait:   P = (K/gamma) ((rho/rho0)^gamma - 1)       + p_background   (gamma = 7 default)
   specific_energy(rho) is the elastic energy per unit mass, e(rho0) = 0 and de/drho = P/rho^2, so
   that sum_i m_i e(rho_i) is the potential energy of the SPH pressure forces with continuity
   density (kinetic + this energy is conserved in inviscid flow).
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
  // density at which the pressure is p (inverse law), and at which it exceeds the background by
  // p_gauge (a turgor)
  double density(double p) const { return density_gauge(p - p_background); }
  double density_gauge(double p_gauge) const { return rho0 * (1.0 + p_gauge / bulk_modulus); }
  double specific_energy(double rho) const
  {
    return bulk_modulus / rho0 * std::log(rho / rho0) +
        (bulk_modulus - p_background) * (1.0 / rho - 1.0 / rho0);
  }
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
  double density(double p) const { return density_gauge(p - p_background); }
  double density_gauge(double p_gauge) const
  {
    return rho0 * std::pow(1.0 + gamma * p_gauge / bulk_modulus, 1.0 / gamma);
  }
  double specific_energy(double rho) const
  {
    return bulk_modulus / (gamma * (gamma - 1.0) * rho0) * (std::pow(rho / rho0, gamma - 1.0) - 1.0) +
        (bulk_modulus / gamma - p_background) * (1.0 / rho - 1.0 / rho0);
  }
};

enum class EOSKind { LINEAR, TAIT };

// One law chosen at run time, for per-atom (never per-pair) evaluations in the styles.
struct EOS {
  EOSKind kind = EOSKind::LINEAR;
  LinearEOS linear{1.0, 0.0, 0.0};
  TaitEOS tait{1.0, 0.0, 0.0, 7.0};

  EOS() = default;
  EOS(EOSKind kind_, double rho0, double bulk_modulus, double p_background, double gamma) :
      kind(kind_), linear{rho0, bulk_modulus, p_background},
      tait{rho0, bulk_modulus, p_background, gamma}
  {
  }
  double pressure(double rho) const
  {
    return kind == EOSKind::TAIT ? tait.pressure(rho) : linear.pressure(rho);
  }
  double sound_speed_sq(double rho) const
  {
    return kind == EOSKind::TAIT ? tait.sound_speed_sq(rho) : linear.sound_speed_sq(rho);
  }
  double density(double p) const
  {
    return kind == EOSKind::TAIT ? tait.density(p) : linear.density(p);
  }
  double density_gauge(double p_gauge) const
  {
    return kind == EOSKind::TAIT ? tait.density_gauge(p_gauge) : linear.density_gauge(p_gauge);
  }
  double specific_energy(double rho) const
  {
    return kind == EOSKind::TAIT ? tait.specific_energy(rho) : linear.specific_energy(rho);
  }
};

}    // namespace PlantCell

#endif
