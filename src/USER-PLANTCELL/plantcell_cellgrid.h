/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   A cell-linked grid for occasional neighbor searches (fix plantcell/fn builds
   its fixed neighborhoods with it, without LAMMPS's neighbor lists).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_CELLGRID_H
#define LMP_PLANTCELL_CELLGRID_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace PlantCell {

class CellGrid {
 public:
  // bin points x[0..n) into cells of side >= cut (dim = 2 ignores z)
  void build(const double *const *x, int n, double cut, int dim)
  {
    points = x;
    dimension = dim;
    for (int d = 0; d < 3; d++) {
      lo[d] = 0.0;
      ncell[d] = 1;
    }
    if (n == 0) {
      start.assign(2, 0);
      order.clear();
      return;
    }
    double hi[3];
    for (int d = 0; d < 3; d++) lo[d] = hi[d] = x[0][d];
    for (int k = 1; k < n; k++)
      for (int d = 0; d < dim; d++) {
        lo[d] = std::min(lo[d], x[k][d]);
        hi[d] = std::max(hi[d], x[k][d]);
      }
    // cells of side cut, enlarged where needed so that there are at most ~8 cells per point
    double size = cut, cells = 1.0;
    for (int d = 0; d < dim; d++) cells *= (hi[d] - lo[d]) / cut + 1.0;
    const double max_cells = 8.0 * n + 64.0;
    if (cells > max_cells) size *= std::pow(cells / max_cells, 1.0 / dim);
    for (int d = 0; d < dim; d++) {
      inv_size[d] = 1.0 / size;
      ncell[d] = (int) ((hi[d] - lo[d]) * inv_size[d]) + 1;
    }
    const int total = ncell[0] * ncell[1] * ncell[2];
    start.assign(total + 1, 0);
    cell_of.resize(n);
    for (int k = 0; k < n; k++) {
      cell_of[k] = cell_index(x[k]);
      start[cell_of[k] + 1]++;
    }
    for (int c = 0; c < total; c++) start[c + 1] += start[c];
    order.resize(n);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int k = 0; k < n; k++) order[fill[cell_of[k]]++] = k;
  }

  // call f(j, rsq) for every binned point j with |x_j - xi|^2 < cutsq (cutsq <= cut^2 of build)
  template <class F> void for_each_within(const double *xi, double cutsq, F &&f) const
  {
    int c[3];
    cell_coords(xi, c);
    const int zr = dimension == 3 ? 1 : 0;
    for (int cz = c[2] - zr; cz <= c[2] + zr; cz++) {
      if (cz < 0 || cz >= ncell[2]) continue;
      for (int cy = c[1] - 1; cy <= c[1] + 1; cy++) {
        if (cy < 0 || cy >= ncell[1]) continue;
        for (int cx = c[0] - 1; cx <= c[0] + 1; cx++) {
          if (cx < 0 || cx >= ncell[0]) continue;
          const int cell = (cz * ncell[1] + cy) * ncell[0] + cx;
          for (int m = start[cell]; m < start[cell + 1]; m++) {
            const int j = order[m];
            const double dx = points[j][0] - xi[0];
            const double dy = points[j][1] - xi[1];
            const double dz = dimension == 3 ? points[j][2] - xi[2] : 0.0;
            const double rsq = dx * dx + dy * dy + dz * dz;
            if (rsq < cutsq) f(j, rsq);
          }
        }
      }
    }
  }

 private:
  const double *const *points = nullptr;
  int dimension = 3;
  double lo[3] = {0.0, 0.0, 0.0};
  double inv_size[3] = {1.0, 1.0, 1.0};
  int ncell[3] = {1, 1, 1};
  std::vector<int> start, order, cell_of;

  void cell_coords(const double *xi, int *c) const
  {
    for (int d = 0; d < 3; d++) {
      c[d] = 0;
      if (d < dimension) c[d] = std::min(ncell[d] - 1, std::max(0, (int) ((xi[d] - lo[d]) * inv_size[d])));
    }
  }
  int cell_index(const double *xi) const
  {
    int c[3];
    cell_coords(xi, c);
    return (c[2] * ncell[1] + c[1]) * ncell[0] + c[0];
  }
};

}    // namespace PlantCell

#endif
