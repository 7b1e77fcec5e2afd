// Why the Wendland kernel at h = 1.2 fluid spacings gives a turgid wall-force consistency of
// about -10 % in the drying examples without fix plantcell/drying's virial correction
// (doc/src/fix_plantcell_drying.rst, "Turgid-stage consistency"): the load a static SPH fluid
// puts on its wall is its virial pressure, P times the lattice sum G = -(1/2) sum_j V r_ij W'(r_ij)
// (continuum value 1 in 2-D; plantcell_gradient.h). At a support of 2.4 spacings the Wendland C2
// sum falls short by ~3 %, the cubic spline's exceeds 1 by ~2 %; at h = 1.5 spacings both are
// within 1 %. Next to the wall the sum is shorter still: the virial correction scales every
// gradient of a cell by A / sum V G.
#include "plantcell_gradient.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

TEST(DryingConsistencyLattice, WendlandFallsShortAtSmallSupport)
{
  const double wendland = lattice_gradient_sum(KernelKind::WENDLAND, 1.2);
  EXPECT_LT(wendland, 0.97);
  EXPECT_GT(wendland, 0.96);
  EXPECT_NEAR(lattice_gradient_sum(KernelKind::CUBIC, 1.2), 1.0, 0.03);
  EXPECT_NEAR(lattice_gradient_sum(KernelKind::WENDLAND, 1.5), 1.0, 0.01);
  EXPECT_NEAR(lattice_gradient_sum(KernelKind::CUBIC, 1.5), 1.0, 0.01);
  // a fine lattice converges to the continuum value for every kernel
  for (KernelKind kind : {KernelKind::CUBIC, KernelKind::WENDLAND, KernelKind::LUCY})
    EXPECT_NEAR(lattice_gradient_sum(kind, 4.0), 1.0, 1e-3) << kernel_name(kind);
}

TEST(DryingConsistencyLattice, PairVirialVolumeIsTheLatticeSum)
{
  // on the lattice, sum_j of the pair virial volumes of particle i (V = 1) is 2 G
  const double h = 1.2;
  double sum = 0.0;
  for (int row = -4; row <= 4; row++)
    for (int k = -4; k <= 4; k++) {
      const double x = k + 0.5 * row, y = row, r = std::hypot(x, y);
      if (r > 0.0)
        sum += pair_virial_volume(1.0, 1.0, r, kernel_dwdr(KernelKind::WENDLAND, r, h, 2));
    }
  EXPECT_NEAR(0.5 * sum, lattice_gradient_sum(KernelKind::WENDLAND, h), 1e-12);
  // V_i V_j scaling
  EXPECT_DOUBLE_EQ(pair_virial_volume(2.0, 3.0, 1.5, -0.1), 6.0 * 1.5 * 0.1);
}

TEST(DryingConsistencyLattice, NormalisationMakesTheVirialVolumeTheArea)
{
  const double area = 2.0e4, volume = 0.947 * area;
  EXPECT_DOUBLE_EQ(virial_normalisation(area, volume) * volume, area);
  // nothing to normalise: factor 1
  EXPECT_EQ(virial_normalisation(0.0, volume), 1.0);
  EXPECT_EQ(virial_normalisation(area, 0.0), 1.0);
  EXPECT_EQ(virial_normalisation(area, -1.0), 1.0);
}
