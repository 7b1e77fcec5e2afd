// Polygon metrics (plantcell_polygon.h) against analytic values; local inside/outside test
// against the winding number.
#include "plantcell_polygon.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace PlantCell;

namespace {

std::vector<Vec2> regular_polygon(int n, double R, double cx = 0.0, double cy = 0.0, double phase = 0.0)
{
  std::vector<Vec2> v(n);
  for (int k = 0; k < n; k++) {
    const double phi = phase + 2.0 * M_PI * k / n;
    v[k] = {cx + R * std::cos(phi), cy + R * std::sin(phi)};
  }
  return v;
}

// a star-shaped, strongly non-convex ring (a wrinkled cell)
std::vector<Vec2> wrinkled_ring(int n, double R, double amplitude, int lobes)
{
  std::vector<Vec2> v(n);
  for (int k = 0; k < n; k++) {
    const double phi = 2.0 * M_PI * k / n;
    const double r = R * (1.0 + amplitude * std::cos(lobes * phi));
    v[k] = {r * std::cos(phi), r * std::sin(phi)};
  }
  return v;
}

}    // namespace

TEST(Polygon, RegularPolygonsMatchAnalyticValues)
{
  for (int n : {3, 4, 6, 96, 252}) {
    const double R = 81.75, theta = 2.0 * M_PI / n;
    const PolygonShape s = polygon_shape(regular_polygon(n, R, 1000.0, -2000.0, 0.3));
    const double area = 0.5 * n * R * R * std::sin(theta);
    const double perimeter = 2.0 * n * R * std::sin(0.5 * theta);
    EXPECT_NEAR(s.area, area, 1e-11 * area) << n;
    EXPECT_NEAR(s.perimeter, perimeter, 1e-12 * perimeter) << n;
    EXPECT_NEAR(s.cx, 1000.0, 1e-9);
    EXPECT_NEAR(s.cy, -2000.0, 1e-9);
    EXPECT_EQ(s.orientation, 1);
    EXPECT_NEAR(s.roundness, (M_PI / n) / std::tan(M_PI / n), 1e-12) << n;
    // regular polygons (n >= 3) have isotropic second moments: lambda = R^2 (2 + cos theta)/12
    EXPECT_NEAR(s.elongation, 1.0, 1e-7) << n;
    const double major = 4.0 * R * std::sqrt((2.0 + std::cos(theta)) / 12.0);
    EXPECT_NEAR(s.major, major, 1e-7 * major) << n;
    EXPECT_NEAR(s.equivalent_diameter, std::sqrt(4.0 * area / M_PI), 1e-9);
    EXPECT_NEAR(s.compactness, std::sqrt(4.0 * area / M_PI) / major, 1e-7) << n;
  }
  // the unit square exactly
  const PolygonShape sq = polygon_shape({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_DOUBLE_EQ(sq.area, 1.0);
  EXPECT_DOUBLE_EQ(sq.perimeter, 4.0);
  EXPECT_DOUBLE_EQ(sq.roundness, M_PI / 4.0);
}

TEST(Polygon, RectangleAndEllipseAxes)
{
  // a x b rectangle: covariance diag(a^2/12, b^2/12), axes 4 sqrt(.) = 2a/sqrt(3), 2b/sqrt(3)
  const double a = 30.0, b = 10.0;
  const PolygonShape r = polygon_shape({{0, 0}, {a, 0}, {a, b}, {0, b}});
  EXPECT_NEAR(r.major, 2.0 * a / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(r.minor, 2.0 * b / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(r.elongation, 3.0, 1e-12);

  // a fine polygon on the ellipse of semi-axes 90, 60 rotated by 35 degrees: the equal-moment
  // ellipse is the ellipse itself
  const int n = 4000;
  const double A = 90.0, B = 60.0, rot = 35.0 * M_PI / 180.0;
  std::vector<Vec2> v(n);
  for (int k = 0; k < n; k++) {
    const double t = 2.0 * M_PI * k / n, ex = A * std::cos(t), ey = B * std::sin(t);
    v[k] = {ex * std::cos(rot) - ey * std::sin(rot), ex * std::sin(rot) + ey * std::cos(rot)};
  }
  const PolygonShape e = polygon_shape(v);
  EXPECT_NEAR(e.area, M_PI * A * B, 1e-5 * M_PI * A * B);
  EXPECT_NEAR(e.major, 2.0 * A, 1e-5 * A);
  EXPECT_NEAR(e.minor, 2.0 * B, 1e-5 * B);
  EXPECT_NEAR(e.elongation, A / B, 1e-5);
  EXPECT_NEAR(e.compactness, std::sqrt(A * B) / A, 1e-5);
  // Ramanujan's perimeter of the ellipse
  const double h = std::pow((A - B) / (A + B), 2);
  const double p = M_PI * (A + B) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
  EXPECT_NEAR(e.perimeter, p, 1e-5 * p);
}

TEST(Polygon, SumsAreOrderAndOriginIndependent)
{
  const auto v = wrinkled_ring(96, 80.0, 0.2, 5);
  const PolygonShape ref = polygon_shape(v);
  // shuffled edge order, different origin (the translation is undone on the centroid)
  std::vector<int> order(v.size());
  for (size_t k = 0; k < v.size(); k++) order[k] = (int) k;
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  double t[POLY_NTERMS] = {0.0};
  for (int k : order) {
    const Vec2 &a = v[k], &b = v[(k + 1) % v.size()];
    add_edge_terms(a.x - 500.0, a.y + 300.0, b.x - 500.0, b.y + 300.0, t);
  }
  const PolygonShape s = polygon_shape(t);
  EXPECT_NEAR(s.area, ref.area, 1e-9 * ref.area);
  EXPECT_NEAR(s.major, ref.major, 1e-9 * ref.major);
  EXPECT_NEAR(s.minor, ref.minor, 1e-9 * ref.minor);
  EXPECT_NEAR(s.cx + 500.0, ref.cx, 1e-9);
  EXPECT_NEAR(s.cy - 300.0, ref.cy, 1e-9);
  // clockwise ring: same metrics, orientation -1
  std::vector<Vec2> cw(v.rbegin(), v.rend());
  const PolygonShape c = polygon_shape(cw);
  EXPECT_EQ(c.orientation, -1);
  EXPECT_NEAR(c.area, ref.area, 1e-9 * ref.area);
  EXPECT_NEAR(c.elongation, ref.elongation, 1e-12);
  EXPECT_NEAR(c.cx, ref.cx, 1e-9);
  // five lobes are isotropic too; the wrinkles lower roundness
  EXPECT_NEAR(ref.elongation, 1.0, 1e-9);
  EXPECT_LT(ref.roundness, 0.8);
}

TEST(Polygon, ConcaveLShape)
{
  // L of area 3: unit squares at (0,0), (1,0), (0,1)
  const std::vector<Vec2> L = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const PolygonShape s = polygon_shape(L);
  EXPECT_DOUBLE_EQ(s.area, 3.0);
  EXPECT_DOUBLE_EQ(s.perimeter, 8.0);
  EXPECT_NEAR(s.cx, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(s.cy, 5.0 / 6.0, 1e-15);
  EXPECT_EQ(winding_number(L, {1.5, 1.5}), 0);
  EXPECT_EQ(winding_number(L, {0.5, 1.5}), 1);
}

TEST(Polygon, NearestEdgeSideAgreesWithWindingNumber)
{
  // points near a wrinkled (non-convex) ring, tested with the edges at the vertices within a
  // radius of the point only (what a rank knows), against the winding number of the whole ring
  for (int orient : {1, -1}) {
    auto v = wrinkled_ring(120, 80.0, 0.25, 7);
    if (orient < 0) std::reverse(v.begin(), v.end());
    const int n = (int) v.size();
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-110.0, 110.0);
    int tested = 0, outside = 0;
    for (int trial = 0; trial < 20000; trial++) {
      const Vec2 p{u(gen), u(gen)};
      NearestEdgeSide nearest;
      for (int k = 0; k < n; k++) {
        if (std::hypot(v[k].x - p.x, v[k].y - p.y) > 13.0) continue;
        nearest.add_edge(v[(k + n - 1) % n], v[k], p);
        nearest.add_edge(v[k], v[(k + 1) % n], p);
      }
      if (!nearest.found()) continue;
      tested++;
      const bool inside = winding_number(v, p) != 0;
      outside += !inside;
      EXPECT_EQ(nearest.inside(orient), inside) << p.x << " " << p.y;
    }
    EXPECT_GT(tested, 3000);
    EXPECT_GT(outside, 1000);
  }
}
