// fix plantcell/fn without a fluid pair style: the stored neighborhoods and the half list the
// fix hands to the pair style, against brute-force pair sets; rebuild policies; restart.
#include "plantcell_test.h"

#include "fix_plantcell_fn.h"
#include "comm.h"
#include "neigh_list.h"

#include <cmath>
#include <set>
#include <utility>

using namespace PlantCellTest;

namespace {

// a perturbed 2-D lattice in a periodic box, atoms created one by one (IDs independent of ranks)
std::string lattice_deck()
{
  std::string d = R"(units micro
dimension 2
atom_style sph
atom_modify map array
boundary p p p
region box block 0 100 0 80 -2.5 2.5 units box
create_box 1 box
mass 1 25.0
)";
  for (int a = 0; a < 20; a++)
    for (int b = 0; b < 16; b++)
      d += "create_atoms 1 single " + std::to_string(5.0 * a + 1.1 * std::sin(0.9 * b + 0.5 * a)) +
          " " + std::to_string(5.0 * b + 0.9 * std::cos(0.7 * a - 0.3 * b)) +
          " 0.0 remap yes units box\n";
  d += "pair_style zero 12.0\npair_coeff * *\nneighbor 1.0 bin\n";
  return d;
}

// all pairs (tag_i < tag_j) closer than cut, minimum image in the periodic box
std::set<std::pair<long, long>> pairs_within(LAMMPS_NS::LAMMPS *lmp, double cut)
{
  const auto x = gather_by_tag(lmp, "x", 0), y = gather_by_tag(lmp, "x", 1);
  std::set<std::pair<long, long>> pairs;
  for (const auto &a : x)
    for (const auto &b : x) {
      if (a.first >= b.first) continue;
      double dx = a.second - b.second, dy = y.at(a.first) - y.at(b.first);
      dx -= 100.0 * std::round(dx / 100.0);
      dy -= 80.0 * std::round(dy / 80.0);
      if (dx * dx + dy * dy < cut * cut) pairs.insert({a.first, b.first});
    }
  return pairs;
}

// deterministic per-atom displacements of up to 4 um in x and y
const std::string shuffle = "variable sx atom 4.0*sin(12.9898*id)\n"
                            "variable sy atom 4.0*cos(78.233*id)\n"
                            "displace_atoms all move v_sx v_sy 0.0 units box";

class FNLists : public LammpsTest {
 protected:
  LAMMPS_NS::FixPlantCellFN *fn()
  {
    return dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(
        lmp->modify->fix[lmp->modify->find_fix("fn")]);
  }
  // the half list of the fix as (smaller tag, larger tag) pairs on this rank
  std::set<std::pair<long, long>> active_pairs()
  {
    LAMMPS_NS::NeighList *list = fn()->neighbor_list();
    std::set<std::pair<long, long>> pairs;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = list->firstneigh[i][jj] & NEIGHMASK;
        const long a = lmp->atom->tag[i], b = lmp->atom->tag[j];
        EXPECT_TRUE(pairs.insert({std::min(a, b), std::max(a, b)}).second) << "pair listed twice";
      }
    }
    return pairs;
  }
  double fn_vector(int k) { return fn()->compute_vector(k); }
};

}    // namespace

TEST_F(FNLists, HalfListHoldsExactlyThePairsWithinCutoffPlusSkin)
{
  command(lattice_deck());
  command("fix fn all plantcell/fn\nrun 0 post no");
  // every pair within 2h = 12 um is listed once; the list radius is cutoff + skin = 13 um
  const auto listed = active_pairs();
  const auto inside_support = pairs_within(lmp.get(), 12.0);
  const auto inside_active = pairs_within(lmp.get(), 13.0);
  for (const auto &p : inside_support) EXPECT_TRUE(listed.count(p)) << p.first << "-" << p.second;
  for (const auto &p : listed) EXPECT_TRUE(inside_active.count(p)) << p.first << "-" << p.second;
  EXPECT_EQ(listed.size(), inside_active.size());

  // statistics: neighbors within the support per particle, from brute force
  std::map<long, int> count;
  for (const auto &p : inside_support) {
    count[p.first]++;
    count[p.second]++;
  }
  int most = 0, fewest = 1 << 30;
  for (const auto &c : count) {
    most = std::max(most, c.second);
    fewest = std::min(fewest, c.second);
  }
  EXPECT_EQ(fn_vector(0), 1.0);    // one build of the neighborhoods
  EXPECT_EQ(fn_vector(2), 0.0);    // nothing missed
  EXPECT_EQ(fn_vector(3), most);
  EXPECT_EQ(fn_vector(4), fewest);
  EXPECT_NEAR(fn_vector(5), 2.0 * inside_support.size() / 320.0, 1e-12);
  EXPECT_EQ(fn_vector(6), 0.0);
  // stored partners: within 1.5 x 12 um = 18 um
  EXPECT_GE(fn_vector(7), 3.14 * 18 * 18 / 25 * 0.7);
  // the ghost cutoff was raised to the stored radius, 18 um
  EXPECT_DOUBLE_EQ(lmp->comm->cutghostuser, 18.0);
}

