// fix plantcell/drying on the turgid single cell: mass bookkeeping and density rescaling, wall
// laws, the run ending with the schedule, convergence before the cap, restart continuation, and
// bad input.
#include "drying_deck.h"
#include "plantcell_drying.h"
#include "plantcell_model.h"
#include "drying_rows.h"
#include "plantcell_test.h"

#include "bond.h"
#include "force.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

using namespace PlantCellTest;
using ::testing::AllOf;
using ::testing::HasSubstr;


class FixDrying : public DryingTest {
 protected:
  // the stage rows of a schedule interrupted in stage 3 (after 1000 steps) and continued from a
  // restart file equal those of the uninterrupted run to 1e-6 (pair_extra: pair_style settings)
  void expect_restart_continues(const std::string &extra, const std::string &pair_extra = "",
                                 bool fire = false)
  {
    // relax fire: FIRE instead of the deck's viscous damping (its state is in the restart file)
    auto relax = [fire](std::string input) {
      if (!fire) return input;
      const std::string integrate = "fix integrate all plantcell/integrate\n",
                        damp = "fix damp all viscous 30000.0\n";
      for (size_t at; (at = input.find(integrate)) != std::string::npos;)
        input.replace(at, integrate.size(), "fix integrate all plantcell/integrate relax fire parts cell\n");
      for (size_t at; (at = input.find(damp)) != std::string::npos;) input.erase(at, damp.size());
      return input;
    };
    // the reference run also breaks at step 1000 (a setup re-builds the neighbor lists and
    // re-sorts the atoms, as read_restart does): the clumping fluid of the later stages amplifies
    // the round-off of another summation order beyond 1e-6
    command(relax(drying_deck(capped_fix(extra), pair_extra)));
    command("run 1000\nrun 100000");
    const auto straight = rows(4);

    const std::string file = "fix_drying_test.restart";
    auto first = std::unique_ptr<LAMMPS_NS::LAMMPS>(make_lammps(MPI_COMM_WORLD));
    run_commands(first.get(),
                 relax(drying_deck(capped_fix(extra), pair_extra)) + "run 1000\nwrite_restart " + file);
    first.reset();
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(relax(resumed_deck(file, capped_fix(extra)) + "run 100000"));
    const auto resumed = rows(4);
    for (int s = 0; s < 4; s++)
      for (int c = 0; c < NCOL; c++)
        if (c != WALLTIME)
          EXPECT_NEAR(resumed[s][c], straight[s][c], 1e-6 * std::max(1.0, std::fabs(straight[s][c])))
            << extra << " stage " << s + 1 << " column " << c + 1;
    if (rank() == 0) std::remove(file.c_str());
  }
  // the single cell read back from a restart file, with the deck's fixes and fix_line
  static std::string resumed_deck(const std::string &file, const std::string &fix_line)
  {
    return "read_restart " + file +
        "\nfix integrate all plantcell/integrate\nfix plane all enforce2d\n" + drying_setup() +
        "group fluid type 1\n" + fix_line + "\n";
  }
  // total mass of the fluid (type 1) atoms
  double fluid_mass()
  {
    const LAMMPS_NS::Atom *atom = lmp->atom;
    double local = 0.0, total = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->type[i] == 1) local += atom->rmass_flag ? atom->rmass[i] : atom->mass[1];
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
    return total;
  }
};

TEST_F(FixDrying, MassFollowsTheLawExactlyAndTheRunEndsWithTheSchedule)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell schedule 1.0 0.8 0.4 0.05 "
                      "solids 0.2 contraction 0.3 every 50 ramp 2 max_steps 300"));
  const double m0 = fluid_mass();
  command("run 100000");
  const auto r = rows(4);
  double steps = 0.0;
  for (int s = 0; s < 4; s++) {
    const double law = PlantCell::mass_ratio(r[s][X], 0.2);
    EXPECT_NEAR(r[s][MASS], law, 1e-14) << "stage " << s + 1;
    EXPECT_EQ(r[s][LEAKS], 0.0);
    steps += r[s][STEPS];
  }
  EXPECT_DOUBLE_EQ(r[3][X], 0.05);
  // the fix ended the run after the last stage, long before 100000 steps
  EXPECT_EQ((double) lmp->update->ntimestep, steps);
  EXPECT_LE(steps, 4 * 300);
  EXPECT_NEAR(fluid_mass() / m0, PlantCell::mass_ratio(0.05, 0.2), 1e-14);
  // the wall carries the contraction law of the last stage
  auto wall = dynamic_cast<PlantCell::WallModel *>(lmp->force->bond);
  ASSERT_NE(wall, nullptr);
  EXPECT_NEAR(wall->rest_length_factor(1), PlantCell::rest_length_factor(0.05, 0.3), 1e-15);
  // the cell shrank and its reference stage is itself
  EXPECT_DOUBLE_EQ(r[0][AREA], 1.0);
  EXPECT_LT(r[3][AREA], 0.9);
  // a further run does nothing
  command("run 100");
  EXPECT_NEAR(fluid_mass() / m0, PlantCell::mass_ratio(0.05, 0.2), 1e-14);
}

