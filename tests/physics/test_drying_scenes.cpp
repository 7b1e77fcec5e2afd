// The drying examples (examples/drying/in.drying_sevencell, in.drying_unitcell) through two short
// stages (1.0, 0.8; 2 increments, 800- and 2000-step caps): the scenes build and run with their calibrated
// laws, the fluid mass follows the law exactly, nothing leaks or clumps, the cells shrink. And
// the unit cell's turgid stage with the mirrored and the own wall pressure; the seven cells'
// turgid wall balance with the middle-lamella adhesion. And
// examples/common/in.consistent_density with the Wendland kernel: the fluid starts with a density
// proportional to the Wendland summation density (the pair style's kernel, which owns it: a
// summation with another kernel is refused).
#include "drying_rows.h"
#include "plantcell_drying.h"
#include "plantcell_test.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

using namespace PlantCellTest;

namespace {
const std::string source = PLANTCELL_SOURCE_DIR;

// the drying example of a scene, with more fix plantcell/drying keywords (`drying`) and with
// each (text, replacement) edit made to it (written to the test's folder and included)
std::string example(const std::string &scene, const std::string &drying,
                    const std::vector<std::pair<std::string, std::string>> &edits = {})
{
  std::ifstream in(source + "/examples/drying/in.drying_" + scene);
  std::stringstream text;
  text << in.rdbuf();
  std::string input = text.str();
  for (const auto &e : edits) {
    const size_t at = input.find(e.first);
    EXPECT_NE(at, std::string::npos) << e.first;
    if (at != std::string::npos) input.replace(at, e.first.size(), e.second);
  }
  const std::string file = "in.drying_" + scene + ".edited";
  if (rank() == 0) std::ofstream(file) << input;
  MPI_Barrier(MPI_COMM_WORLD);
  return "variable potentials index " + source + "/potentials\n"
         "variable common index " + source + "/examples/common\n"
         "variable drying index \"" + drying + "\"\ninclude " + file + "\n";
}

// two short stages (1.0, 0.8; 2 increments, capped at max_steps)
std::string short_schedule(const std::string &scene, int max_steps)
{
  return example(scene, "schedule 1.0 0.8 ramp 2 max_steps " + std::to_string(max_steps));
}
}    // namespace

class DryingScenes : public LammpsTest {
 protected:
  // stage 1-based, column a DryingColumn
  double row(int stage, int column)
  {
    return evaluate("f_dry[" + std::to_string(stage) + "][" + std::to_string(column + 1) + "]");
  }
  void expect_sound_stage(double solids, double dmin_floor)
  {
    EXPECT_EQ(row(2, X), 0.8);
    EXPECT_NEAR(row(2, MASS), PlantCell::mass_ratio(0.8, solids), 1e-12);
    EXPECT_EQ(row(1, LEAKS), 0.0);
    EXPECT_EQ(row(2, LEAKS), 0.0);
    EXPECT_GT(row(2, DMIN), dmin_floor);    // no tensile clumping
    // the cells shrink, by about the mass (incompressible fluid, plane strain)
    EXPECT_LT(row(2, AREA), 0.97);
    EXPECT_GT(row(2, AREA), PlantCell::mass_ratio(0.8, solids) - 0.02);
    EXPECT_NEAR(row(2, DIAM), std::sqrt(row(2, AREA)), 1e-6);    // equivalent diameter
  }
};

TEST_F(DryingScenes, SevenCellsDryWithTheirCalibratedLaws)
{
  command(short_schedule("sevencell", 800));
  EXPECT_EQ(evaluate("count(all)"), 5264.0);
  expect_sound_stage(0.48, 0.3);    // the fix's default laws    // measured 0.54 (1 and 2 ranks)
}

TEST_F(DryingScenes, UnitCellDriesWithFixedNeighborhoods)
{
  command(short_schedule("unitcell", 2000));
  EXPECT_EQ(evaluate("count(all)"), 1980.0);
  EXPECT_NE(lmp->modify->find_fix("fn"), -1);    // FN-SPH neighbor mode by default
  // the heavier unit-cell particles are less damped: 2000 steps after a 2-increment ramp the
  // fluid still oscillates (dmin 0.25 there; 0.71 or more at the ends of the example's stages)
  expect_sound_stage(0.48, 0.1);    // the seven cells' laws
}

