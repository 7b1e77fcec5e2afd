// FIRE velocity control (plantcell_relax.h): on an ill-conditioned quadratic energy (stiffness
// ratio 1e4, the wall springs against a slack mode) velocity Verlet with FIRE reaches the minimum
// far sooner than the best fixed viscous damping for the same time step, stops at every uphill
// step, and continues identically from a restored state.
#include "plantcell_relax.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace PlantCell;

namespace {
// E = sum k_d x_d^2 / 2, unit masses
struct Quadratic {
  std::vector<double> k, x, v, f;
  explicit Quadratic(std::vector<double> stiffness) :
      k(stiffness), x(k.size(), 1.0), v(k.size(), 0.0), f(k.size())
  {
    forces();
  }
  void forces()
  {
    for (size_t d = 0; d < k.size(); d++) f[d] = -k[d] * x[d];
  }
  double residual() const
  {
    double r = 0.0;
    for (double fd : f) r = std::max(r, std::fabs(fd));
    return r;
  }
  // one velocity Verlet step; FIRE after it (if given), else viscous damping gamma
  void step(double dt, FireControl *fire, double gamma = 0.0)
  {
    for (size_t d = 0; d < k.size(); d++) {
      v[d] += 0.5 * dt * (f[d] - gamma * v[d]);
      x[d] += dt * v[d];
    }
    forces();
    double power = 0.0, vv = 0.0, ff = 0.0;
    for (size_t d = 0; d < k.size(); d++) {
      v[d] += 0.5 * dt * (f[d] - gamma * v[d]);
      power += f[d] * v[d];
      vv += v[d] * v[d];
      ff += f[d] * f[d];
    }
    if (!fire) return;
    const FireControl::Mix mix = fire->step(power, vv, ff);
    for (size_t d = 0; d < k.size(); d++) v[d] = mix.v_scale * v[d] + mix.f_scale * f[d];
  }
};

// steps until the largest force is below tol times the initial one (or the cap)
int steps_to_converge(Quadratic q, double dt, FireControl *fire, double gamma, int cap)
{
  const double tol = 1e-6 * q.residual();
  for (int n = 1; n <= cap; n++) {
    q.step(dt, fire, gamma);
    if (q.residual() < tol) return n;
  }
  return cap;
}
}    // namespace

TEST(Relax, FireBeatsTheBestViscousDampingOnAStiffSoftSystem)
{
  const std::vector<double> k{1e4, 3e3, 1.0, 2.0};    // stiffest omega 100, softest 1
  const double dt = 0.2 * 2.0 / 100.0;                // 0.2 of the Verlet bound of the stiffest
  FireControl fire;
  const int fire_steps = steps_to_converge(Quadratic(k), dt, &fire, 0.0, 200000);
  EXPECT_GT(fire.stop_count(), 0);
  // viscous damping: critical for the softest mode (gamma = 2 omega_min) is the best a fixed
  // gamma can do for it; scan around it
  int best_viscous = 200000;
  for (double gamma : {0.5, 1.0, 2.0, 4.0, 8.0})
    best_viscous =
        std::min(best_viscous, steps_to_converge(Quadratic(k), dt, nullptr, gamma, 200000));
  EXPECT_LT(fire_steps, 200000);
  EXPECT_LT(2 * fire_steps, best_viscous) << fire_steps << " " << best_viscous;
}

TEST(Relax, AnUphillStepStopsAndRestartsTheSteering)
{
  FireControl fire(0.1, 5, 0.99);
  for (int n = 0; n < 10; n++) fire.step(1.0, 1.0, 1.0);
  EXPECT_NEAR(fire.current_alpha(), 0.1 * std::pow(0.99, 5), 1e-15);    // after the delay
  const FireControl::Mix mix = fire.step(-1.0, 1.0, 1.0);
  EXPECT_TRUE(mix.stopped);
  EXPECT_EQ(mix.v_scale, 0.0);
  EXPECT_EQ(mix.f_scale, 0.0);
  EXPECT_EQ(fire.current_alpha(), 0.1);
  EXPECT_EQ(fire.stop_count(), 1);
  // a non-finite power never steers on
  EXPECT_TRUE(fire.step(NAN, 1.0, 1.0).stopped);
  // downhill: v keeps (1 - alpha) of itself and gains alpha |v| along F
  const FireControl::Mix on = fire.step(2.0, 4.0, 16.0);
  EXPECT_DOUBLE_EQ(on.v_scale, 0.9);
  EXPECT_DOUBLE_EQ(on.f_scale, 0.1 * 2.0 / 4.0);
}

TEST(Relax, ARestoredStateContinuesIdentically)
{
  const std::vector<double> k{1e4, 1.0};
  Quadratic a(k);
  FireControl fa;
  for (int n = 0; n < 300; n++) a.step(0.004, &fa);
  Quadratic b = a;
  FireControl fb(0.1, 5, 0.99);
  fb.restore(fa.state());
  for (int n = 0; n < 300; n++) {
    a.step(0.004, &fa);
    b.step(0.004, &fb);
  }
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
}
