// Extreme drying: the calibrated single cell (examples/drying/in.drying_singlecell) through
// x = 1.0 ... 0.2, 0.1, 0.05 runs to the end with zero leaks, no tensile clumping, the mass law
// exact, and wrinkling walls (roundness falls).
#include "plantcell_test.h"

#include "fix.h"
#include "modify.h"
#include "plantcell_columns.h"

#include <cmath>

using namespace PlantCellTest;

class ExtremeDrying : public LammpsTest {};

TEST_F(ExtremeDrying, SingleCellToFivePercentMoisture)
{
  const std::string source = PLANTCELL_SOURCE_DIR;
  command("variable potentials index " + source + "/potentials\n"
          "variable common index " + source + "/examples/common\n"
          "variable drying index \"schedule 1.0 0.8 0.6 0.4 0.2 0.1 0.05\"\n"
          "variable nrun index 200000\n"
          "include " + source + "/examples/drying/in.drying_singlecell");
  auto *fix = lmp->modify->fix[lmp->modify->find_fix("dry")];
  auto row = [&](int stage, int column) { return fix->compute_array(stage, column); };
  const double solids = 0.48;    // fix plantcell/drying's calibrated default
  for (int stage = 0; stage < 7; stage++) {
    SCOPED_TRACE("stage " + std::to_string(stage));
    EXPECT_EQ(row(stage, PlantCell::StageCol::LEAKS), 0.0);
    EXPECT_GT(row(stage, PlantCell::StageCol::MIN_DISTANCE), 0.4);    // no clumping
    const double x = row(stage, PlantCell::StageCol::MOISTURE);
    EXPECT_NEAR(row(stage, PlantCell::StageCol::MASS_RATIO), solids + (1.0 - solids) * x, 1e-12);
  }
  EXPECT_DOUBLE_EQ(row(6, PlantCell::StageCol::MOISTURE), 0.05);
  EXPECT_LT(row(6, PlantCell::StageCol::AREA_RATIO), row(4, PlantCell::StageCol::AREA_RATIO));
  // slack walls wrinkle (measured R/R0 0.811 at x = 0.05; a round ring stays at 1)
  EXPECT_LT(row(6, PlantCell::StageCol::ROUNDNESS_RATIO), 0.85);
}