TEST_F(FNLists, NeverPolicyReportsMissedPairsAutoRebuilds)
{
  command(lattice_deck());
  command("fix fn all plantcell/fn rebuild never\nrun 0 post no");
  EXPECT_EQ(fn_vector(2), 0.0);
  // move atoms by up to 5.7 um each, more than the stored radius allows: new pairs within 2h
  command(shuffle + "\nrun 0 post no");
  const auto listed = active_pairs();
  const auto inside_support = pairs_within(lmp.get(), 12.0);
  long missing = 0;
  for (const auto &p : inside_support) missing += listed.count(p) ? 0 : 1;
  EXPECT_GT(missing, 0);
  EXPECT_EQ(fn_vector(0), 1.0);    // never rebuilt
  EXPECT_EQ(fn_vector(2), (double) missing);

  // the same motion with the automatic policy: rebuilt, nothing missed
  command("unfix fn\nfix fn all plantcell/fn rebuild auto\nrun 0 post no");
  command(shuffle + "\nrun 0 post no");
  EXPECT_EQ(fn_vector(2), 0.0);
  const auto listed_auto = active_pairs();
  for (const auto &p : pairs_within(lmp.get(), 12.0)) EXPECT_TRUE(listed_auto.count(p));
}

TEST_F(FNLists, RunPolicyRebuildsAtEveryRun)
{
  command(lattice_deck());
  command("fix fn all plantcell/fn rebuild run\nrun 0 post no\nrun 0 post no\nrun 0 post no");
  EXPECT_EQ(fn_vector(0), 3.0);
}

TEST_F(FNLists, RestartKeepsTheStoredNeighborhoods)
{
  command(lattice_deck());
  command("fix fn all plantcell/fn rebuild never\nrun 0 post no");
  // move the atoms after the build: a rebuild would see the new geometry, the stored one not
  command(shuffle + "\nrun 0 post no");
  const double missed = fn_vector(2);
  EXPECT_GT(missed, 0.0);
  const auto before = active_pairs();
  command("write_restart fn_restart.bin");
  // a fresh instance reading the restart with the same fix continues with the stored partners
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart fn_restart.bin\npair_style zero 12.0\npair_coeff * *\n"
          "neighbor 1.0 bin\nfix fn all plantcell/fn rebuild never\nrun 0 post no");
  EXPECT_EQ(fn_vector(0), 1.0);    // the build count is restored and not incremented
  EXPECT_EQ(fn_vector(2), missed);
  EXPECT_EQ(active_pairs(), before);
}

TEST_F(FNLists, BadInput)
{
  command(lattice_deck());
  EXPECT_THAT(error_of("fix fn all plantcell/fn radius 0.5"),
              ::testing::HasSubstr("radius = 0.5 must be >= 1"));
  EXPECT_THAT(error_of("fix fn all plantcell/fn rebuild sometimes"),
              ::testing::HasSubstr("rebuild = 'sometimes'"));
  EXPECT_THAT(error_of("fix fn all plantcell/fn check -2"),
              ::testing::HasSubstr("check = -2 must be >= 0"));
  EXPECT_THAT(error_of("fix fn all plantcell/fn colour blue"),
              ::testing::HasSubstr("unknown keyword 'colour'"));
  EXPECT_THAT(error_of("fix fn all plantcell/fn rebuild"),
              ::testing::HasSubstr("missing value after 'rebuild'"));
  command("group half id 1:10");
  EXPECT_THAT(error_of("fix fn half plantcell/fn"), ::testing::HasSubstr("group all"));
}
