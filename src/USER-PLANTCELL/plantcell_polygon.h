/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Geometry of a cell's wall polygon (pure functions, no LAMMPS).
   The integrals of a closed polygon are sums of independent per-edge terms (Green's theorem), so
   ranks can add the terms of the edges they own in any order and reduce them afterwards:
     2A       = sum (x_a y_b - x_b y_a)                                     = sum c
     6 A Cx   = sum (x_a + x_b) c,         6 A Cy = sum (y_a + y_b) c
     12 Ixx   = sum (x_a^2 + x_a x_b + x_b^2) c            (Ixx = int x^2 dA)
     12 Iyy   = sum (y_a^2 + y_a y_b + y_b^2) c            (Iyy = int y^2 dA)
     24 Ixy   = sum (2 x_a y_a + x_a y_b + x_b y_a + 2 x_b y_b) c
   plus the perimeter sum |b - a|. Coordinates are relative to any point fixed per polygon (the
   terms are exact for any origin; a nearby origin keeps round-off small). A clockwise polygon
   gives negative sums; polygon_shape() takes the orientation from the sign of the area.

   Shape metrics (as the plant-tissue drying literature defines them, e.g. Mayor et al. 2005):
     equivalent diameter D = sqrt(4A/pi), roundness R = 4 pi A / P^2,
     equal-second-moment ellipse: semi-axes 2 sqrt(lambda_1,2) of the area covariance matrix
       (an ellipse of semi-axes a, b has covariance eigenvalues a^2/4, b^2/4),
     elongation = major/minor axis, compactness = D / major axis (1 for a disk).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_POLYGON_H
#define LMP_PLANTCELL_POLYGON_H

#include <Eigen/Eigenvalues>

#include <algorithm>

#include <cmath>
#include <limits>
#include <vector>

namespace PlantCell {

struct Vec2 {
  double x, y;
};

// indices of the per-edge sums in a double[POLY_NTERMS] accumulator
enum PolygonTerm { POLY_AREA2, POLY_MX6, POLY_MY6, POLY_XX12, POLY_YY12, POLY_XY24, POLY_PERIM,
                   POLY_NTERMS };

// add the terms of the directed edge a -> b to t[POLY_NTERMS]
inline void add_edge_terms(double ax, double ay, double bx, double by, double *t)
{
  const double c = ax * by - bx * ay;
  t[POLY_AREA2] += c;
  t[POLY_MX6] += (ax + bx) * c;
  t[POLY_MY6] += (ay + by) * c;
  t[POLY_XX12] += (ax * ax + ax * bx + bx * bx) * c;
  t[POLY_YY12] += (ay * ay + ay * by + by * by) * c;
  t[POLY_XY24] += (2.0 * ax * ay + ax * by + bx * ay + 2.0 * bx * by) * c;
  t[POLY_PERIM] += std::hypot(bx - ax, by - ay);
}

struct PolygonShape {
  double area;          // > 0 whatever the orientation
  double perimeter;
  double cx, cy;        // centroid (same origin as the edge coordinates)
  double major, minor;  // full axes (2 x semi-axis) of the equal-second-moment ellipse
  double equivalent_diameter, roundness, elongation, compactness;
  int orientation;      // +1 counter-clockwise, -1 clockwise, 0 degenerate (zero area)
};

// shape metrics from the reduced sums t[POLY_NTERMS] of a closed polygon
inline PolygonShape polygon_shape(const double *t)
{
  PolygonShape s{};
  const double a_signed = 0.5 * t[POLY_AREA2];
  s.perimeter = t[POLY_PERIM];
  if (a_signed == 0.0) return s;
  s.orientation = a_signed > 0.0 ? 1 : -1;
  s.area = std::fabs(a_signed);
  s.cx = t[POLY_MX6] / (6.0 * a_signed);
  s.cy = t[POLY_MY6] / (6.0 * a_signed);
  // central second moments per unit area: the area covariance matrix
  Eigen::Matrix2d cov;
  cov(0, 0) = t[POLY_XX12] / (12.0 * a_signed) - s.cx * s.cx;
  cov(1, 1) = t[POLY_YY12] / (12.0 * a_signed) - s.cy * s.cy;
  cov(0, 1) = cov(1, 0) = t[POLY_XY24] / (24.0 * a_signed) - s.cx * s.cy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov, Eigen::EigenvaluesOnly);
  const double lmin = std::max(eig.eigenvalues()(0), 0.0), lmax = std::max(eig.eigenvalues()(1), 0.0);
  s.major = 4.0 * std::sqrt(lmax);
  s.minor = 4.0 * std::sqrt(lmin);
  s.equivalent_diameter = std::sqrt(4.0 * s.area / M_PI);
  s.roundness = s.perimeter > 0.0 ? 4.0 * M_PI * s.area / (s.perimeter * s.perimeter) : 0.0;
  s.elongation = s.minor > 0.0 ? s.major / s.minor : std::numeric_limits<double>::infinity();
  s.compactness = s.major > 0.0 ? s.equivalent_diameter / s.major : 0.0;
  return s;
}

// shape of a closed polygon given as its vertex list (in order)
inline PolygonShape polygon_shape(const std::vector<Vec2> &v)
{
  double t[POLY_NTERMS] = {0.0};
  const size_t n = v.size();
  for (size_t k = 0; k < n; k++) {
    const Vec2 &a = v[k], &b = v[(k + 1) % n];
    add_edge_terms(a.x, a.y, b.x, b.y, t);
  }
  return polygon_shape(t);
}

// winding number of the closed polygon v around p (0 outside; +-1 inside a simple polygon)
inline int winding_number(const std::vector<Vec2> &v, Vec2 p)
{
  int w = 0;
  const size_t n = v.size();
  for (size_t k = 0; k < n; k++) {
    const Vec2 &a = v[k], &b = v[(k + 1) % n];
    const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y) {
      if (b.y > p.y && side > 0.0) w++;
    } else if (b.y <= p.y && side < 0.0)
      w--;
  }
  return w;
}

// Inside/outside test of a point against the NEAREST of a set of directed polygon edges, for
// callers that only know the edges near the point (a rank's local and ghost wall particles).
// Exact whenever the nearest edge of the whole polygon is among those offered: in the Voronoi
// region of an edge the side of its line decides; in that of a vertex both adjacent edges agree,
// and ties between them are broken by the larger distance from the edge's line.
class NearestEdgeSide {
 public:
  void add_edge(Vec2 a, Vec2 b, Vec2 p)
  {
    const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    if (len2 == 0.0) return;
    const double px = p.x - a.x, py = p.y - a.y;
    const double u = std::min(1.0, std::max(0.0, (px * ex + py * ey) / len2));
    const double dx = px - u * ex, dy = py - u * ey;
    const double dist2 = dx * dx + dy * dy;
    const double line = (ex * py - ey * px) / std::sqrt(len2);    // > 0: p left of a -> b
    const double tol = 1e-12 * (dist2 + len2);
    if (dist2 < best_dist2 - tol || (dist2 <= best_dist2 + tol && std::fabs(line) > std::fabs(best_line))) {
      best_dist2 = std::min(dist2, best_dist2);
      best_line = line;
    }
  }
  bool found() const { return best_dist2 < std::numeric_limits<double>::infinity(); }
  double distance() const { return std::sqrt(best_dist2); }
  // inside a polygon of the given orientation (+1: counter-clockwise); points on the wall are inside
  bool inside(int orientation) const { return orientation * best_line >= 0.0; }

 private:
  double best_dist2 = std::numeric_limits<double>::infinity();
  double best_line = 0.0;
};

}    // namespace PlantCell

#endif
