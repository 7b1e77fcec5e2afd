/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(plantcell/cell,ComputePlantCellCell);
// clang-format on
#else

#ifndef LMP_COMPUTE_PLANTCELL_CELL_H
#define LMP_COMPUTE_PLANTCELL_CELL_H

#include "compute.h"

#include <vector>

namespace PlantCell {
class FluidModel;
}

namespace LAMMPS_NS {

class ComputePlantCellCell : public Compute {
 public:
  // columns of the per-cell array (the doc page lists them 1-based)
  enum Column {
    AREA, PERIMETER, DIAMETER, ROUNDNESS, ELONGATION, COMPACTNESS, MAJOR_AXIS, MINOR_AXIS,
    CENTROID_X, CENTROID_Y, NWALL, NFLUID, FLUID_MASS, PRESSURE, DENSITY, STRETCH, BOND_LENGTH,
    BOND_FORCE, FORCE_THEORY, CONSISTENCY, LEAKS, NCOLUMNS
  };
  // global vector: the cell averages of the columns, then these
  enum Extra { NCELLS = NCOLUMNS, LEAKS_TOTAL, NEIGH_MAX, NEIGH_MIN, NEIGH_AVE, NEIGH_NONE, NVECTOR };

  ComputePlantCellCell(class LAMMPS *, int, char **);
  ~ComputePlantCellCell() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_array() override;
  void compute_vector() override;
  double memory_usage() override;

 private:
  std::vector<int> is_fluid, is_wall;    // per atom type (1..ntypes)
  double h_keyword;                      // smoothing length given to the compute (0: from the pair)
  double h;                              // smoothing length in use; neighbours within 2h
  PlantCell::FluidModel *fluid;
  class NeighList *list;
  int ncells;
  std::vector<double> sums, ring, shape_sums, reach2, leaks;    // per-cell reduction buffers
  double **table;                                       // ncells x NCOLUMNS (array)

  int count_cells();
  void grow(int);
};

}    // namespace LAMMPS_NS

#endif
#endif
