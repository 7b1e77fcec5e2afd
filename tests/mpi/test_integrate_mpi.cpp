// fix plantcell/integrate on 2 ranks equals 1 rank over 300 steps of the seven-cell cluster
// (its per-atom state crosses ranks with the atoms in the middle of a step).
#include "plantcell_test.h"
#include "singlecell_deck.h"

#include <cmath>
#include <memory>

using namespace PlantCellTest;

class IntegrateMPI : public LammpsTest {
 protected:
  // 300 steps of the seven-cell cluster (its deck integrates with fix plantcell/integrate, or
  // with `integrate`, a replacement fix line) on 2 ranks and on 1: positions and densities agree
  void expect_two_ranks_equal_one(const std::string &integrate = "")
  {
    std::string deck =
        scene_deck("cluster", 300.0, "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes");
    if (!integrate.empty()) deck += "unfix integrate\n" + integrate + "\n";
    deck += "velocity all set 2.0 1.5 0.0 units box\nrun 300 post no";
    std::unique_ptr<LAMMPS_NS::LAMMPS> parallel(make_lammps(MPI_COMM_WORLD));
    run_commands(parallel.get(), deck);
    std::unique_ptr<LAMMPS_NS::LAMMPS> serial(make_lammps(MPI_COMM_SELF));
    run_commands(serial.get(), deck);
    for (const char *name : {"x", "rho"}) {
      const auto a = gather_by_tag(serial.get(), name), b = gather_by_tag(parallel.get(), name);
      ASSERT_EQ(a.size(), 5264u);
      for (const auto &kv : a)
        ASSERT_NEAR(b.at(kv.first), kv.second, 1e-10 * std::fabs(kv.second) + 1e-12);
    }
  }
};

TEST_F(IntegrateMPI, TwoRanksEqualOneRank)
{
  expect_two_ranks_equal_one();
}

// relax fire parts cell (one FIRE control per cell's fluid and wall): the per-part power and
// norms are reduced over the ranks, so 2 ranks steer exactly as 1 (the stops included)
TEST_F(IntegrateMPI, FireOnTwoRanksEqualsOneRank)
{
  expect_two_ranks_equal_one(
      "fix integrate all plantcell/integrate relax fire parts cell wall_inertia 4");
}
