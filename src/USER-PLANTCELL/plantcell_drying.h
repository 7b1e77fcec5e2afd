/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Drying laws (quasi-static stages of normalised moisture x = X/X0) and the stage control.

   X is the moisture content on a dry basis (water mass / dry-solid mass); x = 1 is fresh tissue.
   With the solids fraction s of the fresh tissue on a wet basis (apple: s ~ 0.14), the water mass
   is x times the fresh water mass, so the protoplasm mass follows
       m(x)/m0 = s + (1 - s) x.
   Every law here is a pure function of x (and of its parameters), so the stage state depends only
   on the schedule, never on the path - a restart mid-schedule continues identically.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_DRYING_H
#define LMP_PLANTCELL_DRYING_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace PlantCell {

// fluid mass relative to the fresh mass
inline double mass_ratio(double x, double solids_fraction)
{
  return solids_fraction + (1.0 - solids_fraction) * x;
}

// out-of-plane slab thickness relative to the fresh one:
//   plane strain: T = T0; isotropic shrinkage: T/T0 = (V/V0)^(1/3) with V = A T, i.e.
//   T/T0 = (A/A0)^(1/2)
enum class ThicknessLaw { PLANE_STRAIN, ISOTROPIC };
inline double thickness_ratio(ThicknessLaw law, double area_ratio)
{
  return law == ThicknessLaw::ISOTROPIC ? std::sqrt(area_ratio) : 1.0;
}

// wall rest length relative to the fresh one: linear contraction by `contraction` at x = 0
//   l0(x)/l0(1) = 1 - contraction (1 - x)
inline double rest_length_factor(double x, double contraction)
{
  return 1.0 - contraction * (1.0 - x);
}

// wall stiffness relative to the fresh one: linear stiffening by `stiffening` at x = 0
//   k(x)/k(1) = 1 + stiffening (1 - x)
inline double stiffness_factor(double x, double stiffening)
{
  return 1.0 + stiffening * (1.0 - x);
}

// moisture of a cell that dries at `rate` times the schedule's pace: its water loss is rate times
// the schedule's, 1 - x_c = rate (1 - x). Written as x + (1 - rate)(1 - x) so that rate 1 gives x
// bit for bit (1 - (1 - x) rounds for x < 0.5)
inline double cell_moisture(double x, double rate)
{
  return x + (1.0 - rate) * (1.0 - x);
}

// the moisture range of the drying laws (a schedule entry, a cell's own moisture): (0, 1]
inline bool valid_moisture(double x)
{
  return x > 0.0 && x <= 1.0;
}

// a drying schedule is a strictly decreasing list of x in (0, 1]; returns the index of the first
// bad entry, or -1 if the schedule is valid
inline int invalid_schedule_entry(const std::vector<double> &schedule)
{
  for (size_t k = 0; k < schedule.size(); k++) {
    if (!valid_moisture(schedule[k])) return (int) k;
    if (k > 0 && !(schedule[k] < schedule[k - 1])) return (int) k;
  }
  return schedule.empty() ? 0 : -1;
}

// index of the first schedule entry at which a cell drying at `rate` (> 0) leaves the moisture
// range (its own x_c <= 0: more water lost than it had), or -1 if it stays in range throughout
inline int first_stage_beyond_dry(const std::vector<double> &schedule, double rate)
{
  for (size_t k = 0; k < schedule.size(); k++)
    if (!valid_moisture(cell_moisture(schedule[k], rate))) return (int) k;
  return -1;
}

