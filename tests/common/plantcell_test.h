// USER-PLANTCELL test support: a LAMMPS instance driven through the library interface.
#ifndef PLANTCELL_TEST_H
#define PLANTCELL_TEST_H

#include "atom.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mpi.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace PlantCellTest {

// Ranks of the test's communicator, for checks that must hold on every rank.
int rank();
int nranks();

// run one or more input lines (separated by newlines) in any LAMMPS instance
void run_commands(LAMMPS_NS::LAMMPS *lmp, const std::string &lines);
// a per-atom quantity (c_ID, f_ID, x, v, f, rho, drho, mol, type) by atom ID, gathered over the
// instance's communicator: result[tag]
std::map<long, double> gather_by_tag(LAMMPS_NS::LAMMPS *lmp, const std::string &name,
                                     int column = 0);

// A fresh LAMMPS instance per test; output goes nowhere unless PLANTCELL_TEST_VERBOSE is set.
class LammpsTest : public ::testing::Test {
 protected:
  std::unique_ptr<LAMMPS_NS::LAMMPS> lmp;

  void SetUp() override;
  // a LAMMPS instance on any communicator (e.g. MPI_COMM_SELF for a serial reference)
  static LAMMPS_NS::LAMMPS *make_lammps(MPI_Comm comm);
  void TearDown() override;

  // run one or more input lines (separated by newlines)
  void command(const std::string &lines);
  // a per-atom vector (compute c_ID or fix f_ID, or an atom property such as x, rho) by atom ID,
  // gathered over all ranks: result[tag]
  std::map<long, double> peratom_by_tag(const std::string &name, int column = 0);
  // a global scalar/vector element of a compute, fix or equal-style variable via the variable parser
  double evaluate(const std::string &expression);
  // -dE/dx of the potential energy pe by a central difference: atom `tag`'s coordinate `dim`
  // (0 x, 1 y, 2 z) moved by +-h from `position`, then restored
  double energy_force(long tag, int dim, double position, double h);
  // the message of the LAMMPS error that `lines` raises; "" if none
  std::string error_of(const std::string &lines);
};

}    // namespace PlantCellTest

#endif
