// FN-SPH with pair plantcell/sph on the turgid single cell: the fixed neighbourhoods give the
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
  // per-tag values of `name` (x, v or f, columns 0 and 1) after `steps` steps in a neighbour mode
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
  EXPECT_EQ(fix->compute_vector(0), 1.0);    // no rebuild of the neighbourhoods was due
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
