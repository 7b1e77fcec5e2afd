// The turgid single cell of examples/singlecell/in.singlecell (96 wall + 656 fluid particles),
// relaxed for 10000 steps instead of up to 400000: it keeps the seed's turgid state (D = 163.5 um,
// P = 187 kPa), stays round, loses no fluid, conserves the fluid mass, and the wall force follows
// the Laplace law P r T to within 2 % (no virial correction in this plain-SPH cell: -1.2 % after
// the full relaxation, the kernel gradient sums next to the wall; see test_drying_consistency for
// the corrected fluid).
#include "plantcell_test.h"

#include <cmath>

using namespace PlantCellTest;

class SingleCell : public LammpsTest {};

TEST_F(SingleCell, TurgidStateOfTheSeed)
{
  const std::string source = PLANTCELL_SOURCE_DIR;
  command("variable potentials index " + source + "/potentials/apple.plantcell\n"
          "variable nrelax index 10000\n"
          "variable common index " + source + "/examples/common\n"
          "include " + source + "/examples/singlecell/in.singlecell");
  const double mass0 = 656 * evaluate("mass[700]");    // fluid atoms are IDs 97-752
  EXPECT_NEAR(evaluate("c_cell[3]"), 163.5, 0.05);      // um
  EXPECT_GT(evaluate("c_cell[4]"), 0.999);               // roundness
  // kPa: the full relaxation (reference log, 255000 steps) ends at 186.97
  EXPECT_NEAR(evaluate("c_cell[14]"), 187.0, 2.0);
  EXPECT_NEAR(evaluate("c_cell[15]"), 1.0 + 187.0 / 1.9e4, 1e-4);    // pg/um^3
  EXPECT_EQ(evaluate("c_cell[21]"), 0.0);                // leaks
  EXPECT_NEAR(evaluate("c_cell[13]"), mass0, 1e-9 * mass0);
  // Laplace law: F_theory = P r T = 1.53 mN (seed 1.531 mN); measured consistency +1.36 % after
  // 10000 steps, -1.20 % after the full relaxation
  EXPECT_NEAR(evaluate("c_cell[19]"), 1.531e6, 0.012e6);
  EXPECT_LT(std::fabs(evaluate("c_cell[20]")), 0.02);
  // the fluid starts consistent with its arrangement, so it relaxes instead of creeping:
  // 1.7e-5 of the peak after 10000 steps (2.3e-6 after 100500)
  EXPECT_LT(evaluate("v_ke_ratio"), 1e-4);
}