TEST_F(FixDrying, PerAtomMassesAndDensityFollowTheSummationRatio)
{
  // per-atom masses; one stage x = 0.5 entered at setup in one increment
  std::string deck = drying_deck("");
  deck.replace(deck.find("plantcell/create"), 0, "fix rm all property/atom rmass ghost yes\n");
  command(deck);
  command("run 0 post no");
  const auto m0 = peratom_by_tag("rmass");
  const auto rho0 = peratom_by_tag("rho");
  const auto type = peratom_by_tag("type");
  const auto x = peratom_by_tag("x");
  const auto y = peratom_by_tag("x", 1);
  command("fix dry fluid plantcell/drying cell cell schedule 0.5 ramp 1 solids 0.14 "
          "contraction 0.0\nrun 0 post no");
  const auto m1 = peratom_by_tag("rmass");
  const auto rho1 = peratom_by_tag("rho");
  const double r = PlantCell::mass_ratio(0.5, 0.14);
  int interior = 0, walls = 0;
  for (const auto &kv : m0) {
    const long id = kv.first;
    if (type.at(id) == 1) {
      EXPECT_NEAR(m1.at(id), r * kv.second, 1e-14 * kv.second);
      // far from the wall every neighbor lost the same fraction: rho scales with the mass
      if (std::hypot(x.at(id), y.at(id)) < 0.6 * 81.75) {
        EXPECT_NEAR(rho1.at(id) / rho0.at(id), r, 1e-12) << "atom " << id;
        interior++;
      } else {
        EXPECT_GT(rho1.at(id) / rho0.at(id), r - 1e-12);
      }
    } else {
      EXPECT_DOUBLE_EQ(m1.at(id), kv.second);    // walls are not in the group
      // their density falls with their fluid neighbors, less than theirs (own mass kept)
      EXPECT_GT(rho1.at(id) / rho0.at(id), r);
      EXPECT_LT(rho1.at(id) / rho0.at(id), 1.0);
      walls++;
    }
  }
  EXPECT_GT(interior, 100);
  EXPECT_EQ(walls, 96);
}

TEST_F(FixDrying, AmbientPressureLoadsTheWallRingInwards)
{
  // forces without and with the drying fix at the pair's background P (the ambient pressure
  // outside the wall ring), no virial correction: the difference is the ambient load alone
  const double P = 50.0, T = 100.0;    // kPa, um
  command(drying_deck("", "background 50"));
  command("run 0 post no");
  const auto fx0 = peratom_by_tag("f"), fy0 = peratom_by_tag("f", 1);
  command("fix dry fluid plantcell/drying cell cell schedule 1.0 ramp 1 virial_correction no\n"
          "run 0 post no");
  const auto fx1 = peratom_by_tag("f"), fy1 = peratom_by_tag("f", 1);
  const auto x = peratom_by_tag("x"), y = peratom_by_tag("x", 1), type = peratom_by_tag("type");
  // shoelace area of the wall ring (wall IDs in ring order)
  std::vector<long> ring;
  for (const auto &kv : type)
    if (kv.second == 2) ring.push_back(kv.first);
  double area = 0.0;
  for (size_t k = 0; k < ring.size(); k++) {
    const long a = ring[k], b = ring[(k + 1) % ring.size()];
    area += 0.5 * (x.at(a) * y.at(b) - x.at(b) * y.at(a));
  }
  area = std::fabs(area);
  double sum_x = 0.0, sum_y = 0.0, virial = 0.0, scale = 0.0;
  int nwall = 0;
  for (const auto &kv : fx0) {
    const long id = kv.first;
    const double dfx = fx1.at(id) - kv.second, dfy = fy1.at(id) - fy0.at(id);
    if (type.at(id) == 1) {
      EXPECT_EQ(dfx, 0.0);
      EXPECT_EQ(dfy, 0.0);
      continue;
    }
    nwall++;
    sum_x += dfx;
    sum_y += dfy;
    virial += dfx * x.at(id) + dfy * y.at(id);
    scale = std::max(scale, std::hypot(dfx, dfy));
    // inwards, along the radius of the round cell (centred at the origin)
    const double r = std::hypot(x.at(id), y.at(id));
    EXPECT_LT((dfx * x.at(id) + dfy * y.at(id)) / (r * std::hypot(dfx, dfy)), -0.999);
  }
  EXPECT_EQ(nwall, 96);
  // a closed ring under a uniform pressure: no net force, and the virial of a pressure load on
  // a polygon of area A is sum f.x = -2 P A T exactly
  EXPECT_NEAR(sum_x, 0.0, 1e-10 * scale);
  EXPECT_NEAR(sum_y, 0.0, 1e-10 * scale);
  EXPECT_NEAR(virial / (-2.0 * P * area * T), 1.0, 1e-12);
}

