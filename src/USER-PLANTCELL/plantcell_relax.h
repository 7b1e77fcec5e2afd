/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Quasi-static relaxation: FIRE velocity control (Bitzek et al., Phys. Rev. Lett. 97, 170201,
   2006) at a fixed time step. After every step, with the power P = F.v, the norms |v| and |F|
   over the relaxed atoms:
     P > 0:   v <- (1 - alpha) v + alpha |v| F/|F|   (steer the motion downhill); after `delay`
              such steps in a row alpha <- alpha f_alpha (less steering, more inertia)
     P <= 0:  v <- 0, alpha <- alpha_start            (uphill: stop, start again from rest)
   Undamped inertia carries the soft modes (a slack wall, the fluid's slow sloshing) quickly to
   their minimum; the stop at every uphill step takes the energy out. Unlike viscous damping
   there is no relaxation time to tune against the stiffest and the softest modes, and no force
   acts at the equilibrium. The time step stays the stability limit's (the adaptive step of the
   original FIRE would change the drying fix's check interval).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_RELAX_H
#define LMP_PLANTCELL_RELAX_H

#include <cmath>

namespace PlantCell {

class FireControl {
 public:
  FireControl(double alpha_start = 0.1, int delay = 5, double alpha_decay = 0.99) :
      alpha0(alpha_start), n_delay(delay), f_alpha(alpha_decay), alpha(alpha_start)
  {
  }

  // the new velocity of every atom is v_scale v + f_scale F
  struct Mix {
    double v_scale, f_scale;
    bool stopped;
  };
  // one step, from the global power F.v and the squared norms |v|^2 and |F|^2
  Mix step(double power, double v_norm_sq, double f_norm_sq)
  {
    if (!(power > 0.0)) {
      alpha = alpha0;
      n_downhill = 0;
      stops++;
      return {0.0, 0.0, true};
    }
    const double f_scale = f_norm_sq > 0.0 ? alpha * std::sqrt(v_norm_sq / f_norm_sq) : 0.0;
    const Mix mix{1.0 - alpha, f_scale, false};
    if (++n_downhill > n_delay) alpha *= f_alpha;
    return mix;
  }

  double alpha_start() const { return alpha0; }
  int delay() const { return n_delay; }
  double current_alpha() const { return alpha; }
  long long stop_count() const { return stops; }

  // the state between steps, so that a restart continues identically
  struct State {
    double alpha;
    long long n_downhill, stops;
  };
  State state() const { return {alpha, n_downhill, stops}; }
  void restore(const State &s)
  {
    alpha = s.alpha;
    n_downhill = s.n_downhill;
    stops = s.stops;
  }

 private:
  double alpha0;
  int n_delay;
  double f_alpha;
  double alpha;
  long long n_downhill = 0, stops = 0;
};

}    // namespace PlantCell

#endif
