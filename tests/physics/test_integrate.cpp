// fix plantcell/integrate: the undamped turgid single cell keeps its energy (only the Morris
// viscosity dissipates), independently of the time step, where LAMMPS's fix sph (forces with the
// half-step density) gains energy; also for a stiff fluid (bulk modulus x100) up to the printed
// acoustic limit, where scheme predictor (one pair pass per step) gains energy.
#include "plantcell_test.h"
#include "singlecell_deck.h"

#include <cmath>
#include <cstdio>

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

  // scheme predictor (one pair pass per step) on this cell: the same viscous loss
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const double predictor = energy_change("plantcell/integrate scheme predictor", 0.002, 20000);
  EXPECT_NEAR(predictor, coarse, 1e-4);

  // LAMMPS's fix sph on the same cell gains energy, more at the larger step (first order)
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const double sph = energy_change("sph", 0.002, 20000);
  EXPECT_GT(sph, 1.0);
}

// the single cell with the bulk modulus x100 (K = 1.9e6 kPa, c = 1378 m/s: the acoustic limit
// 0.25 h/c = 0.00119 us binds), no damping; relative change of the total energy over `time`
// at `fraction` of the acoustic limit
class StiffIntegrate : public LammpsTest {
 protected:
  double energy_change(double fraction, double viscosity, double time,
                       const std::string &scheme = "midpoint")
  {
    const double K = 1.9e6, h = 6.563;                          // kPa, um
    // a whole number of steps of about fraction x 0.25 h/c (rho0 = 1 pg/um^3) in `time`
    const long steps = std::lround(time / (fraction * 0.25 * h / std::sqrt(K)));
    char dt[32], rho[32];
    std::snprintf(dt, sizeof(dt), "%.17g", time / steps);    // us
    std::snprintf(rho, sizeof(rho), "%.17g", 1.0 + 187.0 / K);    // pg/um^3
    const std::string mu = std::to_string(viscosity);
    std::string deck = singlecell_deck("neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes");
    deck.replace(deck.find("timestep 0.002"), 14, std::string("timestep ") + dt);
    const std::string line = "fix integrate all plantcell/integrate\n";
    deck.replace(deck.find(line), line.size(), line.substr(0, line.size() - 1) + " scheme " +
                 scheme + "\n");
    // the masses follow the turgid density of this fluid
    deck.replace(deck.find("density 1.00984"), 15, std::string("density ") + rho);
    command(deck + "pair_coeff 1 1 fluid 1.0 1.9e6 viscosity " + mu + "\npair_coeff 2 2 wall 1.0 " +
            "1.9e6\npair_coeff 1 2 viscosity " + mu +
            "\nthermo_style custom step etotal\nrun 0 post no");
    const double e0 = evaluate("etotal");
    const std::string msg = error_of("run " + std::to_string(steps) + " post no");
    EXPECT_EQ(msg, "") << "at " << fraction << " x the acoustic limit";
    return msg.empty() ? (evaluate("etotal") - e0) / e0 : HUGE_VAL;
  }
};

TEST_F(StiffIntegrate, InviscidEnergyErrorIsBoundedAndSecondOrder)
{
  // measured over 10 us: -8.1e-8 at 0.95 x, -2.2e-8 at 0.475 x (time-reversible: no drift); the
  // earlier predictor-corrector version of the fix: x1223 at 0.95 x, +2.0e-4 at 0.475 x
  const double coarse = energy_change(0.95, 0.0, 10.0);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const double fine = energy_change(0.475, 0.0, 10.0);
  EXPECT_LT(std::fabs(coarse), 1e-6);
  // second order: halving dt divides the error by 4 (a first-order error would halve it)
  EXPECT_LT(std::fabs(fine), 0.35 * std::fabs(coarse));
  // scheme predictor anti-damps the acoustic modes of this fluid: it gains energy (measured
  // +2.0e-4 in 10 us at 0.475 x): the reason midpoint is the default
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  EXPECT_GT(energy_change(0.475, 0.0, 10.0, "predictor"), 1e-5);
}

TEST_F(StiffIntegrate, ViscousLossIsIndependentOfTheTimeStep)
{
  // measured over 10 us: -2.34513e-3 at 0.95 x, -2.34504e-3 at 0.5 x; the earlier
  // predictor-corrector version of the fix: x757 at 0.95 x, -2.136e-3 at 0.5 x
  const double coarse = energy_change(0.95, 1.0, 10.0);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const double fine = energy_change(0.5, 1.0, 10.0);
  EXPECT_LT(coarse, 0.0);
  EXPECT_NEAR(coarse, fine, 1e-6);
}

TEST_F(Integrate, BadInput)
{
  command("units micro\natom_style atomic\nregion box block 0 10 0 10 0 10\ncreate_box 1 box");
  EXPECT_THAT(error_of("fix i all plantcell/integrate"),
              ::testing::HasSubstr("requires atom_style sph"));
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units micro\natom_style sph\nregion box block 0 10 0 10 0 10\ncreate_box 1 box");
  EXPECT_THAT(error_of("fix i all plantcell/integrate extra"),
              ::testing::HasSubstr("unknown keyword 'extra'"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate relax"),
              ::testing::HasSubstr("keyword relax needs a value"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate density midpoint"),
              ::testing::HasSubstr("unknown keyword 'density' (scheme, relax, alpha, delay, "
                                   "parts, wall_inertia)"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate relax quench"),
              ::testing::HasSubstr("relax 'quench' must be none or fire"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate relax fire alpha 1.5"),
              ::testing::HasSubstr("alpha 1.5 must be in (0, 1)"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate relax fire delay -1"),
              ::testing::HasSubstr("delay -1 must be >= 0"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate alpha 0.2"),
              ::testing::HasSubstr("alpha, delay and parts are options of relax fire"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate relax fire parts molecule"),
              ::testing::HasSubstr("parts 'molecule' must be all, role or cell"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate relax fire parts cell"),
              ::testing::HasSubstr("parts cell needs molecule IDs (the cells)"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate wall_inertia 0.5"),
              ::testing::HasSubstr("wall_inertia 0.5 must be in [1, 1e4]"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate wall_inertia 1e300"),
              ::testing::HasSubstr("wall_inertia 1e300 must be in [1, 1e4]"));
  EXPECT_THAT(error_of("fix i all plantcell/integrate scheme euler"),
              ::testing::HasSubstr("scheme 'euler' must be midpoint or predictor"));
  command("mass 1 1.0\ncreate_atoms 1 single 5 5 5\npair_style zero 1.0\npair_coeff * *\n"
          "fix i all plantcell/integrate");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::HasSubstr("requires pair_style plantcell/sph"));
  command("unfix i\nfix i all plantcell/integrate scheme predictor wall_inertia 4");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::HasSubstr("wall_inertia needs pair_style plantcell/sph"));
  command("unfix i\nfix i all plantcell/integrate scheme predictor relax fire parts role");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::HasSubstr("parts role and cell need pair_style plantcell/sph"));
}