TEST_F(FixDrying, ConvergesBeforeTheCapWithLooseTolerances)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell schedule 1.0 0.9 every 50 "
                      "ramp 1 ke_tol 0.5 area_tol 1e-2 max_steps 5000"));
  command("run 100000");
  const auto r = rows(2);
  for (int s = 0; s < 2; s++) {
    EXPECT_EQ(r[s][CONVERGED], 1.0) << "stage " << s + 1;
    EXPECT_LT(r[s][STEPS], 5000);
  }
}

TEST_F(FixDrying, FluidAreaFollowsMassOverDensityAndTheMarginIsAboutHalfASpacing)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell schedule 1.0 0.6 every 50 "
                      "ramp 2 max_steps 1500"));
  command("run 100000");
  const auto r = rows(2);
  EXPECT_DOUBLE_EQ(r[0][FLUID_AREA], 1.0);
  // the fluid's area sum m/(rho T) over its fresh value: the mass ratio over the density ratio
  // (the mean density: to the density's spread within the cell)
  const double mass_over_density = r[1][MASS] / (r[1][DENSITY] / r[0][DENSITY]);
  EXPECT_NEAR(r[1][FLUID_AREA], mass_over_density, 2e-4);
  EXPECT_LT(r[1][FLUID_AREA], r[1][AREA] - 0.01);    // the margin's share grows as the cell shrinks
  // the fluid-free band inside the wall polygon is about half a fluid spacing (5.47 um) wide,
  // and wider once the wall wrinkles
  EXPECT_GT(r[0][MARGIN], 0.3 * 5.47);
  EXPECT_LT(r[0][MARGIN], 0.8 * 5.47);
  EXPECT_GT(r[1][MARGIN], r[0][MARGIN]);
}

TEST_F(FixDrying, IsotropicThicknessFollowsTheArea)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell schedule 1.0 0.6 every 50 "
                      "ramp 2 max_steps 400 thickness isotropic"));
  command("run 100000");
  const auto r = rows(2);
  EXPECT_DOUBLE_EQ(r[0][THICK], 100.0);
  EXPECT_LT(r[1][THICK], 100.0);
  // T/T0 = (A/A0)^(1/2) with the area of the last check of the stage
  EXPECT_NEAR(r[1][THICK] / 100.0, std::sqrt(r[1][AREA]), 2e-3);
}

// the defaults are the calibrated drying physics: solids 0.48, contraction 0.16, ramp 20, area_tol
// 1e-5, and the virial correction (the scene has wall rings): rows equal the explicit set bit
// for bit; the pair's background is the ambient pressure, so the wall carries the gauge turgor
TEST_F(FixDrying, DefaultsAreTheCalibratedSetAndFollowThePairStyle)
{
  const std::string pair = "kernel wendland background 200";
  const std::string fix = "fix dry fluid plantcell/drying cell cell schedule 1.0 0.8 every 20 "
                          "max_steps 600 ke_tol 1e-300";
  command(drying_deck(fix, pair) + "run 100000");
  const auto by_default = rows(2);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(drying_deck(fix + " solids 0.48 contraction 0.16 ramp 20 area_tol 1e-5 "
                            "virial_correction yes",
                      pair) +
          "run 100000");
  const auto explicit_set = rows(2);
  for (int s = 0; s < 2; s++)
    for (int c = 0; c < NCOL; c++)
      if (c != WALLTIME) EXPECT_EQ(by_default[s][c], explicit_set[s][c]) << s << " " << c;
  EXPECT_NEAR(by_default[1][MASS], PlantCell::mass_ratio(0.8, 0.48), 1e-12);
  // the wall carries the gauge turgor (about 187 kPa), not the absolute 387 kPa
  EXPECT_LT(by_default[0][TURGOR], 250.0);
  EXPECT_LT(std::fabs(by_default[0][CONSIST]), 0.05);
}

