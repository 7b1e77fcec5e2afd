/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Stable explicit time steps of the model's parts.
     acoustic CFL   dt <= C h / (c_max (1 + 1.2 alpha) + v_max)       (Monaghan 1992, with the
                                                                       artificial viscosity alpha)
                    C = 0.25 with fix plantcell/integrate; C = 0.0625 with LAMMPS's fix sph, whose
                    half-step density anti-damps the acoustic modes (a stiff fluid's energy grows
                    at larger steps; doc/src/Howto_plantcell_stability.rst)
     viscous        dt <= 0.125 h^2 rho0 / mu                          (Morris et al. 1997)
     spring         dt <= 0.2 * 2 / omega,  omega = sqrt(k / m)        (harmonic oscillator: 2/omega
                                                                       is the Verlet bound, 0.2 a
                                                                       safety factor)
   h is the smoothing length (kernel support 2h).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_TIMESTEP_H
#define LMP_PLANTCELL_TIMESTEP_H

#include <cmath>
#include <limits>

namespace PlantCell {

constexpr double NO_TIMESTEP_LIMIT = std::numeric_limits<double>::infinity();

constexpr double COURANT_SECOND_ORDER = 0.25;    // fix plantcell/integrate
constexpr double COURANT_FIX_SPH = 0.0625;       // LAMMPS's fix sph

inline double acoustic_timestep_limit(double h, double c_max, double alpha_max, double v_max,
                                      double courant = COURANT_SECOND_ORDER)
{
  const double speed = c_max * (1.0 + 1.2 * alpha_max) + v_max;
  return speed > 0.0 ? courant * h / speed : NO_TIMESTEP_LIMIT;
}

inline double viscous_timestep_limit(double h, double rho0, double viscosity)
{
  return viscosity > 0.0 ? 0.125 * h * h * rho0 / viscosity : NO_TIMESTEP_LIMIT;
}

// k: spring stiffness (force/length), m: the oscillating mass (reduced mass of a pair)
inline double spring_timestep_limit(double k, double m)
{
  return k > 0.0 ? 0.2 * 2.0 / std::sqrt(k / m) : NO_TIMESTEP_LIMIT;
}

}    // namespace PlantCell

#endif
