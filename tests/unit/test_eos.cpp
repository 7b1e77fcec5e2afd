// Equations of state: same bulk modulus at rho0, inverse laws, background pressure.
#include "plantcell_eos.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

TEST(EOS, LinearLaw)
{
  const LinearEOS eos{1.0, 19000.0, 0.0};    // units micro: pg/um^3, kPa
  EXPECT_DOUBLE_EQ(eos.pressure(1.0), 0.0);
  EXPECT_NEAR(eos.pressure(1.01), 190.0, 1e-9);    // 1 % over-density at 19 MPa = 190 kPa
  EXPECT_NEAR(eos.density(190.0), 1.01, 1e-15);
  EXPECT_DOUBLE_EQ(eos.sound_speed_sq(1.2), 19000.0);
  // c = sqrt(K/rho0): 19 MPa, 1000 kg/m3 -> 137.8 m/s
  EXPECT_NEAR(std::sqrt(eos.sound_speed_sq(1.0)), 137.84, 0.01);
}

TEST(EOS, TaitLawHasSameModulusAtRho0)
{
  const TaitEOS tait{1.0, 19000.0, 0.0, 7.0};
  const LinearEOS lin{1.0, 19000.0, 0.0};
  EXPECT_DOUBLE_EQ(tait.pressure(1.0), 0.0);
  const double d = 1e-6;
  EXPECT_NEAR((tait.pressure(1.0 + d) - tait.pressure(1.0 - d)) / (2 * d), 19000.0, 1e-3);
  EXPECT_DOUBLE_EQ(tait.sound_speed_sq(1.0), lin.sound_speed_sq(1.0));
  for (double p : {-50.0, 0.0, 190.0, 1000.0}) EXPECT_NEAR(tait.pressure(tait.density(p)), p, 1e-9);
  // stiffer than linear in compression, softer in tension
  EXPECT_GT(tait.pressure(1.05), lin.pressure(1.05));
  EXPECT_GT(tait.pressure(0.95), lin.pressure(0.95));
}

TEST(EOS, BackgroundPressureShiftsBothLaws)
{
  const LinearEOS lin{1.0, 19000.0, 50.0};
  const TaitEOS tait{1.0, 19000.0, 50.0, 7.0};
  EXPECT_DOUBLE_EQ(lin.pressure(1.0), 50.0);
  EXPECT_DOUBLE_EQ(tait.pressure(1.0), 50.0);
  EXPECT_NEAR(lin.density(50.0), 1.0, 1e-15);
  EXPECT_NEAR(tait.density(50.0), 1.0, 1e-15);
}
