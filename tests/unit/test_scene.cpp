// Scene geometry (plantcell_scene.h): wall rings of the requested area, fluid counts of the seed,
// fluid inside its wall with the margin, packing distances.
#include "plantcell_scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

namespace {

double min_distance(const std::vector<Vec2> &a, const std::vector<Vec2> &b, bool same)
{
  double d = 1e300;
  for (size_t i = 0; i < a.size(); i++)
    for (size_t j = same ? i + 1 : 0; j < b.size(); j++)
      d = std::min(d, std::hypot(a[i].x - b[j].x, a[i].y - b[j].y));
  return d;
}

}    // namespace

TEST(Scene, WallRingHasTheEquivalentDiameter)
{
  for (CellShape shape : {CellShape::CIRCLE, CellShape::HEXAGON})
    for (int n : {96, 252}) {
      const WallPolygon w{shape, n, 163.5};
      const auto ring = wall_ring(w);
      ASSERT_EQ((int) ring.size(), n);
      const PolygonShape s = polygon_shape(ring);
      EXPECT_NEAR(s.equivalent_diameter, 163.5, 1e-10);
      EXPECT_NEAR(s.perimeter, w.perimeter(), 1e-10);
      EXPECT_EQ(s.orientation, 1);
      // equal spacing
      for (int k = 0; k < n; k++) {
        const Vec2 &a = ring[k], &b = ring[(k + 1) % n];
        EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), w.spacing(), 1e-10);
      }
    }
}

TEST(Scene, SeedFluidCountsAreHitExactly)
{
  for (CellShape shape : {CellShape::CIRCLE, CellShape::HEXAGON}) {
    const WallPolygon single{shape, 96, 163.5};
    double d = 0.0;
    const FluidRings f = fluid_rings_for_count(single, 656, 0.0, 1.0, d);
    EXPECT_EQ(f.total(), 656);
    const auto fluid = fluid_positions(shape, f);
    ASSERT_EQ(fluid.size(), 656u);
    // the fluid spacing is close to the wall spacing (the seed: about equal)
    EXPECT_NEAR(d / single.spacing(), 1.0, 0.05);
    const auto wall = wall_ring(single);
    // inside the wall, the outermost ring at about one spacing from the wall particles
    for (const auto &p : fluid) EXPECT_NE(winding_number(wall, p), 0);
    EXPECT_GT(min_distance(fluid, wall, false), 0.95 * d);
    EXPECT_LT(min_distance(fluid, wall, false), 1.05 * d);
    // no two fluid particles much closer than the spacing
    EXPECT_GT(min_distance(fluid, fluid, true), (shape == CellShape::CIRCLE ? 0.9 : 0.8) * d);

    const WallPolygon unit{shape, 252, std::sqrt(7.0) * 163.5};
    const FluidRings fu = fluid_rings_for_count(unit, 1728, 7.2, 0.5, d);
    EXPECT_EQ(fu.total(), 1728);
  }
}

TEST(Scene, FluidRingsCoverTheirRegion)
{
  // about d^2 of area per particle: the count is the inset area over d^2 within a few per cent
  const WallPolygon w{CellShape::CIRCLE, 96, 163.5};
  for (double d : {3.0, 5.0, 8.0}) {
    const FluidRings f = fluid_rings(w, d, d);
    EXPECT_NEAR(f.total() * d * d / w.inset_area(0.5 * d), 1.0, 0.03) << d;
  }
}

