/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Tissue-scale metrics of a patch of cells (pure, no LAMMPS), from the cells' centroids and
   areas. The layout is taken once, on the fresh patch:
   - neighbours: two cells whose centroids are closer than NEIGHBOUR_REACH x their mean
     equivalent diameter (the hexagonal packing's six neighbours, not the next shell at sqrt(3)
     pitches);
   - boundary cells: fewer than six neighbours; the others are inner cells;
   - the outline: the polygon through the boundary cells' centroids, in the order of their angle
     about the patch's mean centroid (a star-shaped patch: clusters and rectangular tissues).
   Each stage then measures with that layout:
   - bulk tissue area A_t: the outline polygon's area (its ratio to the fresh one is the bulk
     shrinkage of the patch, whatever happens inside it);
   - the cell area inside the outline: every inner cell, and of a boundary cell the share
     theta/(2 pi) of its area, theta the outline's interior angle at its centroid (exact for
     round cells: the outline cuts a round cell along two rays from its centre);
   - porosity: 1 - (cell area inside) / A_t, the intercellular void fraction (fresh hexagonal
     packing of circles of diameter D at pitch p: 1 - pi D^2 / (2 sqrt(3) p^2)).
   A patch with fewer than three boundary cells has no outline (single cell, unit cell).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_TISSUE_H
#define LMP_PLANTCELL_TISSUE_H

#include "plantcell_lamella.h"
#include "plantcell_polygon.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace PlantCell {

constexpr double NEIGHBOUR_REACH = 1.25;
// an outline enclosing less than this share of a mean cell's area is degenerate (cells in a line)
constexpr double DEGENERATE_OUTLINE = 0.1;

struct TissueLayout {
  std::vector<int> outline;    // boundary cells in counter-clockwise order
  std::vector<char> inner;     // per cell: 1 inner, 0 boundary
  bool has_outline() const { return outline.size() >= 3; }
};

// signed area (counter-clockwise positive) of the polygon through the points of the indices
inline double polygon_area(const std::vector<int> &corners, const std::vector<Vec2> &points)
{
  double area = 0.0;
  const int n = (int) corners.size();
  for (int k = 0; k < n; k++) {
    const Vec2 &p = points[corners[k]], &q = points[corners[(k + 1) % n]];
    area += 0.5 * (p.x * q.y - q.x * p.y);
  }
  return area;
}

// the periodicity of the box in x and y, and its lengths there
struct PeriodicBox {
  bool periodic[2] = {false, false};
  double length[2] = {0.0, 0.0};
};

// whether the cells span a periodic box in x or y (a periodic tissue, whose neighbours across
// the box edge the layout's distance test does not see): the gap their centroids leave across a
// periodic length, L - (largest - smallest centroid coordinate), is no wider than the patch's
// own neighbour spacing (the largest distance from a cell to its nearest neighbour) times
// IMAGE_TOLERANCE, i.e. the first cells sit next to the last ones' images as to a neighbour. A
// free patch in a larger periodic box, even a tight one (the unit-cell tissue: a gap of 500 um
// across the box against a 438 um pitch), does not. A single cell compares the gap with
// NEIGHBOUR_REACH x its diameter.
constexpr double IMAGE_TOLERANCE = 1.05;

// the pairs of cells closer than NEIGHBOUR_REACH x the largest diameter (no periodic images):
// the candidates of both the neighbour test of the layout and the periodic test
inline std::vector<CellNeighbours> nearby_cells(const std::vector<Vec2> &centroids,
                                                const std::vector<double> &diameters)
{
  if (centroids.empty()) return {};
  const double largest = *std::max_element(diameters.begin(), diameters.end());
  return neighbour_cells(centroids, NEIGHBOUR_REACH * largest, {0.0, 0.0});
}