TEST_F(FixDrying, RestartContinuesTheScheduleIdentically)
{
  expect_restart_continues("");
}

// the per-cell gradient factors are measured again at the setup of the continued run from the
// restored state, as the uninterrupted run measures them at its check of that step; with the
// background pressure of the drying examples (no tensile clumping to amplify round-off)
TEST_F(FixDrying, RestartWithTheVirialCorrectionContinuesIdentically)
{
  expect_restart_continues("virial_correction yes solids 0.9 contraction 0.02", "background 200");
}

// relax fire parts cell: every part's FIRE state (alpha, downhill count) is in the restart file
TEST_F(FixDrying, RestartWithFireContinuesIdentically)
{
  expect_restart_continues("", "", true);
}

// a stage that spans runs (checkpoints: a run ends every N steps) reports the wall time of all
// of them, also when it goes on from a restart file; stage 1 of the capped deck ends at step
// 400, the first run does 390 of its steps
TEST_F(FixDrying, StageWallTimeCountsEveryRunOfTheStage)
{
  auto timed = [](LAMMPS_NS::LAMMPS *lmp, const std::string &lines) {
    const double start = MPI_Wtime();
    run_commands(lmp, lines);
    return MPI_Wtime() - start;
  };
  command(drying_deck(capped_fix()));
  const double first_run = timed(lmp.get(), "run 390");
  const double second_run = timed(lmp.get(), "run 100000");
  const auto straight = rows(4);
  EXPECT_GT(straight[0][WALLTIME], 0.8 * first_run);    // before: the last 10 steps only
  EXPECT_LT(straight[0][WALLTIME], first_run + second_run);

  const std::string file = "fix_drying_test_walltime.restart";
  auto first = std::unique_ptr<LAMMPS_NS::LAMMPS>(make_lammps(MPI_COMM_WORLD));
  run_commands(first.get(), drying_deck(capped_fix()));
  const double before_restart = timed(first.get(), "run 390\nwrite_restart " + file);
  first.reset();
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(resumed_deck(file, capped_fix()) + "run 100000");
  EXPECT_GT(rows(4)[0][WALLTIME], 0.8 * before_restart);
  if (rank() == 0) std::remove(file.c_str());
}

// a stage whose fluid has paired (two particles of a cell closer than half a spacing) says so:
// the capped deck's stages (cubic kernel, no background pressure) end at 0.92, 0.28, 0.015 and
// 0.011 spacings, so stages 2 to 4 warn and the fresh stage does not
TEST_F(FixDrying, WarnsOfPairedFluidAtTheStageEnd)
{
  const std::string file = "fix_drying_pairing.log";
  command("log " + file + "\n" + drying_deck(capped_fix()) + "run 100000\nlog none");
  const auto r = rows(4);
  std::ifstream in(file);
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int paired = 0;
  for (int s = 0; s < 4; s++) {
    const std::string warning = fmt::format("stage {} (x = {}) ends with two group atoms of one "
                                            "cell {:.3f} spacings apart: the fluid has paired",
                                            s + 1, r[s][X], r[s][DMIN]);
    EXPECT_EQ(log.find(warning) != std::string::npos, r[s][DMIN] < 0.5) << warning;
    paired += r[s][DMIN] < 0.5;
  }
  EXPECT_EQ(paired, 3);
  if (rank() == 0) std::remove(file.c_str());
}

TEST_F(FixDrying, RestartRefusesAnotherSchedule)
{
  const std::string file = "fix_drying_test2.restart";
  command(drying_deck(capped_fix()) + "run 100\nwrite_restart " + file);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const std::string msg = error_of(
      "read_restart " + file + "\nfix integrate all plantcell/integrate\n" + drying_setup() +
      "group fluid type 1\nfix dry fluid plantcell/drying cell cell schedule 1.0 0.5\n");
  EXPECT_THAT(msg, HasSubstr("continues the schedule x = 1 0.8 0.5 0.2, not x = 1 0.5"));
  if (rank() == 0) std::remove(file.c_str());
}

