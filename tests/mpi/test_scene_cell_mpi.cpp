// plantcell/create and compute plantcell/cell on any processor grid: atom IDs and positions, and
// every per-cell metric, equal a serial reference run on MPI_COMM_SELF (to 1e-12 relative).
#include "plantcell_test.h"

#include "compute.h"
#include "plantcell_columns.h"

#include <cmath>
#include <memory>

using namespace PlantCellTest;
using C = PlantCell::CellCol;

namespace {

// a periodic 4 x 4 tissue with size jitter plus a deformation that wrinkles every ring, and a
// leaked fluid particle; `grid` sets the processor grid
std::string deck(const std::string &grid)
{
  const double pitch = 200.0, lx = 4 * pitch, ly = 4 * pitch * std::sqrt(3.0) / 2.0;
  return "units micro\ndimension 2\natom_style hybrid angle sph\nboundary p p p\n" + grid +
      "region box block 0 " + std::to_string(lx) + " 0 " + std::to_string(ly) +
      " -0.5 0.5 units box\ncreate_box 2 box bond/types 1 angle/types 1\n"
      "fix m all property/atom rmass\n"
      "plantcell/create tissue 4 4 periodic yes pitch 200.0 jitter 0.1 17\n"
      "pair_style zero 20.0\npair_coeff * *\nbond_style harmonic\nbond_coeff 1 1000.0 5.0\n"
      "angle_style zero\nangle_coeff *\n"
      "variable dx atom 1.5*sin(0.37*id)\nvariable dy atom 1.5*cos(0.23*id)\n"
      "displace_atoms all move v_dx v_dy 0.0 units box\n"
      "set atom 100 x 1.0 y 1.0\n"
      "compute c all plantcell/cell h 6.5\nrun 0 post no\n";
}

std::vector<double> table(LAMMPS_NS::LAMMPS *lmp)
{
  auto c = lmp->modify->compute[lmp->modify->find_compute("c")];
  c->compute_array();
  c->compute_vector();
  std::vector<double> t;
  for (int r = 0; r < c->size_array_rows; r++)
    for (int k = 0; k < c->size_array_cols; k++) t.push_back(c->array[r][k]);
  for (int k = 0; k < c->size_vector; k++) t.push_back(c->vector[k]);
  return t;
}

}    // namespace

class SceneCellMPI : public LammpsTest {};

TEST_F(SceneCellMPI, DistributedEqualsSerial)
{
  // serial reference on rank 0, broadcast
  std::vector<double> serial, serial_x;
  if (rank() == 0) {
    std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
    run_commands(one.get(), deck(""));
    serial = table(one.get());
    for (const auto &kv : gather_by_tag(one.get(), "x")) serial_x.push_back(kv.second);
  }
  for (auto *v : {&serial, &serial_x}) {
    int n = (int) v->size();
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    v->resize(n);
    MPI_Bcast(v->data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  }
  ASSERT_EQ(serial.size(), 16u * C::COUNT + C::COUNT);

  for (const std::string grid : {"", "processors 1 * 1\n", "processors * 1 1\n"}) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(deck(grid));
    ASSERT_EQ(lmp->atom->natoms, 16 * 752);
    // same atom IDs at the same places
    const auto x = peratom_by_tag("x");
    ASSERT_EQ(x.size(), serial_x.size());
    size_t k = 0;
    for (const auto &kv : x) EXPECT_NEAR(kv.second, serial_x[k++], 1e-12 * 1000.0) << kv.first;
    const auto t = table(lmp.get());
    ASSERT_EQ(t.size(), serial.size());
    for (size_t m = 0; m < t.size(); m++)
      EXPECT_NEAR(t[m], serial[m], 1e-12 * std::max(1.0, std::fabs(serial[m])))
          << grid << " row " << m / C::COUNT << " column " << m % C::COUNT;
  }
  // the comparison is not trivial: cells differ, the rings are wrinkled, one leak
  double amin = 1e300, amax = 0.0;
  for (int r = 0; r < 16; r++) {
    amin = std::min(amin, serial[r * C::COUNT + C::AREA]);
    amax = std::max(amax, serial[r * C::COUNT + C::AREA]);
    EXPECT_GT(serial[r * C::COUNT + C::ELONGATION], 1.0 + 1e-6);
  }
  EXPECT_GT(amax / amin, 1.1);
  EXPECT_EQ(serial[16 * C::COUNT + C::LEAKS], 1.0);
}
