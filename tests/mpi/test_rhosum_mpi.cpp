// compute plantcell/rhosum/atom on a perturbed lattice: the distributed result equals a serial
// reference run on MPI_COMM_SELF, per atom ID, to round-off.
#include "plantcell_test.h"


#include <cmath>
#include <memory>

using namespace PlantCellTest;

namespace {

// atoms are created one by one so that their IDs do not depend on the processor grid
std::string deck()
{
  std::string d = R"(units micro
dimension 2
atom_style sph
boundary p p p
region box block 0 80 0 60 -2.5 2.5 units box
create_box 1 box
mass 1 25.0
neighbor 1.0 bin
comm_modify cutoff 16.0
pair_style zero 13.0
pair_coeff * *
)";
  for (int a = 0; a < 16; a++)
    for (int b = 0; b < 12; b++)
      d += "create_atoms 1 single " + std::to_string(5.0 * a + 0.8 * std::sin(0.37 * b + 0.5 * a)) +
          " " + std::to_string(5.0 * b + 0.6 * std::cos(0.23 * a - 0.3 * b)) + " 0.0 remap yes units box\n";
  d += "compute rs all plantcell/rhosum/atom 6.0 kernel wendland\nrun 0 post no\n";
  return d;
}

}    // namespace

class RhosumMPI : public LammpsTest {};

TEST_F(RhosumMPI, DistributedEqualsSerial)
{
  command(deck());
  const auto distributed = peratom_by_tag("c_rs");
  ASSERT_EQ(distributed.size(), 16u * 12u);

  // serial reference on rank 0 (MPI_COMM_SELF), broadcast to all ranks
  std::vector<double> values;
  if (rank() == 0) {
    std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
    run_commands(one.get(), deck());
    for (const auto &kv : gather_by_tag(one.get(), "c_rs")) {
      values.push_back((double) kv.first);
      values.push_back(kv.second);
    }
  }
  int n = (int) values.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  values.resize(n);
  MPI_Bcast(values.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::map<long, double> serial;
  for (int k = 0; k < n; k += 2) serial[(long) values[k]] = values[k + 1];

  ASSERT_EQ(serial.size(), distributed.size());
  double spread = 0.0;
  for (const auto &kv : serial) {
    EXPECT_NEAR(distributed.at(kv.first), kv.second, 1e-13 * kv.second) << "atom " << kv.first;
    spread = std::max(spread, std::fabs(kv.second - serial.begin()->second));
  }
  // the perturbation makes the densities differ, so the comparison is not trivially constant
  EXPECT_GT(spread, 1e-3);
}