// the periodic test with the nearby pairs already found
inline bool spans_periodic_box(const std::vector<Vec2> &centroids,
                               const std::vector<double> &diameters, const PeriodicBox &box,
                               const std::vector<CellNeighbours> &nearby)
{
  if (centroids.empty()) return false;
  std::vector<double> nearest(centroids.size(), HUGE_VAL);
  for (const CellNeighbours &p : nearby) {
    const double dx = centroids[p.second].x - centroids[p.first].x;
    const double dy = centroids[p.second].y - centroids[p.first].y;
    const double d = std::sqrt(dx * dx + dy * dy);
    nearest[p.first] = std::min(nearest[p.first], d), nearest[p.second] = std::min(nearest[p.second], d);
  }
  double spacing = 0.0;
  for (double d : nearest)
    if (d < HUGE_VAL) spacing = std::max(spacing, d);
  const double largest = *std::max_element(diameters.begin(), diameters.end());
  const double image_reach = spacing > 0.0 ? IMAGE_TOLERANCE * spacing : NEIGHBOUR_REACH * largest;
  for (int d = 0; d < 2; d++) {
    if (!box.periodic[d]) continue;
    double lo = 1e300, hi = -1e300;
    for (const Vec2 &p : centroids) {
      const double v = d ? p.y : p.x;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (box.length[d] - (hi - lo) <= image_reach) return true;
  }
  return false;
}

inline bool spans_periodic_box(const std::vector<Vec2> &centroids,
                               const std::vector<double> &diameters, const PeriodicBox &box)
{
  return spans_periodic_box(centroids, diameters, box, nearby_cells(centroids, diameters));
}

// the layout of the cells: boundary cells (fewer than six neighbours) in the outline, the others
// inner; no outline (every cell inner) for fewer than three boundary cells, cells in a line, or
// a tissue that spans its periodic box
inline TissueLayout tissue_layout(const std::vector<Vec2> &centroids,
                                  const std::vector<double> &diameters,
                                  const PeriodicBox &box = PeriodicBox())
{
  const int n = (int) centroids.size();
  TissueLayout layout;
  layout.inner.assign(n, 0);
  if (n == 0) return layout;
  const std::vector<CellNeighbours> nearby = nearby_cells(centroids, diameters);
  if (spans_periodic_box(centroids, diameters, box, nearby)) {
    layout.inner.assign(n, 1);
    return layout;
  }
  std::vector<int> neighbours(n, 0);
  for (const CellNeighbours &p : nearby) {
    const double dx = centroids[p.second].x - centroids[p.first].x;
    const double dy = centroids[p.second].y - centroids[p.first].y;
    const double reach = NEIGHBOUR_REACH * 0.5 * (diameters[p.first] + diameters[p.second]);
    if (dx * dx + dy * dy < reach * reach) neighbours[p.first]++, neighbours[p.second]++;
  }
  Vec2 centre{0.0, 0.0};
  for (const Vec2 &c : centroids) centre.x += c.x / n, centre.y += c.y / n;
  for (int c = 0; c < n; c++) {
    layout.inner[c] = neighbours[c] >= 6;
    if (!layout.inner[c]) layout.outline.push_back(c);
  }
  auto angle = [&](int c) {
    return std::atan2(centroids[c].y - centre.y, centroids[c].x - centre.x);
  };
  std::stable_sort(layout.outline.begin(), layout.outline.end(), [&](int a, int b) {
    return angle(a) < angle(b);
  });
  // cells in one line (a row of three) give an outline that encloses no area: none, then
  double mean_diameter = 0.0;
  for (double d : diameters) mean_diameter += d / n;
  const double mean_cell_area = 0.25 * M_PI * mean_diameter * mean_diameter;
  if (layout.has_outline() &&
      !(polygon_area(layout.outline, centroids) > DEGENERATE_OUTLINE * mean_cell_area))
    layout.outline.clear();
  if (!layout.has_outline()) std::fill(layout.inner.begin(), layout.inner.end(), 1);
  return layout;
}

struct TissueMeasure {
  double outline_area = 0.0;    // A_t
  double cell_area = 0.0;       // cell area inside the outline
  double porosity() const { return outline_area > 0.0 ? 1.0 - cell_area / outline_area : 0.0; }
};

inline TissueMeasure tissue_measure(const TissueLayout &layout, const std::vector<Vec2> &centroids,
                                    const std::vector<double> &areas)
{
  TissueMeasure m;
  if (!layout.has_outline()) return m;
  m.outline_area = polygon_area(layout.outline, centroids);
  const int nb = (int) layout.outline.size();
  for (size_t c = 0; c < areas.size(); c++)
    if (layout.inner[c]) m.cell_area += areas[c];
  for (int k = 0; k < nb; k++) {
    const Vec2 &a = centroids[layout.outline[(k + nb - 1) % nb]];
    const Vec2 &v = centroids[layout.outline[k]];
    const Vec2 &b = centroids[layout.outline[(k + 1) % nb]];
    // interior angle of a counter-clockwise polygon at v: pi less the turn from a->v to v->b
    const double s1x = v.x - a.x, s1y = v.y - a.y, s2x = b.x - v.x, s2y = b.y - v.y;
    const double turn = std::atan2(s1x * s2y - s1y * s2x, s1x * s2x + s1y * s2y);
    m.cell_area += areas[layout.outline[k]] * (M_PI - turn) / (2.0 * M_PI);
  }
  return m;
}

// mean, standard deviation (population), smallest and largest of a sample
struct Spread {
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
  int count = 0;
};

inline Spread spread(const std::vector<double> &values)
{
  Spread s;
  s.count = (int) values.size();
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  for (double v : values) s.mean += v / s.count;
  for (double v : values) s.sd += (v - s.mean) * (v - s.mean) / s.count;
  s.sd = std::sqrt(s.sd);
  return s;
}

}    // namespace PlantCell

#endif
