/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Where the middle lamella joins two cells (pure geometry, no LAMMPS): which cells of a scene
   are neighbours, and which of their wall particles face each other. plantcell/create turns
   every link into a bond of the lamella bond type (bond_style plantcell/wall, role lamella).

   Facing wall particles: a of cell A and b of cell B are linked when b is the wall particle of
   B nearest to a, or a the one of A nearest to b, and they are at most `range` apart. Each side
   then has a link wherever the other wall is within range (no particle of the contact patch is
   left out when the rings have different spacings), and the rule is symmetric in A and B, so
   that every rank finds the same links from the geometry alone.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_LAMELLA_H
#define LMP_PLANTCELL_LAMELLA_H

#include "plantcell_polygon.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace PlantCell {

// wall particle a of the first cell linked to wall particle b of the second (ring indices)
struct LamellaLink {
  int a, b;
  bool operator<(const LamellaLink &o) const { return a < o.a || (a == o.a && b < o.b); }
  bool operator==(const LamellaLink &o) const { return a == o.a && b == o.b; }
};

// the links between wall rings wa and wb (positions in one frame), sorted by (a, b)
inline std::vector<LamellaLink> lamella_links(const std::vector<Vec2> &wa,
                                              const std::vector<Vec2> &wb, double range)
{
  const double range_sq = range * range;
  auto dist_sq = [](const Vec2 &p, const Vec2 &q) {
    return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
  };
  // the nearest particle of `to` for each particle of `from` that has one within range
  auto nearest = [&](const std::vector<Vec2> &from, const std::vector<Vec2> &to, bool swap,
                     std::vector<LamellaLink> &out) {
    for (int i = 0; i < (int) from.size(); i++) {
      int best = -1;
      double best_sq = range_sq;
      for (int j = 0; j < (int) to.size(); j++) {
        const double d = dist_sq(from[i], to[j]);
        if (d <= best_sq) {
          // ties go to the lower index, so that the choice does not depend on the loop order
          if (d < best_sq || best < 0 || j < best) best = j;
          best_sq = d;
        }
      }
      if (best >= 0) out.push_back(swap ? LamellaLink{best, i} : LamellaLink{i, best});
    }
  };
  std::vector<LamellaLink> links;
  nearest(wa, wb, false, links);
  nearest(wb, wa, true, links);
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

// two cells whose centres are less than `reach` apart: cell `first` < cell `second`, and the
// shift to add to the second's positions to bring it next to the first (a periodic image)
struct CellNeighbours {
  int first, second;
  Vec2 shift;
};

// the pairs of centres closer than `reach`, each once, sorted by (first, second); period.x or
// period.y > 0: periodic in that direction with that length (the nearest image; the period must
// exceed 2 reach). Binned in squares of side reach: O(number of centres).
inline std::vector<CellNeighbours> neighbour_cells(const std::vector<Vec2> &centres, double reach,
                                                   Vec2 period)
{
  // per direction: bins of side >= reach; a periodic direction has a whole number of them
  struct Axis {
    double length, side;
    long count;    // bins across a periodic direction, 0 if not periodic
    long bin(double u) const
    {
      if (count == 0) return (long) std::floor(u / side);
      const long b = (long) std::floor((u - length * std::floor(u / length)) / side);
      return std::min(b, count - 1);
    }
    long wrap(long b) const { return count > 0 ? ((b % count) + count) % count : b; }
    double nearest(double d) const { return count > 0 ? d - length * std::round(d / length) : d; }
  };
  auto axis = [reach](double length) {
    if (length <= 0.0) return Axis{0.0, reach, 0};
    const long n = std::max(1L, (long) std::floor(length / reach));
    return Axis{length, length / n, n};
  };
  const Axis ax = axis(period.x), ay = axis(period.y);
  std::map<std::pair<long, long>, std::vector<int>> bins;
  for (int c = 0; c < (int) centres.size(); c++)
    bins[{ax.bin(centres[c].x), ay.bin(centres[c].y)}].push_back(c);

  std::vector<CellNeighbours> pairs;
  std::vector<int> seen;
  for (int c = 0; c < (int) centres.size(); c++) {
    const long bx = ax.bin(centres[c].x), by = ay.bin(centres[c].y);
    seen.clear();
    for (long dx = -1; dx <= 1; dx++)
      for (long dy = -1; dy <= 1; dy++) {
        auto it = bins.find({ax.wrap(bx + dx), ay.wrap(by + dy)});
        if (it == bins.end()) continue;
        for (int d : it->second) {
          // a bin may be visited twice across a short periodic direction
          if (d <= c || std::find(seen.begin(), seen.end(), d) != seen.end()) continue;
          seen.push_back(d);
          const double ddx = ax.nearest(centres[d].x - centres[c].x);
          const double ddy = ay.nearest(centres[d].y - centres[c].y);
          if (ddx * ddx + ddy * ddy >= reach * reach) continue;
          pairs.push_back(
              {c, d, {centres[c].x + ddx - centres[d].x, centres[c].y + ddy - centres[d].y}});
        }
      }
  }
  std::sort(pairs.begin(), pairs.end(), [](const CellNeighbours &p, const CellNeighbours &q) {
    return p.first < q.first || (p.first == q.first && p.second < q.second);
  });
  return pairs;
}

}    // namespace PlantCell

#endif
