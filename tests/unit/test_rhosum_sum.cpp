// The summation density shared by compute plantcell/rhosum/atom and fix plantcell/drying.
#include "plantcell_rhosum.h"

#include <gtest/gtest.h>

#include <vector>

using namespace PlantCell;

namespace {
// a square lattice of spacing dx around atom 0; every particle of mass m
struct Lattice {
  std::vector<double> xyz;
  std::vector<double *> x;
  std::vector<int> neighbors;
  Lattice(double dx, int half)
  {
    xyz.push_back(0.0), xyz.push_back(0.0), xyz.push_back(0.0);
    for (int a = -half; a <= half; a++)
      for (int b = -half; b <= half; b++)
        if (a || b) xyz.insert(xyz.end(), {a * dx, b * dx, 0.0});
    for (size_t k = 0; k < xyz.size() / 3; k++) x.push_back(&xyz[3 * k]);
    for (int k = 1; k < (int) x.size(); k++) neighbors.push_back(k | (1 << 30));    // special bit
  }
};
}    // namespace

TEST(SummationDensity, InteriorOfALatticeGivesTheArealDensity)
{
  const double dx = 1.0, m = 2.0;
  Lattice l(dx, 5);
  const BoundKernel<CubicSpline> w(1.2 * dx, 2);
  const double s = summation_density(w, 0, l.neighbors.data(), (int) l.neighbors.size(),
                                     0x3FFFFFFF, l.x.data(), [&](int) { return m; },
                                     [](int) { return true; });
  EXPECT_NEAR(s, m / (dx * dx), 0.01 * m);
}

TEST(SummationDensity, RatioAfterAMassChangeWeighsTheChangedNeighbors)
{
  // only the atoms with odd index lose half their mass: the ratio lies strictly between 1/2 and 1
  Lattice l(1.0, 5);
  const BoundKernel<CubicSpline> w(1.2, 2);
  auto sum = [&](double f) {
    return summation_density(w, 0, l.neighbors.data(), (int) l.neighbors.size(), 0x3FFFFFFF,
                             l.x.data(), [&](int k) { return k % 2 ? f : 1.0; },
                             [](int) { return true; });
  };
  const double ratio = sum(0.5) / sum(1.0);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 1.0);
  // excluded neighbors do not count; the self term always does
  const double self = summation_density(w, 0, l.neighbors.data(), (int) l.neighbors.size(),
                                        0x3FFFFFFF, l.x.data(), [](int) { return 1.0; },
                                        [](int) { return false; });
  EXPECT_DOUBLE_EQ(self, w.w(0.0));
}