// the turgid stage of the unit cell (relaxed to equilibrium by FIRE): the wall particles' own
// (continuity) density settles above the fluid's next to them, so with wall_pressure own the wall
// carries more than P r T; mirrored, it carries the turgor
TEST_F(DryingScenes, UnitCellWallCarriesTheTurgorWithTheMirroredWallPressure)
{
  command(example("unitcell", "schedule 1.0"));    // mirror: the pair style's default
  // kPa: the converged turgid state (192.1 at the example's force_tol 3e-4, 192.8 at 3e-3, from
  // the built-in 225 kPa, which the unit-cell calibration fitted; the seven cells reach 188.6)
  EXPECT_NEAR(row(1, TURGOR), 192.8, 1.0);
  EXPECT_LT(std::fabs(row(1, CONSIST)), 0.01);    // 0.21 % measured
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(example("unitcell", "schedule 1.0",
                  {{"background ${p_background}", "background ${p_background} wall_pressure own"}}));
  EXPECT_GT(row(1, CONSIST), 0.03);    // 5.2 % measured (at 195 kPa)
}

// the turgid stage of the seven cells, relaxed to equilibrium: the wall balance of a cell in a
// cluster is consistency = neighbor load (the adhesion's virial about the cell's centroid over
// its perimeter), and at the equilibrium of a free cluster the adhesion carries almost no load
// (+0.02 % measured; the capped viscous stage of 16 us, still contracting, showed +2.1 %);
// the lamella links are at their created length in the turgid state (+0.011 % with them);
// without adhesion and links the load is exactly 0
TEST_F(DryingScenes, SevenCellsWallBalanceIncludesTheNeighborLoad)
{
  command(example("sevencell", "schedule 1.0"));
  EXPECT_EQ(row(1, CONVERGED), 1.0);
  EXPECT_LT(std::fabs(row(1, NEIGHBOR_LOAD)), 0.005);
  EXPECT_LT(std::fabs(row(1, CONSIST) - row(1, NEIGHBOR_LOAD)), 0.005);    // 0.24 % measured
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  // the adhesion law off (D = 0), no lamella links
  command(example("sevencell", "schedule 1.0",
                  {{"protoplasm wall    # type 1 fluid, type 2 wall",
                    "protoplasm wall\npair_coeff 2 2 adhesion 0.0 5.4 8.0 4 2"},
                   {"turgor ${turgor} lamella 2", "turgor ${turgor}"}}));
  EXPECT_EQ(row(1, NEIGHBOR_LOAD), 0.0);
  EXPECT_LT(std::fabs(row(1, CONSIST)), 0.005);
}

TEST_F(DryingScenes, ConsistentDensityUsesThePairKernel)
{
  command("units micro\ndimension 2\natom_style hybrid angle sph\nboundary p p p\n"
          "region box block -120 120 -120 120 -0.5 0.5 units box\n"
          "create_box 2 box bond/types 1 angle/types 1\n"
          "variable fluid_type equal 1\nvariable h equal 6.563\nvariable T equal 100.0\n"
          "variable rho_t equal 1.01\n"
          "pair_style plantcell/sph h ${h} kernel wendland thickness ${T}\n"
          "pair_coeff * * file " + source + "/potentials/apple.plantcell protoplasm wall\n"
          "plantcell/create single density ${rho_t}\n"
          "bond_style zero\nbond_coeff *\nangle_style zero\nangle_coeff *\n"
          "special_bonds lj/coul 0.0 0.0 0.0\nneighbor 1.0 bin\ntimestep 0.002\n"
          "include " + source + "/examples/common/in.consistent_density\n"
          "compute wend all plantcell/rhosum/atom\n"
          "run 0 post no");
  const auto rho = peratom_by_tag("rho");
  const auto wend = peratom_by_tag("c_wend");
  // fluid atoms are IDs 97-752: rho / S_wendland is one constant (the particles' summation
  // densities themselves vary by ~3 %)
  const double ratio = rho.at(97) / wend.at(97);
  double spread_wend = 0.0, spread_sum = 0.0;
  for (long id = 97; id <= 752; id++) {
    spread_wend = std::fmax(spread_wend, std::fabs(rho.at(id) / wend.at(id) / ratio - 1.0));
    spread_sum = std::fmax(spread_sum, std::fabs(wend.at(id) / wend.at(97) - 1.0));
  }
  EXPECT_LT(spread_wend, 1e-12);
  EXPECT_GT(spread_sum, 1e-3);
  command("compute cubic all plantcell/rhosum/atom kernel cubic");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::HasSubstr("kernel cubic differs from the kernel wendland of pair_style "
                                   "plantcell/sph"));
  double mean = 0.0;
  for (long id = 97; id <= 752; id++) mean += rho.at(id);
  EXPECT_NEAR(mean / 656, 1.01, 1e-12);
}
