// CellGrid: the neighbor search of fix plantcell/fn against brute force.
#include "plantcell_cellgrid.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

using PlantCell::CellGrid;

namespace {

std::set<std::pair<int, int>> brute_force(const std::vector<std::vector<double>> &p, double cut,
                                          int dim)
{
  std::set<std::pair<int, int>> pairs;
  for (size_t i = 0; i < p.size(); i++)
    for (size_t j = 0; j < p.size(); j++) {
      if (i == j) continue;
      double rsq = 0.0;
      for (int d = 0; d < dim; d++) rsq += (p[i][d] - p[j][d]) * (p[i][d] - p[j][d]);
      if (rsq < cut * cut) pairs.insert({(int) i, (int) j});
    }
  return pairs;
}

// n points in clusters of `cluster` points, each cluster within +-3 of a centre in +-extent
void check(int dim, int n, double extent, double cut, int cluster = 1)
{
  std::mt19937 rng(1234 + dim * 7 + n);
  std::uniform_real_distribution<double> u(-extent, extent), near(-3.0, 3.0);
  std::vector<std::vector<double>> p(n, std::vector<double>(3, 0.0));
  double centre[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < n; k++) {
    if (k % cluster == 0)
      for (int d = 0; d < dim; d++) centre[d] = u(rng);
    for (int d = 0; d < dim; d++) p[k][d] = cluster > 1 ? centre[d] + near(rng) : u(rng);
  }
  std::vector<const double *> rows;
  for (auto &q : p) rows.push_back(q.data());
  CellGrid grid;
  grid.build(rows.data(), n, cut, dim);
  std::set<std::pair<int, int>> found;
  for (int i = 0; i < n; i++)
    grid.for_each_within(rows[i], cut * cut, [&](int j, double rsq) {
      if (j == i) return;
      double expect = 0.0;
      for (int d = 0; d < dim; d++) expect += (p[i][d] - p[j][d]) * (p[i][d] - p[j][d]);
      EXPECT_DOUBLE_EQ(rsq, expect);
      found.insert({i, j});
    });
  const auto expected = brute_force(p, cut, dim);
  EXPECT_EQ(found, expected);
  EXPECT_GT(expected.size(), 0u);
}

}    // namespace

TEST(CellGrid, TwoDimensionsMatchesBruteForce)
{
  check(2, 700, 50.0, 4.0);
}

TEST(CellGrid, ThreeDimensionsMatchesBruteForce)
{
  check(3, 900, 20.0, 3.5);
}

TEST(CellGrid, SparseDomainCapsTheGridAndStaysExact)
{
  // 300 points spread over a range 10^4 times the cutoff: cells grow, the result must not change
  check(2, 300, 1.0e4, 2.0, 10);
}

TEST(CellGrid, EmptyAndSinglePoint)
{
  CellGrid grid;
  grid.build(nullptr, 0, 1.0, 2);
  double x[3] = {0.0, 0.0, 0.0};
  const double *rows[1] = {x};
  grid.build(rows, 1, 1.0, 2);
  int calls = 0;
  grid.for_each_within(x, 1.0, [&](int j, double rsq) {
    EXPECT_EQ(j, 0);
    EXPECT_EQ(rsq, 0.0);
    calls++;
  });
  EXPECT_EQ(calls, 1);
}
