/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL: geometry of the scenes that command plantcell/create builds (pure, no LAMMPS).

   A cell is a regular polygon of wall particles ("circle": one vertex per wall particle;
   "hexagon": six corners, wall particles equally spaced along the sides) with equivalent diameter
   D, i.e. polygon area pi D^2/4, centred at the origin, first vertex on the +x axis (circle) or at
   30 degrees (hexagon, flat sides facing the six hexagonal-packing neighbors).

   Fluid particles sit on rings parallel to the wall (circles, or hexagons for a hexagonal cell),
   one fluid spacing d apart, the outermost ring at distance `first_inset` from the wall line
   (measured from the polygon's inscribed circle), consecutive rings staggered by half a spacing,
   round(perimeter/d) particles per ring and one particle at the centre when the hole left inside
   the last ring is large enough. Each ring covers a band of width d, so the fluid occupies the
   polygon inset by first_inset - d/2 with about d^2 of area per particle.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_SCENE_H
#define LMP_PLANTCELL_SCENE_H

#include "plantcell_polygon.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace PlantCell {

enum class CellShape { CIRCLE, HEXAGON };

// the regular polygon of the wall line of one cell
struct WallPolygon {
  CellShape shape;
  int nwall;          // wall particles
  double diameter;    // equivalent diameter D (polygon area pi D^2/4)

  int sides() const { return shape == CellShape::CIRCLE ? nwall : 6; }
  double area() const { return 0.25 * M_PI * diameter * diameter; }
  // inscribed radius (apothem) and circumradius of the polygon of area A: A = n a^2 tan(pi/n)
  double apothem() const { return std::sqrt(area() / (sides() * std::tan(M_PI / sides()))); }
  double circumradius() const { return apothem() / std::cos(M_PI / sides()); }
  double perimeter() const { return 2.0 * sides() * apothem() * std::tan(M_PI / sides()); }
  // half the centre distance at which two neighbours of a hexagonal packing touch: circles at
  // their circumradius, hexagons (flat sides facing the neighbours) at their apothem
  double contact_radius() const { return shape == CellShape::HEXAGON ? apothem() : circumradius(); }
  // wall spacing: distance between consecutive wall particles (all equal)
  double spacing() const { return perimeter() / nwall; }
  // area of the same shape with its inscribed radius reduced by `inset`
  double inset_area(double inset) const
  {
    const double a = apothem() - inset;
    return a > 0.0 ? (shape == CellShape::CIRCLE ? M_PI * a * a : 2.0 * std::sqrt(3.0) * a * a)
                   : 0.0;
  }
};

// wall particle positions in ring order (counter-clockwise)
inline std::vector<Vec2> wall_ring(const WallPolygon &w)
{
  std::vector<Vec2> v(w.nwall);
  if (w.shape == CellShape::CIRCLE) {
    const double r = w.circumradius();
    for (int k = 0; k < w.nwall; k++) {
      const double phi = 2.0 * M_PI * k / w.nwall;
      v[k] = {r * std::cos(phi), r * std::sin(phi)};
    }
  } else {
    // nwall/6 particles per side, a corner first
    const double r = w.circumradius();
    const int per_side = w.nwall / 6;
    for (int k = 0; k < w.nwall; k++) {
      const int side = k / per_side;
      const double u = (double) (k % per_side) / per_side;
      const double p0 = M_PI / 6.0 + side * M_PI / 3.0, p1 = p0 + M_PI / 3.0;
      v[k] = {r * ((1.0 - u) * std::cos(p0) + u * std::cos(p1)),
              r * ((1.0 - u) * std::sin(p0) + u * std::sin(p1))};
    }
  }
  return v;
}

// radii (inscribed) and particle counts of the fluid rings of a cell
struct FluidRings {
  std::vector<double> radius;    // inscribed radius of each ring, outermost first
  std::vector<int> count;        // particles on each ring
  bool centre = false;           // one more particle at the centre
  int total() const
  {
    int n = centre ? 1 : 0;
    for (int c : count) n += c;
    return n;
  }
};

inline double ring_perimeter(CellShape shape, double r)
{
  return shape == CellShape::CIRCLE ? 2.0 * M_PI * r : 4.0 * std::sqrt(3.0) * r;
}

inline FluidRings fluid_rings(const WallPolygon &w, double spacing, double first_inset)
{
  FluidRings f;
  double r = w.apothem() - first_inset;
  for (; r > 0.5 * spacing; r -= spacing) {
    f.radius.push_back(r);
    f.count.push_back(std::max(1, (int) std::lround(ring_perimeter(w.shape, r) / spacing)));
  }
  // hole of radius r + d/2 left inside the last ring: a centre particle if it covers > d^2/2
  const double hole = r + 0.5 * spacing;
  f.centre = M_PI * hole * hole > 0.5 * spacing * spacing;
  return f;
}

// The fluid spacing d (and rings) that give exactly `target` particles when the outermost ring
// is at first_inset = inset0 + inset_per_spacing * d from the wall: bisection on d for the
// largest d whose ring count reaches the target, then the few particles of difference are taken
// from (or added to) the outermost rings, one per ring.
inline FluidRings fluid_rings_for_count(const WallPolygon &w, int target, double inset0,
                                        double inset_per_spacing, double &spacing)
{
  auto rings = [&](double d) {
    return fluid_rings(w, d, inset0 + inset_per_spacing * d);
  };
  double lo = 1e-3 * w.apothem(), hi = w.apothem();
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    if (rings(mid).total() >= target)
      lo = mid;
    else
      hi = mid;
  }
  spacing = lo;
  FluidRings f = rings(lo);
  int excess = f.total() - target;
  const size_t tries = 4 * f.count.size() + 4 * (size_t) std::abs(excess);
  for (size_t k = 0, it = 0; excess != 0 && !f.count.empty() && it < tries;
       k = (k + 1) % f.count.size(), it++) {
    if (excess > 0 && f.count[k] > 1) {
      f.count[k]--;
      excess--;
    } else if (excess < 0) {
      f.count[k]++;
      excess++;
    }
  }
  return f;
}

