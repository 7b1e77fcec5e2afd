// fix plantcell/integrate: the undamped turgid single cell keeps its energy (only the Morris
// viscosity dissipates), independently of the time step, where LAMMPS's fix sph (forces with the
// half-step density) gains energy.
#include "plantcell_test.h"
#include "singlecell_deck.h"

#include <cmath>

using namespace PlantCellTest;

class Integrate : public LammpsTest {
 protected:
  // relative change of the total energy over 40 us of the undamped cell
  double energy_change(const std::string &integrator, double dt, int steps)
  {
    std::string deck = singlecell_deck("neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes");
    const std::string line = "fix integrate all plantcell/integrate\n";
    deck.replace(deck.find(line), line.size(), "fix integrate all " + integrator + "\n");
    deck.replace(deck.find("timestep 0.002"), 14, "timestep " + std::to_string(dt));
    command(deck + "thermo_style custom step etotal\nrun 0 post no");
    const double e0 = evaluate("etotal");
    command("run " + std::to_string(steps) + " post no");
    return (evaluate("etotal") - e0) / e0;
  }
};

TEST_F(Integrate, EnergyIsConservedUpToViscousDissipationAtEveryTimeStep)
{
  const double coarse = energy_change("plantcell/integrate", 0.002, 20000);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const double fine = energy_change("plantcell/integrate", 0.001, 40000);
  // dissipated by the viscosity (about 1 % in 40 us), never gained; the same at both time steps
  EXPECT_LT(coarse, 0.0);
  EXPECT_GT(coarse, -0.02);
  EXPECT_NEAR(coarse, fine, 1e-4);

  // LAMMPS's fix sph on the same cell gains energy, more at the larger step (first order)
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const double sph = energy_change("sph", 0.002, 20000);
  EXPECT_GT(sph, 1.0);
}

TEST_F(Integrate, BadInput)
{
  command("units micro\natom_style atomic\nregion box block 0 10 0 10 0 10\ncreate_box 1 box");
  EXPECT_THAT(error_of("fix i all plantcell/integrate"),
              ::testing::HasSubstr("requires atom_style sph"));
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units micro\natom_style sph\nregion box block 0 10 0 10 0 10\ncreate_box 1 box");
  EXPECT_THAT(error_of("fix i all plantcell/integrate extra"),
              ::testing::HasSubstr("plantcell/integrate' (no arguments)"));
}
