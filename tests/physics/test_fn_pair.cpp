// FN-SPH with pair plantcell/sph on the turgid single cell: the fixed neighborhoods give the
// forces and trajectories of LAMMPS's binned Verlet list.
#include "plantcell_test.h"
#include "singlecell_deck.h"

#include "fix_plantcell_fn.h"
#include "force.h"
#include "neighbor.h"

#include <cmath>

using namespace PlantCellTest;

namespace {

const std::string verlet = "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes";
const std::string fn = verlet + "\nfix fn all plantcell/fn rebuild auto";

double largest(const std::map<long, double> &a)
{
  double m = 0.0;
  for (const auto &kv : a) m = std::max(m, std::fabs(kv.second));
  return m;
}

class FNPair : public LammpsTest {
 protected:
  // per-tag values of `name` (x, v or f, columns 0 and 1) after `steps` steps in a neighbor mode
  std::vector<std::map<long, double>> state(const std::string &mode, int steps,
                                            const std::string &name)
  {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(singlecell_deck(mode));
    command("run " + std::to_string(steps) + " post no");
    return {peratom_by_tag(name, 0), peratom_by_tag(name, 1)};
  }
};

}    // namespace

TEST_F(FNPair, ForcesAtStepZeroEqualTheVerletList)
{
  const auto reference = state(verlet, 0, "f");
  const auto drho_reference = peratom_by_tag("drho");
  const auto fixed = state(fn, 0, "f");
  const auto drho_fixed = peratom_by_tag("drho");
  ASSERT_EQ(reference[0].size(), 752u);
  for (int d = 0; d < 2; d++) {
    const double scale = largest(reference[d]);
    ASSERT_GT(scale, 0.0);
    for (const auto &kv : reference[d])
      EXPECT_NEAR(fixed[d].at(kv.first), kv.second, 1e-12 * scale) << "atom " << kv.first;
  }
  const double scale = largest(drho_reference);
  for (const auto &kv : drho_reference)
    EXPECT_NEAR(drho_fixed.at(kv.first), kv.second, 1e-12 * scale) << "atom " << kv.first;
  // the pair style took the fix's list and made no request of its own
  EXPECT_EQ(lmp->neighbor->old_nrequest, 0);
}

TEST_F(FNPair, ThousandStepTrajectoryEqualsTheVerletList)
{
  const auto reference = state(verlet, 1000, "x");
  const auto fixed = state(fn, 1000, "x");
  auto *fix = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(
      lmp->modify->fix[lmp->modify->find_fix("fn")]);
  EXPECT_EQ(fix->compute_vector(0), 1.0);    // no rebuild of the neighborhoods was due
  EXPECT_EQ(fix->compute_vector(2), 0.0);    // nothing missed at the end
  for (int d = 0; d < 2; d++)
    for (const auto &kv : reference[d])
      EXPECT_NEAR(fixed[d].at(kv.first), kv.second, 1e-8 * 163.5) << "atom " << kv.first;
  // the cell did move: the comparison is not between two resting states
  const auto start = state(verlet, 0, "x");
  double moved = 0.0;
  for (const auto &kv : start[0]) moved = std::max(moved, std::fabs(reference[0].at(kv.first) - kv.second));
  EXPECT_GT(moved, 1e-3);
}

TEST_F(FNPair, AutomaticRebuildsFollowLargeMotionExactly)
{
  // the cell drifts by 8 um and is sheared: more than the (3h - 2h - skin)/2 = 2.8 um after which
  // a pair could be missed, so the automatic policy must rebuild, and stay equal to the Verlet list
  const std::string motion = "velocity all set 2.0 0.0 0.0 units box\n"
                             "variable shear atom 0.5*y/80.0\nvelocity all set v_shear NULL NULL sum yes units box";
  auto run_mode = [&](const std::string &mode) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(singlecell_deck(mode) + motion + "\nrun 2000 post no");
    return std::vector<std::map<long, double>>{peratom_by_tag("x", 0), peratom_by_tag("x", 1)};
  };
  const auto reference = run_mode(verlet);
  const auto fixed = run_mode(fn);
  auto *fix = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(
      lmp->modify->fix[lmp->modify->find_fix("fn")]);
  EXPECT_GE(fix->compute_vector(0), 3.0);    // the first build and at least two rebuilds
  EXPECT_EQ(fix->compute_vector(2), 0.0);    // nothing missed
  for (int d = 0; d < 2; d++)
    for (const auto &kv : reference[d])
      EXPECT_NEAR(fixed[d].at(kv.first), kv.second, 1e-6 * 163.5) << "atom " << kv.first;
  // the automatic criterion is conservative: the cell moved nearly rigidly, so the seed's
  // never-rebuilt neighborhoods still hold every pair (and FN-never equals the Verlet list)
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(singlecell_deck(verlet + "\nfix fn all plantcell/fn rebuild never") + motion +
          "\nrun 2000 post no");
  fix = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(lmp->modify->fix[lmp->modify->find_fix("fn")]);
  EXPECT_EQ(fix->compute_vector(0), 1.0);
  EXPECT_EQ(fix->compute_vector(2), 0.0);
  for (int d = 0; d < 2; d++) {
    const auto never = peratom_by_tag("x", d);
    for (const auto &kv : reference[d]) EXPECT_NEAR(never.at(kv.first), kv.second, 1e-6 * 163.5);
  }
}
