/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(plantcell/cell,ComputePlantCellCell);
// clang-format on
#else

#ifndef LMP_COMPUTE_PLANTCELL_CELL_H
#define LMP_COMPUTE_PLANTCELL_CELL_H

#include "compute.h"
#include "plantcell_model.h"
#include "plantcell_rings.h"

#include <vector>

namespace LAMMPS_NS {

class ComputePlantCellCell : public Compute, public PlantCell::CellMetrics {
 public:
  ComputePlantCellCell(class LAMMPS *, int, char **);
  ~ComputePlantCellCell() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_array() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

  // PlantCell::CellMetrics
  void evaluate() override;
  int cell_count() const override { return ncells; }
  const double *cell_row(int c) const override { return table[c]; }
  const double *reduced() const override { return vector; }
  const std::vector<double> &signed_areas() const override { return signed_area; }
  void measure_rings() override;
  const PlantCell::RingTopology &rings() override;

 private:
  std::vector<int> is_fluid, is_wall;    // per atom type (1..ntypes)
  int fluid_types_given, wall_types_given;
  double h_keyword;                      // smoothing length given to the compute (0: from the pair)
  double h;                              // smoothing length in use; neighbors within 2h
  PlantCell::FluidModel *fluid;
  PlantCell::RingTopology ring_topology;
  class NeighList *list;
  int ncells;
  bigint evaluated_at;                   // time step of the last evaluation (-1: none)
  // per-cell reduction buffers
  std::vector<double> sums, shape_sums, reach2, neighbor_sums, neighbor_extremes;
  std::vector<double> signed_area;       // per molecule ID
  std::vector<int> orientation;          // per cell: +1 / -1 ring sense, 0 no ring
  double **table;                        // ncells x CellCol::COUNT (array)
  int nmax_atom;
  double **atom_table;                   // per atom: its cell's row (per-atom array)

  void select_types(const char *what, const std::string &spec, std::vector<int> &flags);
  int count_cells();
  void grow(int);
  void sum_cell_contents(bool walls_only);
  void sum_polygons();
  void count_neighbors_and_leaks();
  void fill_rows();
  void reduce_rows();
};

}    // namespace LAMMPS_NS

#endif
#endif