TEST_F(FixDrying, BadInput)
{
  command(singlecell_deck(drying_setup()) + "group fluid type 1\ngroup half id 1:400\n");
  auto fix = [](const std::string &args) {
    return "fix dry fluid plantcell/drying " + args + "\n";
  };
  EXPECT_THAT(error_of(fix("")), HasSubstr("expected 'fix ID group plantcell/drying cell"));
  EXPECT_THAT(error_of(fix("cell cell schedule 1.0 0.8 0.9")),
              HasSubstr("schedule entry 3 (x = 0.9) must lie in (0, 1]"));
  EXPECT_THAT(error_of(fix("cell cell schedule 1.2 0.8")), HasSubstr("schedule entry 1 (x = 1.2)"));
  EXPECT_THAT(error_of(fix("cell cell schedule 1.0 0.0")), HasSubstr("schedule entry 2 (x = 0)"));
  EXPECT_THAT(error_of(fix("cell cell schedule every 10")),
              HasSubstr("schedule needs at least one moisture"));
  EXPECT_THAT(error_of(fix("cell cell solids 1.0")), HasSubstr("solids fraction 1 must be in [0, 1)"));
  EXPECT_THAT(error_of(fix("cell cell thickness cubic")),
              HasSubstr("thickness law 'cubic' must be plane or isotropic"));
  EXPECT_THAT(error_of(fix("cell cell contraction 1.5")), HasSubstr("wall contraction 1.5"));
  EXPECT_THAT(error_of(fix("cell cell stiffening -1")), HasSubstr("wall stiffening -1 must be >= 0"));
  EXPECT_THAT(error_of(fix("cell cell every 0")), HasSubstr("every 0 must be > 0"));
  EXPECT_THAT(error_of(fix("cell cell ke_tol 2")), HasSubstr("ke_tol 2 must be in (0, 1] (1: no kinetic-energy test)"));
  EXPECT_THAT(error_of(fix("cell cell every 100 ramp 10 max_steps 1000")),
              HasSubstr("max_steps 1000 leaves no relaxation after the ramp of 10 increments"));
  // the kernel and the ambient pressure belong to pair_style plantcell/sph
  EXPECT_THAT(error_of(fix("cell cell kernel cubic")), HasSubstr("unknown keyword 'kernel'"));
  EXPECT_THAT(error_of(fix("cell cell ambient 5")), HasSubstr("unknown keyword 'ambient'"));
  EXPECT_THAT(error_of(fix("cell cell virial_correction maybe")),
              HasSubstr("virial_correction 'maybe' must be yes or no"));
  EXPECT_THAT(error_of(fix("cell cell stage_pause 1")),
              HasSubstr("Fix plantcell/drying: stage_pause '1' must be yes or no"));
  EXPECT_THAT(error_of(fix("cell cell stage_pause")), HasSubstr("missing value of stage_pause"));
  EXPECT_THAT(error_of(fix("cell cell colour red")), HasSubstr("unknown keyword 'colour'"));
  EXPECT_THAT(error_of(fix("cell nope") + "run 0"), HasSubstr("compute nope does not exist"));
  EXPECT_THAT(error_of("compute ke all ke\n" + fix("cell ke") + "run 0"),
              HasSubstr("compute ke is style ke, not plantcell/cell"));
  EXPECT_THAT(error_of("fix dry half plantcell/drying cell cell\nrun 0"),
              AllOf(HasSubstr("atom type 1 has"), HasSubstr("atoms outside group half")));
}

// a run after the schedule has ended: its setup forces carry the ambient load (the pair's
// background pressure on every wall ring) as every step's forces do; before, the setup skipped it
// and the first half kick of the run pushed every wall particle by the load of one wall spacing
TEST_F(FixDrying, ARunAfterTheScheduleKeepsTheAmbientLoadAtItsSetup)
{
  command(drying_deck(capped_fix("max_steps 200"), "background 200") + "run 100000");
  EXPECT_EQ(evaluate("f_dry"), 0.0);    // the schedule is done
  // the wall's radial force sum r.F (the cell is centred at the origin), which the ambient load
  // (200 kPa on the ring's outside) lowers by about 6.7e8 nN um
  command("group wall type 2\nvariable radial atom x*fx+y*fy\n"
          "compute radial wall reduce sum v_radial\nthermo_style custom step c_radial\nrun 1 post no");
  const double moving = evaluate("c_radial");
  command("run 0 post no");
  const double setup = evaluate("c_radial");
  // measured: 9.70e7 at the setup and 9.79e7 a step before; without the load at the setup 7.67e8
  EXPECT_NEAR(setup, moving, 0.05 * std::fabs(moving) + 1e7);
}
