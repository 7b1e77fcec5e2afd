// fix plantcell/drying through a capped schedule: the stage rows on this communicator equal
// those of a serial run (MPI_COMM_SELF) to 1e-6, also with the virial correction, with breaking
// lamella links between seven cells, and with per-cell rates on three cells (where every atom's
// mass is the serial one bit for bit).
#include "drying_deck.h"
#include "drying_rows.h"
#include "lamella_deck.h"
#include "plantcell_test.h"

#include "variable.h"

#include <cmath>
#include <memory>

using namespace PlantCellTest;

namespace {
constexpr int NSTAGES = 4;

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

class FixDryingMPI : public LammpsTest {
 protected:
  void expect_rows_equal_serial(const std::string &extra, double tolerance)
  {
    expect_deck_rows_equal_serial(drying_deck(capped_fix(extra)), tolerance);
  }
  // the per-atom masses of the serial run, by atom ID
  std::map<long, double> serial_masses;
  void expect_deck_rows_equal_serial(const std::string &deck, double tolerance)
  {
    command(deck + "run 100000");
    const std::vector<double> distributed = stage_rows(lmp.get());

    std::vector<double> serial(NSTAGES * NCOL);
    if (rank() == 0) {
      std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
      run_commands(one.get(), deck + "run 100000");
      serial = stage_rows(one.get());
      if (one->atom->rmass_flag) serial_masses = gather_by_tag(one.get(), "rmass");
    }
    MPI_Bcast(serial.data(), (int) serial.size(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    for (int s = 0; s < NSTAGES; s++)
      for (int c = 0; c < NCOL; c++) {
        if (c == WALLTIME) continue;
        const double ref = serial[s * NCOL + c];
        EXPECT_NEAR(distributed[s * NCOL + c], ref, tolerance * std::max(1.0, std::fabs(ref)))
            << "stage " << s + 1 << " column " << c + 1;
      }
    // the schedule shrank the cell: the comparison is not one of constants
    EXPECT_LT(serial[3 * NCOL + 2], 0.95);
  }
};

TEST_F(FixDryingMPI, StageRowsEqualSerial)
{
  expect_rows_equal_serial("", 1e-6);
}

// the per-cell virial volume is a sum over the pair list of every rank (half on each rank for
// a pair with a ghost when newton is off), reduced in a rank-dependent order: the factors are
// quantised so that their last-bit differences do not reach the dynamics (unquantised the rows
// differed by up to 6e-6 on 2 and 3 ranks; pairs across a subdomain boundary counted twice or
// missed would move them by ~1e-2)
TEST_F(FixDryingMPI, StageRowsWithTheVirialCorrectionEqualSerial)
{
  expect_deck_rows_equal_serial(drying_deck(capped_fix("virial_correction yes"), "background 50"),
                                1e-6);
}

// seven cells: the neighbor load (the adhesion's virial about each cell's centroid) is a sum over
// the pair list of every rank, each rank adding its own atoms' side of a pair with a ghost
TEST_F(FixDryingMPI, SevenCellRowsWithTheNeighborLoadEqualSerial)
{
  expect_deck_rows_equal_serial(scene_deck("cluster", 300.0, drying_setup()) +
                                    "group fluid type 1\n" + capped_fix("max_steps 200") + "\n",
                                1e-6);
  // the turgid stage of a cluster: the neighbors' adhesion carries part of the wall tension
  EXPECT_GT(std::fabs(evaluate("f_dry[1][" + std::to_string(NEIGHBOR_LOAD + 1) + "]")), 1e-4);
}

// seven cells joined by breakable lamella links: the links live on the ranks of their first
// atoms, break on every rank that holds a copy from the same positions, and are counted once;
// the bulk area, porosity and spreads are computed from the reduced per-cell rows
TEST_F(FixDryingMPI, SevenCellsWithBreakingLamellaEqualSerial)
{
  expect_deck_rows_equal_serial(lamella_deck("cluster", 300.0, drying_setup(), "break 0.45") +
                                    "group fluid type 1\n" + capped_fix("max_steps 300") + "\n",
                                1e-6);
  EXPECT_GT(evaluate("f_dry[4][" + std::to_string(BROKEN + 1) + "]"), 0.0);
}

// per-cell rates: the rates are reduced by min/max over the ranks (exact), so every atom's mass
// is the serial one bit for bit, and the rows agree as without rates
TEST_F(FixDryingMPI, StageRowsAndMassesWithCellRatesEqualSerial)
{
  expect_deck_rows_equal_serial(
      rates_deck(capped_fix("contraction 0.3 stiffening 0.5 cell_rate v_rate")), 1e-6);
  const auto masses = peratom_by_tag("rmass");
  if (rank() == 0) {
    ASSERT_EQ(masses.size(), serial_masses.size());
    for (const auto &kv : serial_masses) EXPECT_EQ(masses.at(kv.first), kv.second) << kv.first;
  }
}