// fluid particle positions of the rings (staggered by half a spacing from ring to ring)
inline std::vector<Vec2> fluid_positions(CellShape shape, const FluidRings &f)
{
  std::vector<Vec2> p;
  p.reserve(f.total());
  for (size_t j = 0; j < f.radius.size(); j++) {
    const int n = f.count[j];
    const double shift = (j % 2) ? 0.5 : 0.0;
    if (shape == CellShape::CIRCLE) {
      for (int k = 0; k < n; k++) {
        const double phi = 2.0 * M_PI * (k + shift) / n;
        p.push_back({f.radius[j] * std::cos(phi), f.radius[j] * std::sin(phi)});
      }
    } else {
      // equally spaced in arc length along the hexagon of inscribed radius r
      const double rc = f.radius[j] / std::cos(M_PI / 6.0);
      for (int k = 0; k < n; k++) {
        const double s = 6.0 * (k + shift) / n;    // in side lengths
        const int side = std::min(5, (int) s);
        const double u = s - side;
        const double p0 = M_PI / 6.0 + side * M_PI / 3.0, p1 = p0 + M_PI / 3.0;
        p.push_back({rc * ((1.0 - u) * std::cos(p0) + u * std::cos(p1)),
                     rc * ((1.0 - u) * std::sin(p0) + u * std::sin(p1))});
      }
    }
  }
  if (f.centre) p.push_back({0.0, 0.0});
  return p;
}

// centres of an nx x ny hexagonal packing of pitch a (rows along x, odd rows shifted by a/2),
// cell index = row * nx + column, origin at the first cell
inline Vec2 hex_packing_centre(int index, int nx, double pitch)
{
  const int row = index / nx, col = index % nx;
  return {pitch * (col + 0.5 * (row % 2)), pitch * std::sqrt(3.0) / 2.0 * row};
}

// size of the periodic box that an nx x ny hexagonal packing fills (ny even)
inline Vec2 hex_packing_period(int nx, int ny, double pitch)
{
  return {nx * pitch, ny * pitch * std::sqrt(3.0) / 2.0};
}

// number of cells of a hexagonal cluster of `rings` rings around a centre cell (7, 19, 37, ...)
inline int hex_cluster_cells(int rings)
{
  return 1 + 3 * rings * (rings + 1);
}

// centres of a hexagonal cluster: the centre cell, then ring k = 1, 2, ... (6k cells each)
// starting at angle 0 and going anticlockwise; ring 1 is the seed's seven-cell cluster (six
// neighbors at 0, 60, ..., 300 degrees)
inline Vec2 cluster_centre(int index, double pitch)
{
  if (index == 0) return {0.0, 0.0};
  int ring = 1;
  while (index >= hex_cluster_cells(ring)) ring++;
  const int j = index - hex_cluster_cells(ring - 1);    // position on the ring, 0 .. 6 ring - 1
  const int side = j / ring, step = j % ring;
  // walk from corner `side` towards corner `side + 1`, one pitch per step
  const double phi0 = side * M_PI / 3.0, phi1 = (side + 1) * M_PI / 3.0;
  const double f = (double) step / ring;
  const double r = ring * pitch;
  return {r * ((1.0 - f) * std::cos(phi0) + f * std::cos(phi1)),
          r * ((1.0 - f) * std::sin(phi0) + f * std::sin(phi1))};
}

// uniform deviate in [0,1) from (seed, index) alone (splitmix64)
inline double hashed_uniform(int seed, long index)
{
  uint64_t z = (uint64_t) seed * 0x9E3779B97F4A7C15ULL + (uint64_t) index + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return (double) (z >> 11) * (1.0 / 9007199254740992.0);
}

// size factor of cell `index` of a scene with size jitter f and its seed: uniform in [1-f, 1+f),
// from (seed, index) alone so that it does not depend on which rank builds the cell
inline double jitter_scale(double jitter, int seed, long index)
{
  return jitter > 0.0 ? 1.0 + jitter * (2.0 * hashed_uniform(seed, index) - 1.0) : 1.0;
}

}    // namespace PlantCell

#endif
