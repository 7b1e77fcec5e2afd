// Why the Wendland kernel at h = 1.2 fluid spacings gives a turgid wall-force consistency of
// about -10 % in the drying examples (doc/src/fix_plantcell_drying.rst, "Turgid-stage
// consistency"): the load a static SPH fluid puts on its wall is its virial pressure, P times
// the lattice sum G = -(1/2) sum_j V r_ij W'(r_ij) (continuum value 1 in 2-D). At a support of
// 2.4 spacings the Wendland C2 sum falls short by ~4 %, the cubic spline's does not; at h = 1.5
// spacings both are within 1.5 %. With a background pressure PB the wall carries
// G (P + PB) - PB, so the relative error of the gauge turgor P is (G - 1)(P + PB)/P.
#include "plantcell_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

namespace {

// G on a square (hexagonal) lattice of area d^2 = 1 per particle, h in spacings
double virial_sum(KernelKind kind, double h, bool hexagonal)
{
  const double a = hexagonal ? std::sqrt(2.0 / std::sqrt(3.0)) : 1.0;
  double sum = 0.0;
  for (int i = -12; i <= 12; i++)
    for (int j = -12; j <= 12; j++) {
      const double x = hexagonal ? a * (i + 0.5 * j) : i, y = hexagonal ? a * j * 0.5 * std::sqrt(3.0) : j;
      const double r = std::hypot(x, y);
      if (r > 0.0) sum += -0.5 * r * kernel_dwdr(kind, r, h, 2);
    }
  return sum;
}

}    // namespace

TEST(DryingConsistencyLattice, WendlandFallsShortAtSmallSupport)
{
  for (bool hex : {false, true}) {
    const double wendland = virial_sum(KernelKind::WENDLAND, 1.2, hex);
    EXPECT_LT(wendland, 0.97) << "hexagonal " << hex;
    EXPECT_GT(wendland, 0.95) << "hexagonal " << hex;
    EXPECT_NEAR(virial_sum(KernelKind::CUBIC, 1.2, hex), 1.0, 0.03) << "hexagonal " << hex;
    EXPECT_NEAR(virial_sum(KernelKind::WENDLAND, 1.5, hex), 1.0, 0.01) << "hexagonal " << hex;
  }
  // a fine lattice converges to the continuum value for every kernel
  for (KernelKind kind : {KernelKind::CUBIC, KernelKind::WENDLAND})
    EXPECT_NEAR(virial_sum(kind, 4.0, false), 1.0, 2e-3);
}