// Stage convergence: the kinetic energy has decayed below `ke_tolerance` times its largest value
// in the stage, the tracked metric changed by less than `metric_tolerance` (relative) over the
// last check interval, and the force residual (the largest force on an atom over the force a
// pressure of the fluid's magnitude puts on one particle spacing) is below `force_tolerance`:
// a mechanical equilibrium, not only a slow or momentarily stopped motion. Never a fixed step
// count alone; a non-finite value never converges.
class StageConvergence {
 public:
  StageConvergence(double ke_tolerance, double metric_tolerance,
                   double force_tolerance = HUGE_VAL) :
      ke_tol(ke_tolerance),
      metric_tol(metric_tolerance), force_tol(force_tolerance)
  {
  }
  void start()
  {
    ke_peak = 0.0;
    have_metric = false;
  }
  // feed one check; returns true when converged
  bool update(double kinetic_energy, double metric, double residual = 0.0)
  {
    if (kinetic_energy > ke_peak) ke_peak = kinetic_energy;
    bool settled = false;
    if (have_metric) {
      const double scale = std::max(std::fabs(previous_metric), 1e-300);
      settled = std::fabs(metric - previous_metric) / scale < metric_tol;
    }
    previous_metric = metric;
    have_metric = true;
    return settled && kinetic_energy <= ke_tol * ke_peak && residual < force_tol;
  }
  double peak() const { return ke_peak; }
  // the state between checks, so that a restart continues a stage identically
  struct State {
    double ke_peak, previous_metric;
    bool have_metric;
  };
  State state() const { return {ke_peak, previous_metric, have_metric}; }
  void restore(const State &s)
  {
    ke_peak = s.ke_peak;
    previous_metric = s.previous_metric;
    have_metric = s.have_metric;
  }

 private:
  double ke_tol, metric_tol, force_tol;
  double ke_peak = 0.0, previous_metric = 0.0;
  bool have_metric = false;
};

// The stages of a drying schedule: each stage's change of x is applied in `ramp` equal
// increments, one per check, so that the fluid tension each one causes (bulk modulus times the
// density change) stays small; the stage's relaxation is judged after the last increment, and
// it ends when it has converged or after max_steps steps (the cap). Pure logic: the caller
// applies the moisture and measures.
class StageControl {
 public:
  enum Outcome { RELAXING, CONVERGED, CAPPED };

  StageControl(const std::vector<double> &schedule, int ramp, long long max_steps,
               double ke_tolerance, double metric_tolerance, double force_tolerance = HUGE_VAL) :
      x(schedule),
      increments(ramp), cap(max_steps), convergence(ke_tolerance, metric_tolerance, force_tolerance)
  {
  }
  const std::vector<double> &schedule() const { return x; }
  int stage() const { return current; }
  bool done() const { return current >= (int) x.size(); }
  bool ramping() const { return ramp_step < increments; }
  double peak_kinetic_energy() const { return convergence.peak(); }
  // x of the stage before the current one (1 before the first)
  double x_from() const { return current > 0 ? x[current - 1] : 1.0; }

  // the next increment of the current stage's ramp: true and its moisture, or false when the
  // ramp is complete (the relaxation is tracked from the last increment on)
  bool next_increment(double &moisture)
  {
    const double from = x_from(), to = x[current];
    if (ramp_step >= increments || from == to) {
      ramp_step = increments;
      return false;
    }
    ramp_step++;
    moisture = ramp_step == increments ? to : from + (to - from) * ramp_step / increments;
    convergence.start();
    return true;
  }
  // one check of the relaxation after the ramp, `steps` into the stage
  Outcome check(long long steps, double kinetic_energy, double metric, double residual = 0.0)
  {
    if (convergence.update(kinetic_energy, metric, residual)) return CONVERGED;
    return steps >= cap ? CAPPED : RELAXING;
  }
  // enter the next stage (its ramp starts with next_increment())
  void next_stage()
  {
    current++;
    ramp_step = 0;
    convergence.start();
  }
  void start_stage() { convergence.start(); }

  // the state between checks, so that a restart continues a stage identically
  struct State {
    int stage, ramp_step;
    StageConvergence::State convergence;
  };
  State state() const { return {current, ramp_step, convergence.state()}; }
  void restore(const State &s)
  {
    current = s.stage;
    ramp_step = s.ramp_step;
    convergence.restore(s.convergence);
  }

 private:
  std::vector<double> x;
  int increments;
  long long cap;
  StageConvergence convergence;
  int current = 0, ramp_step = 0;
};

}    // namespace PlantCell

#endif
