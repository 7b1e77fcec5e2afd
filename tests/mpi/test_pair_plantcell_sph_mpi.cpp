// pair_style plantcell/sph on two adhering cells (every term active): 100 steps on the world
// communicator equal a serial reference on MPI_COMM_SELF, per atom ID, to 1e-10 relative, with
// newton on and off, with the cells on different ranks and with each cell cut by the ranks.
#include "plantcell_test.h"
#include "sph_test_cells.h"

#include <cmath>
#include <memory>

using namespace PlantCellTest;

namespace {

struct LammpsTestAccess : LammpsTest {
  static LAMMPS_NS::LAMMPS *make(MPI_Comm comm) { return make_lammps(comm); }
  void TestBody() override {}
};

const char *DATA = "pair_sph_mpi_cells.data";

// grid "* 1 1" puts the cells on different ranks (adhesion across ranks), "1 * 1" cuts each cell
// (SPH, boundary and wall bonds across ranks)
std::string deck(const std::string &newton, const std::string &grid)
{
  TestCells cells;
  return "newton " + newton + "\nprocessors " + grid + "\n" + test_cells_deck(DATA, cells) +
      "run 100 post no\n";
}

// (tag, x, y, vx, rho) of every atom, serial run on rank 0, broadcast to all ranks
std::map<long, std::vector<double>> serial_reference(const std::string &input)
{
  std::vector<double> flat;
  if (rank() == 0) {
    std::unique_ptr<LAMMPS_NS::LAMMPS> one(LammpsTestAccess::make(MPI_COMM_SELF));
    run_commands(one.get(), input);
    const auto x = gather_by_tag(one.get(), "x", 0), y = gather_by_tag(one.get(), "x", 1);
    const auto vx = gather_by_tag(one.get(), "v", 0), rho = gather_by_tag(one.get(), "rho");
    for (const auto &kv : x) flat.insert(flat.end(), {(double) kv.first, kv.second, y.at(kv.first), vx.at(kv.first), rho.at(kv.first)});
  }
  int n = (int) flat.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  flat.resize(n);
  MPI_Bcast(flat.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::map<long, std::vector<double>> result;
  for (int k = 0; k < n; k += 5) result[(long) flat[k]] = {flat[k + 1], flat[k + 2], flat[k + 3], flat[k + 4]};
  return result;
}

}    // namespace

class PairSPHMPI : public LammpsTest {
 public:
  void SetUp() override
  {
    if (rank() == 0) TestCells().write(DATA);
    MPI_Barrier(MPI_COMM_WORLD);
    LammpsTest::SetUp();
  }
};

TEST_F(PairSPHMPI, DistributedEqualsSerialOver100Steps)
{
  for (const std::string newton : {"on", "off"})
  for (const std::string grid : {"* 1 1", "1 * 1"}) {
    SCOPED_TRACE("newton " + newton + ", processors " + grid);
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(deck(newton, grid));
    const auto x = peratom_by_tag("x", 0), y = peratom_by_tag("x", 1);
    const auto vx = peratom_by_tag("v", 0), rho = peratom_by_tag("rho");
    const auto serial = serial_reference(deck(newton, grid));
    ASSERT_EQ(serial.size(), x.size());
    double vmax = 0.0;
    for (const auto &kv : serial) vmax = std::max(vmax, std::fabs(kv.second[2]));
    for (const auto &kv : serial) {
      const long tag = kv.first;
      EXPECT_NEAR(x.at(tag), kv.second[0], 1e-10 * std::fabs(kv.second[0]) + 1e-12) << "atom " << tag;
      EXPECT_NEAR(y.at(tag), kv.second[1], 1e-10 * std::fabs(kv.second[1]) + 1e-12) << "atom " << tag;
      EXPECT_NEAR(vx.at(tag), kv.second[2], 1e-10 * vmax) << "atom " << tag;
      EXPECT_NEAR(rho.at(tag), kv.second[3], 1e-10 * kv.second[3]) << "atom " << tag;
    }
    EXPECT_GT(vmax, 0.01);    // the run really evolved
  }
}
