// fix plantcell/drying through a capped schedule: the stage rows on this communicator equal
// those of a serial run (MPI_COMM_SELF) to 1e-6.
#include "drying_deck.h"
#include "plantcell_test.h"

#include "variable.h"

#include <cmath>
#include <memory>

using namespace PlantCellTest;

namespace {
constexpr int NCOL = 19, NSTAGES = 4, WALLTIME = 18;    // FixPlantCellDrying columns

std::vector<double> stage_rows(LAMMPS_NS::LAMMPS *lmp)
{
  std::vector<double> r;
  for (int s = 1; s <= NSTAGES; s++)
    for (int c = 1; c <= NCOL; c++)
      r.push_back(lmp->input->variable->compute_equal("f_dry[" + std::to_string(s) + "][" +
                                                      std::to_string(c) + "]"));
  return r;
}
}    // namespace

class FixDryingMPI : public LammpsTest {};

TEST_F(FixDryingMPI, StageRowsEqualSerial)
{
  command(drying_deck(capped_fix()) + "run 100000");
  const std::vector<double> distributed = stage_rows(lmp.get());

  std::vector<double> serial(NSTAGES * NCOL);
  if (rank() == 0) {
    std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
    run_commands(one.get(), drying_deck(capped_fix()) + "run 100000");
    serial = stage_rows(one.get());
  }
  MPI_Bcast(serial.data(), (int) serial.size(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  for (int s = 0; s < NSTAGES; s++)
    for (int c = 0; c < WALLTIME; c++) {
      const double ref = serial[s * NCOL + c];
      EXPECT_NEAR(distributed[s * NCOL + c], ref, 1e-6 * std::max(1.0, std::fabs(ref)))
          << "stage " << s + 1 << " column " << c + 1;
    }
  // the schedule shrank the cell: the comparison is not one of constants
  EXPECT_LT(serial[3 * NCOL + 2], 0.95);
}
