// The stage rows of a fix plantcell/drying with ID "dry" (f_dry[stage][column]) as the drying
// tests read them, with short names for the columns.
#ifndef PLANTCELL_DRYING_ROWS_H
#define PLANTCELL_DRYING_ROWS_H

#include "plantcell_columns.h"
#include "plantcell_test.h"

#include <string>
#include <vector>

namespace PlantCellTest {

// short names of the columns of a stage row (0-based), from the package's column table
using S = PlantCell::StageCol;
enum DryingColumn {
  STAGE = S::STAGE, X = S::MOISTURE, AREA = S::AREA_RATIO, DIAM = S::DIAMETER_RATIO,
  PERIM = S::PERIMETER_RATIO, ROUND = S::ROUNDNESS_RATIO, ELONG = S::ELONGATION,
  COMPACT = S::COMPACTNESS, TURGOR = S::TURGOR, DENSITY = S::DENSITY, CONSIST = S::CONSISTENCY,
  LEAKS = S::LEAKS, DMIN = S::MIN_DISTANCE, NEIGH = S::NEIGH_MAX, MASS = S::MASS_RATIO,
  THICK = S::THICKNESS, STEPS = S::STEPS, CONVERGED = S::CONVERGED, WALLTIME = S::WALL_TIME,
  NEIGHBOR_LOAD = S::NEIGHBOR_LOAD, BROKEN = S::BROKEN, TISSUE_AREA = S::TISSUE_AREA_RATIO,
  POROSITY = S::POROSITY, FLUID_AREA = S::FLUID_AREA_RATIO, MARGIN = S::MARGIN, NCOL = S::COUNT
};

class DryingTest : public LammpsTest {
 protected:
  // the rows of the first nstages stages
  std::vector<std::vector<double>> rows(int nstages)
  {
    std::vector<std::vector<double>> r(nstages, std::vector<double>(NCOL));
    for (int s = 0; s < nstages; s++)
      for (int c = 0; c < NCOL; c++)
        r[s][c] = evaluate("f_dry[" + std::to_string(s + 1) + "][" + std::to_string(c + 1) + "]");
    return r;
  }
};

}    // namespace PlantCellTest

#endif
