// Time-step limits: values, and the spring limit's meaning (velocity Verlet on a harmonic
// oscillator is stable below 2/omega and unstable above; the limit is 0.2 of that bound).
#include "plantcell_timestep.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

namespace {

// largest |x| over n velocity-Verlet steps of x'' = -(k/m) x from x = 1, v = 0
double verlet_amplitude(double k, double m, double dt, int n)
{
  double x = 1.0, v = 0.0, a = -k / m * x, amp = 1.0;
  for (int s = 0; s < n; s++) {
    v += 0.5 * dt * a;
    x += dt * v;
    a = -k / m * x;
    v += 0.5 * dt * a;
    amp = std::max(amp, std::fabs(x));
  }
  return amp;
}

}    // namespace

TEST(Timestep, AcousticAndViscousValues)
{
  // units micro: h = 6.8 um, K = 19 MPa, rho0 = 1 pg/um^3 -> c = 137.8 m/s, dt = 0.0123 us
  const double c = std::sqrt(1.9e4 / 1.0);
  EXPECT_NEAR(acoustic_timestep_limit(6.8, c, 0.0, 0.0), 0.25 * 6.8 / c, 1e-15);
  EXPECT_NEAR(acoustic_timestep_limit(6.8, c, 0.0, 0.0), 0.01233, 1e-5);
  EXPECT_LT(acoustic_timestep_limit(6.8, c, 0.5, 10.0), acoustic_timestep_limit(6.8, c, 0.0, 0.0));
  // mu = 1 mPa s: 0.125 h^2 rho0 / mu = 5.78 us
  EXPECT_NEAR(viscous_timestep_limit(6.8, 1.0, 1.0), 5.78, 1e-12);
  EXPECT_EQ(viscous_timestep_limit(6.8, 1.0, 0.0), NO_TIMESTEP_LIMIT);
  EXPECT_EQ(acoustic_timestep_limit(6.8, 0.0, 0.0, 0.0), NO_TIMESTEP_LIMIT);
}

TEST(Timestep, SpringLimitIsAFifthOfTheVerletBound)
{
  const double k = 2.0e7, m = 3200.0, omega = std::sqrt(k / m);
  EXPECT_NEAR(spring_timestep_limit(k, m), 0.2 * 2.0 / omega, 1e-15);
  EXPECT_LT(verlet_amplitude(k, m, spring_timestep_limit(k, m), 10000), 1.01);
  EXPECT_LT(verlet_amplitude(k, m, 0.99 * 2.0 / omega, 10000), 100.0);
  EXPECT_GT(verlet_amplitude(k, m, 1.01 * 2.0 / omega, 10000), 1e3);
  EXPECT_EQ(spring_timestep_limit(0.0, m), NO_TIMESTEP_LIMIT);
}
