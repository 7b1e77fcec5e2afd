// fix plantcell/fn across MPI ranks: over all ranks the half list holds every pair within the
// cutoff + skin exactly once (newton on) or once per side of a ghost (newton off), and the
// neighbor statistics equal the serial ones.
#include "plantcell_test.h"

#include "fix_plantcell_fn.h"
#include "neigh_list.h"

#include <cmath>
#include <set>
#include <utility>
#include <vector>

using namespace PlantCellTest;

namespace {

std::string deck(const std::string &newton)
{
  std::string d = "units micro\ndimension 2\natom_style sph\natom_modify map array\n"
                  "newton " + newton + "\nboundary p p p\n"
                  "region box block 0 100 0 80 -2.5 2.5 units box\ncreate_box 1 box\nmass 1 25.0\n";
  for (int a = 0; a < 20; a++)
    for (int b = 0; b < 16; b++)
      d += "create_atoms 1 single " + std::to_string(5.0 * a + 1.1 * std::sin(0.9 * b + 0.5 * a)) +
          " " + std::to_string(5.0 * b + 0.9 * std::cos(0.7 * a - 0.3 * b)) +
          " 0.0 remap yes units box\n";
  d += "pair_style zero 12.0\npair_coeff * *\nneighbor 1.0 bin\n"
       "fix fn all plantcell/fn\nrun 0 post no\n";
  return d;
}

// (tag, tag) pairs of the fix's half list of every rank, with multiplicity
std::multiset<std::pair<long, long>> all_listed_pairs(LAMMPS_NS::LAMMPS *lmp)
{
  auto *fn = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(lmp->modify->fix[lmp->modify->find_fix("fn")]);
  LAMMPS_NS::NeighList *list = fn->neighbor_list();
  std::vector<long> mine;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const long a = lmp->atom->tag[i], b = lmp->atom->tag[list->firstneigh[i][jj] & NEIGHMASK];
      mine.push_back(std::min(a, b));
      mine.push_back(std::max(a, b));
    }
  }
  int n = (int) mine.size(), nprocs;
  MPI_Comm_size(lmp->world, &nprocs);
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, lmp->world);
  int total = 0;
  for (int r = 0; r < nprocs; r++) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<long> all(total);
  MPI_Allgatherv(mine.data(), n, MPI_LONG, all.data(), counts.data(), displs.data(), MPI_LONG,
                 lmp->world);
  std::multiset<std::pair<long, long>> pairs;
  for (int k = 0; k < total; k += 2) pairs.insert({all[k], all[k + 1]});
  return pairs;
}

}    // namespace

class FNMPI : public LammpsTest {};

TEST_F(FNMPI, EveryPairOnceOverAllRanksAndSerialStatistics)
{
  command(deck("on"));
  const auto distributed = all_listed_pairs(lmp.get());
  auto *fn = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(lmp->modify->fix[lmp->modify->find_fix("fn")]);
  std::vector<double> stats;
  for (int k = 2; k < 7; k++) stats.push_back(fn->compute_vector(k));

  // serial reference on every rank (MPI_COMM_SELF)
  std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
  run_commands(one.get(), deck("on"));
  const auto serial = all_listed_pairs(one.get());
  auto *fn1 = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(one->modify->fix[one->modify->find_fix("fn")]);

  EXPECT_EQ(distributed, serial);
  for (const auto &p : std::set<std::pair<long, long>>(serial.begin(), serial.end()))
    EXPECT_EQ(distributed.count(p), 1u) << p.first << "-" << p.second;
  for (int k = 2; k < 7; k++) EXPECT_DOUBLE_EQ(stats[k - 2], fn1->compute_vector(k)) << "element " << k;
  EXPECT_GT(serial.size(), 1000u);
}

TEST_F(FNMPI, NewtonOffListsCrossRankPairsOnBothRanks)
{
  command(deck("off"));
  const auto distributed = all_listed_pairs(lmp.get());
  std::set<std::pair<long, long>> unique(distributed.begin(), distributed.end());
  std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
  run_commands(one.get(), deck("on"));
  const auto serial = all_listed_pairs(one.get());
  const std::set<std::pair<long, long>> serial_unique(serial.begin(), serial.end());
  EXPECT_EQ(unique, serial_unique);
  // a pair with a ghost (another rank's atom, or a periodic image) is listed from both sides
  for (const auto &p : unique) EXPECT_LE(distributed.count(p), 2u);
  EXPECT_GT(distributed.size(), unique.size());
}

// rebuild never, then the left half of the box (rank 0's subdomain on 2 ranks) slides 25 um to
// the left: an atom that sat at x = 49 next to its partner at x = 51 (rank 1) moves to x = 24,
// 26 um from rank 1's subdomain, beyond the ghost cutoff (18 um). The half list holds the
// stored pairs now within cutoff + skin, on 2 ranks as on one (where every partner is an owned
// atom): a partner that left the ghosts is skipped, not an error
TEST_F(FNMPI, PartnersBeyondTheGhostsAreLeftOutAsOnOneRank)
{
  auto sliding = [](const std::string &newton) {
    std::string d = deck(newton);
    d.replace(d.find("fix fn all plantcell/fn\n"), 24, "fix fn all plantcell/fn rebuild never\n");
    return d + "region left block 0 50 INF INF INF INF units box\ngroup left region left\n"
               "displace_atoms left move -25 0 0 units box\nrun 0 post no\n";
  };
  command(sliding("on"));
  const auto distributed = all_listed_pairs(lmp.get());
  std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
  run_commands(one.get(), sliding("on"));
  const auto serial = all_listed_pairs(one.get());
  EXPECT_EQ(distributed, serial);
  auto *fn = dynamic_cast<LAMMPS_NS::FixPlantCellFN *>(lmp->modify->fix[lmp->modify->find_fix("fn")]);
  EXPECT_GT(fn->compute_vector(2), 0.0);    // the slide made pairs the stored ones miss
  EXPECT_EQ(fn->compute_vector(0), 1.0);    // never rebuilt
  EXPECT_GT(serial.size(), 500u);
}
