// The stage rows of a fix plantcell/drying with ID "dry" (f_dry[stage][column]) as the drying
// tests read them, with short names for the columns.
#ifndef PLANTCELL_DRYING_ROWS_H
#define PLANTCELL_DRYING_ROWS_H

#include "fix_plantcell_drying.h"
#include "plantcell_test.h"

#include <string>
#include <vector>

namespace PlantCellTest {

// the columns of a stage row, 0-based, in the order of FixPlantCellDrying::Column
enum DryingColumn { STAGE, X, AREA, DIAM, PERIM, ROUND, ELONG, COMPACT, TURGOR, DENSITY, CONSIST,
                    LEAKS, DMIN, NEIGH, MASS, THICK, STEPS, CONVERGED, WALLTIME, NEIGHBOUR_LOAD,
                    NCOL };
static_assert((int) NCOL == (int) LAMMPS_NS::FixPlantCellDrying::NCOLUMNS &&
                  (int) NEIGHBOUR_LOAD == (int) LAMMPS_NS::FixPlantCellDrying::NEIGHBOUR_LOAD,
              "the test's column names follow fix plantcell/drying's columns");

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
