// FN-SPH through a full drying schedule: with the automatic rebuild policy every stage metric
// equals the one of LAMMPS's binned Verlet list. The cell shrinks to A/A0 ~ 0.38, moving wall
// particles by ~30 um, many times the distance after which a stored neighborhood could miss a
// pair, so the rebuilds are exercised.
#include "drying_deck.h"
#include "plantcell_test.h"

#include "fix.h"
#include "modify.h"
#include "plantcell_columns.h"
#include "fix_plantcell_fn.h"

#include <cmath>

using namespace PlantCellTest;

namespace {

// the full default schedule, a wall contraction that keeps the fluid out of tension, capped stages
const std::string drying = "fix dry fluid plantcell/drying cell cell schedule 1.0 0.8 0.6 0.4 0.2 "
                           "solids 0.14 contraction 0.5 every 200 ramp 10 ke_tol 1.0e-3 "
                           "area_tol 1.0e-5 max_steps 3000";

class FNDrying : public LammpsTest {
 protected:
  std::vector<std::vector<double>> stage_rows(const std::string &neighbor_lines)
  {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(singlecell_deck(neighbor_lines +
                            "\nfix damp all viscous 30000.0\n"
                            "compute cell all plantcell/cell fluid_type 1 wall_type 2") +
            "group fluid type 1\n" + drying + "\nrun 100000 post no");
    auto *fix = lmp->modify->fix[lmp->modify->find_fix("dry")];
    std::vector<std::vector<double>> rows(5);
    for (int i = 0; i < 5; i++)
      for (int j = 0; j < PlantCell::StageCol::COUNT; j++)
        rows[i].push_back(fix->compute_array(i, j));
    return rows;
  }
};

}    // namespace

TEST_F(FNDrying, AutomaticPolicyGivesTheStageMetricsOfTheVerletList)
{
  const std::string verlet = "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes";
  const auto reference = stage_rows(verlet);
  const auto fixed = stage_rows(verlet + "\nfix fn all plantcell/fn rebuild auto");
  auto *fn =
      dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(lmp->modify->fix[lmp->modify->find_fix("fn")]);
  EXPECT_GE(fn->compute_vector(0), 5.0);    // rebuilt by the displacement bound alone
  EXPECT_EQ(fn->compute_vector(2), 0.0);    // and nothing missed at the end
  EXPECT_LT(reference[4][PlantCell::StageCol::AREA_RATIO], 0.5);    // the cell did shrink
  for (int i = 0; i < 5; i++)
    for (int j = 0; j < PlantCell::StageCol::COUNT; j++) {
      if (j == PlantCell::StageCol::WALL_TIME) continue;
      // the smallest pair distance of a clumped stage is round-off (1e-14 spacings): absolute
      const double tolerance =
          j == PlantCell::StageCol::MIN_DISTANCE ? 1e-6 : 1e-6 * std::fabs(reference[i][j]);
      EXPECT_NEAR(fixed[i][j], reference[i][j], tolerance) << "stage " << i << " column " << j;
    }
}

// the drying fix asks for new neighborhoods at every stage: rebuild run finds them again then
// (once at the run's set-up, once per stage), rebuild never keeps the first ones
TEST_F(FNDrying, StagesRebuildTheNeighborhoodsOnlyUnderRebuildRun)
{
  const std::string verlet = "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes";
  auto builds = [&](const std::string &policy) {
    const auto rows = stage_rows(verlet + "\nfix fn all plantcell/fn rebuild " + policy);
    EXPECT_EQ(rows[4][PlantCell::StageCol::STAGE], 5.0) << policy;
    auto *fn =
        dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(lmp->modify->fix[lmp->modify->find_fix("fn")]);
    return fn->compute_vector(0);
  };
  EXPECT_EQ(builds("never"), 1.0);
  // once at the set-up and once per stage; a request made in a stage that ends before the next
  // re-neighboring (the fresh stage, nothing moves) is served with the next stage's: 5 or 6,
  // not once per ramp increment (10 per stage)
  const double run = builds("run");
  EXPECT_GE(run, 5.0);
  EXPECT_LE(run, 6.0);
}
