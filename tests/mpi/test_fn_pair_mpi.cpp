// FN-SPH with pair plantcell/sph on the turgid single cell: 2 ranks equal 1 rank, and a restart
// in the middle of a run continues identically (the stored neighborhoods come back).
#include "plantcell_test.h"
#include "singlecell_deck.h"

#include "fix_plantcell_fn.h"

#include <cmath>
#include <cstdio>

using namespace PlantCellTest;

namespace {

const std::string fn = "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\n"
                       "fix fn all plantcell/fn rebuild never";

// positions (x, y) by atom ID gathered from an instance
std::vector<std::map<long, double>> positions(LAMMPS_NS::LAMMPS *lmp)
{
  return {gather_by_tag(lmp, "x", 0), gather_by_tag(lmp, "x", 1)};
}

void expect_same(const std::vector<std::map<long, double>> &a,
                 const std::vector<std::map<long, double>> &b, double tolerance)
{
  ASSERT_EQ(a[0].size(), b[0].size());
  for (int d = 0; d < 2; d++)
    for (const auto &kv : a[d])
      EXPECT_NEAR(b[d].at(kv.first), kv.second, tolerance) << "atom " << kv.first << " dim " << d;
}

}    // namespace

class FNPairMPI : public LammpsTest {};

TEST_F(FNPairMPI, TwoRanksEqualOneRankOver100Steps)
{
  command(singlecell_deck(fn) + "run 100 post no");
  const auto distributed = positions(lmp.get());
  std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
  run_commands(one.get(), singlecell_deck(fn) + "run 100 post no");
  expect_same(positions(one.get()), distributed, 1e-10 * 163.5);
}

TEST_F(FNPairMPI, RestartMidRunContinuesIdentically)
{
  // the uninterrupted reference splits the run the same way: a new run resets fix sph's
  // extrapolated velocities, so 50 + 50 steps differ from 100 at the 1e-8 level
  command(singlecell_deck(fn) + "run 50 post no\nrun 50 post no");
  const auto straight = positions(lmp.get());

  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(singlecell_deck(fn) + "run 50 post no\nwrite_restart fn_pair.restart");
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart fn_pair.restart\n" + fn.substr(fn.find("fix fn")) +
          "\nfix integrate all plantcell/integrate\nfix plane all enforce2d\n"
          "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\nrun 50 post no");
  auto *fix = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(
      lmp->modify->fix[lmp->modify->find_fix("fn")]);
  EXPECT_EQ(fix->compute_vector(0), 1.0);    // the stored neighborhoods were used, not rebuilt
  expect_same(straight, positions(lmp.get()), 1e-10 * 163.5);
  if (rank() == 0) std::remove("fn_pair.restart");
}