TEST(Scene, PackingDistances)
{
  const double pitch = 170.0;
  for (int c = 1; c < 7; c++) {
    const Vec2 p = cluster_centre(c, pitch), q = cluster_centre(c % 6 + 1, pitch);
    EXPECT_NEAR(std::hypot(p.x, p.y), pitch, 1e-12);
    EXPECT_NEAR(std::hypot(p.x - q.x, p.y - q.y), pitch, 1e-12);    // ring neighbors touch too
  }
  // larger clusters: 1 + 3N(N+1) cells on the hexagonal lattice; no two closer than the pitch,
  // every cell but the outer ring's has six neighbors at the pitch, ring k at hex distance k
  EXPECT_EQ(hex_cluster_cells(0), 1);
  EXPECT_EQ(hex_cluster_cells(2), 19);
  EXPECT_EQ(hex_cluster_cells(5), 91);
  const int rings = 4, n = hex_cluster_cells(rings);
  int interior_with_six = 0;
  for (int c = 0; c < n; c++) {
    const Vec2 p = cluster_centre(c, pitch);
    int touching = 0;
    for (int d = 0; d < n; d++) {
      if (d == c) continue;
      const Vec2 q = cluster_centre(d, pitch);
      const double dist = std::hypot(p.x - q.x, p.y - q.y);
      EXPECT_GT(dist, pitch * (1.0 - 1e-9)) << c << " " << d;
      if (dist < pitch * (1.0 + 1e-9)) touching++;
    }
    if (c < hex_cluster_cells(rings - 1)) {
      EXPECT_EQ(touching, 6) << c;
      interior_with_six++;
    }
    // the outermost cell of ring k is k pitches out (corners) or between k cos30 and k
    int ring = 0;
    while (c >= hex_cluster_cells(ring)) ring++;
    const double r = std::hypot(p.x, p.y) / pitch;
    EXPECT_LE(r, ring + 1e-9) << c;
    EXPECT_GE(r, ring * std::sqrt(3.0) / 2.0 - 1e-9) << c;
  }
  EXPECT_EQ(interior_with_six, hex_cluster_cells(rings - 1));
  // every cell of a hexagonal packing has its nearest neighbors at the pitch
  const int nx = 5;
  const Vec2 a = hex_packing_centre(7, nx, pitch);    // row 1, column 2
  for (int idx : {6, 8, 2, 3, 12, 13}) {
    const Vec2 b = hex_packing_centre(idx, nx, pitch);
    EXPECT_NEAR(std::hypot(a.x - b.x, a.y - b.y), pitch, 1e-12) << idx;
  }
}

TEST(Scene, NeighboursAtTwiceTheContactRadiusTouch)
{
  // along the packing directions 0 and 60 degrees, at pitch 2 contact_radius + gap the two wall
  // rings are `gap` apart: circles vertex to vertex, hexagons flat side to flat side
  for (CellShape shape : {CellShape::CIRCLE, CellShape::HEXAGON})
    for (int n : {96, 252}) {
      const WallPolygon w{shape, n, 163.5};
      const auto ring = wall_ring(w);
      for (double phi : {0.0, M_PI / 3.0})
        for (double gap : {0.0, 5.0}) {
          const double pitch = 2.0 * w.contact_radius() + gap;
          std::vector<Vec2> neighbour = ring;
          for (auto &p : neighbour) p.x += pitch * std::cos(phi), p.y += pitch * std::sin(phi);
          EXPECT_NEAR(min_distance(ring, neighbour, false), gap, 1e-9)
              << (int) shape << " " << n << " " << phi;
        }
    }
}

TEST(Scene, PeriodicPackingIsALattice)
{
  // in the box hex_packing_period gives, every cell has six nearest images at the pitch
  const int nx = 5, ny = 4;
  const double pitch = 170.0;
  const Vec2 period = hex_packing_period(nx, ny, pitch);
  for (int c = 0; c < nx * ny; c++) {
    const Vec2 p = hex_packing_centre(c, nx, pitch);
    int touching = 0;
    for (int d = 0; d < nx * ny; d++) {
      if (d == c) continue;
      const Vec2 q = hex_packing_centre(d, nx, pitch);
      double dx = q.x - p.x, dy = q.y - p.y;
      dx -= period.x * std::round(dx / period.x);
      dy -= period.y * std::round(dy / period.y);
      const double dist = std::hypot(dx, dy);
      EXPECT_GT(dist, pitch * (1.0 - 1e-9)) << c << " " << d;
      if (dist < pitch * (1.0 + 1e-9)) touching++;
    }
    EXPECT_EQ(touching, 6) << c;
  }
}

TEST(Scene, JitterScaleComesFromSeedAndCellAlone)
{
  EXPECT_EQ(jitter_scale(0.0, 2026, 5), 1.0);
  const double f = 0.1;
  double lo = 2.0, hi = 0.0, sum = 0.0;
  const int n = 10000;
  for (int c = 0; c < n; c++) {
    const double s = jitter_scale(f, 17, c);
    EXPECT_EQ(s, jitter_scale(f, 17, c));
    lo = std::min(lo, s), hi = std::max(hi, s), sum += s;
  }
  EXPECT_GE(lo, 1.0 - f);
  EXPECT_LT(hi, 1.0 + f);
  EXPECT_LT(lo, 1.0 - 0.99 * f);
  EXPECT_GT(hi, 1.0 + 0.99 * f);
  EXPECT_NEAR(sum / n, 1.0, 0.002);
  EXPECT_NE(jitter_scale(f, 18, 0), jitter_scale(f, 17, 0));
  // the jittered scenes are reproducible from one version to the next: the deviates are pinned
  EXPECT_EQ(hashed_uniform(2026, 0), 0.45119520620096321);
  EXPECT_EQ(hashed_uniform(2026, 79), 0.1217442330555939);
}
