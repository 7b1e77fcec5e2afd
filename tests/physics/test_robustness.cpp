// Robustness of the package on the turgid single cell: the blow-up guard of pair plantcell/sph
// stops a run whose density, speed or force leaves its bounds (provoked: a time step above the
// limit with dt_check no, a kicked atom, a compressed atom, NaN), naming step, atom, cell and
// quantity; bad input that the per-style tests do not cover (guard keywords, atom styles,
// dimension 3, prerequisite styles, a data file whose wall ring is broken).
#include "singlecell_deck.h"
#include "plantcell_test.h"

#include "atom.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

using namespace PlantCellTest;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

namespace {
const std::string NEIGHBOR = "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes";

// a per-atom value set through the library interface on the owning rank (NaN cannot be set
// through the input)
void set_local(LAMMPS_NS::LAMMPS *lmp, long tag, const std::string &what, double value)
{
  const int i = lmp->atom->map(tag);
  if (i < 0 || i >= lmp->atom->nlocal) return;
  if (what == "rho")
    lmp->atom->rho[i] = value;
  else
    lmp->atom->v[i][0] = value;
}
}    // namespace

class Robustness : public LammpsTest {};

TEST_F(Robustness, GuardStopsARunAboveTheTimeStepLimit)
{
  // 5x the wall-spring limit (0.0059 us, 0.5 of the Verlet bound 2/omega_max = 0.0119 us): beyond
  // the bound the wall blows up within steps (at 0.8 of the bound fix plantcell/integrate stays
  // stable)
  command(singlecell_deck(NEIGHBOR) + "pair_style plantcell/sph h 6.563 thickness 100.0 "
          "dt_check no\ntimestep 0.03");
  const std::string msg = error_of("run 2000");
  EXPECT_THAT(msg, HasSubstr("Pair plantcell/sph: blow-up guard at step "));
  EXPECT_THAT(msg, MatchesRegex(".*at step [1-9][0-9]*: atom [0-9]+ \\(cell 1, type [12]\\) has "
                                "(density|speed|force) .*"));
  EXPECT_THAT(msg, HasSubstr("reduce the timestep"));
}

TEST_F(Robustness, GuardNamesAKickedAtom)
{
  // guard_speed auto = the sound speed sqrt(K/rho0) = 137.8 um/us
  command(singlecell_deck(NEIGHBOR) + "set atom 500 vx 200.0");
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("at step 0: atom 500 (cell 1, type 1) has speed 200 (v = 200 0 0) "
                        "outside [0, 137.84] = guard_speed"));
  // the bound is configurable: a larger one lets the same state run
  command("pair_style plantcell/sph h 6.563 thickness 100.0 guard_speed 300.0\n"
          "pair_coeff * * file " PLANTCELL_SOURCE_DIR "/potentials/apple.plantcell protoplasm "
          "wall");
  EXPECT_EQ(error_of("run 0"), "");
}

TEST_F(Robustness, GuardNamesACompressedAtom)
{
  command(singlecell_deck(NEIGHBOR) + "set atom 600 sph/rho 2.1");
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("at step 0: atom 600 (cell 1, type 1) has density 2.1 outside [0.25, 2] "
                        "= guard_density 0.25 2 x rho0 1"));
  command("pair_style plantcell/sph h 6.563 thickness 100.0 guard_density 0.9 1.8\n"
          "pair_coeff * * file " PLANTCELL_SOURCE_DIR "/potentials/apple.plantcell protoplasm "
          "wall\nset atom 600 sph/rho 1.9");
  EXPECT_THAT(error_of("run 0"), HasSubstr("has density 1.9 outside [0.9, 1.8]"));
}

TEST_F(Robustness, GuardCatchesNaNEvenWhenSwitchedOff)
{
  command(singlecell_deck(NEIGHBOR) + "run 10");
  set_local(lmp.get(), 50, "rho", std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(error_of("run 10"), HasSubstr("at step 10: atom 50 (cell 1, type 2) has density nan"));

  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(singlecell_deck(NEIGHBOR) + "pair_style plantcell/sph h 6.563 thickness 100.0 guard no\n"
          "pair_coeff * * file " PLANTCELL_SOURCE_DIR "/potentials/apple.plantcell protoplasm "
          "wall\nset atom 600 sph/rho 2.5\nrun 0");    // the bounds are off
  set_local(lmp.get(), 700, "vx", std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(error_of("run 1"), HasSubstr("atom 700 (cell 1, type 1) has speed nan"));
}

TEST_F(Robustness, GuardKeywordsAreChecked)
{
  command(singlecell_deck(NEIGHBOR));
  const std::string ps = "pair_style plantcell/sph h 6.563 ";
  EXPECT_THAT(error_of(ps + "guard maybe"),
              HasSubstr("Pair style plantcell/sph: guard 'maybe' must be yes or no"));
  EXPECT_THAT(error_of(ps + "guard_density 0.5"),
              HasSubstr("Pair style plantcell/sph: guard_density needs LO HI"));
  EXPECT_THAT(error_of(ps + "guard_density 1.2 2.0"),
              HasSubstr("guard_density 1.2 2 must be 0 < LO < 1 < HI"));
  EXPECT_THAT(error_of(ps + "guard_density 0.5 0.9"),
              HasSubstr("guard_density 0.5 0.9 must be 0 < LO < 1 < HI"));
  EXPECT_THAT(error_of(ps + "guard_speed -1"),
              HasSubstr("Pair style plantcell/sph: guard_speed = -1 must be > 0 (or auto)"));
  EXPECT_THAT(error_of(ps + "guard_speed fast"), HasSubstr("fast"));
  EXPECT_THAT(error_of(ps + "guard"), HasSubstr("missing value of guard"));
}

TEST_F(Robustness, UnsupportedAtomStylesDimensionsAndMissingStyles)
{
  // atom style without density: the pair style refuses at init
  command("units micro\ndimension 2\natom_style atomic\natom_modify map array\nregion box block 0 10 0 10 -0.5 0.5\n"
          "create_box 1 box\ncreate_atoms 1 single 5 5 0\nmass 1 1.0\n"
          "pair_style plantcell/sph h 1.0\npair_coeff 1 1 fluid 1.0 100.0");
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("Pair style plantcell/sph requires atom_style sph (or hybrid ... sph)"));
  // molecule IDs are cell IDs: compute plantcell/cell without them
  EXPECT_THAT(error_of("compute c all plantcell/cell"),
              HasSubstr("Compute plantcell/cell needs molecule IDs"));
  // fix plantcell/fn without a pair style
  EXPECT_THAT(error_of("pair_style none\nfix fn all plantcell/fn\nrun 0"),
              HasSubstr("Fix plantcell/fn needs a pair style"));

  // 3-D where only 2-D is supported
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units micro\ndimension 3\natom_style hybrid angle sph\nboundary p p p\n"
          "region box block -120 120 -120 120 -0.5 0.5 units box\n"
          "create_box 2 box bond/types 1 angle/types 1");
  EXPECT_THAT(error_of("plantcell/create single fluid_type 1 wall_type 2"),
              HasSubstr("plantcell/create builds 2-D scenes: use dimension 2 (found 3)"));
  EXPECT_THAT(error_of("compute c all plantcell/cell"),
              HasSubstr("Compute plantcell/cell: the wall polygon needs dimension 2 (found 3)"));
  EXPECT_THAT(error_of("create_atoms 1 single 0 0 0\nmass * 1.0\nangle_style plantcell/bend\n"
                       "angle_coeff 1 k_b 1.0 rest 180.0\nrun 0"),
              HasSubstr("Angle plantcell/bend: the signed bending angle needs dimension 2"));
}

TEST_F(Robustness, ADataFileWithABrokenWallRingIsRefused)
{
  const std::string good = "robustness_ring.data", bad = "robustness_ring_broken.data";
  command(singlecell_deck(NEIGHBOR) + "run 0\nwrite_data " + good);
  if (rank() == 0) {
    // drop the bond 40-41 of the 96-bond ring
    std::ifstream in(good);
    std::ofstream out(bad);
    std::string line;
    bool in_bonds = false;
    while (std::getline(in, line)) {
      if (line.find(" bonds") != std::string::npos && !in_bonds) line = "95 bonds";
      if (line.rfind("Bonds", 0) == 0) in_bonds = true;
      if (line.rfind("Angles", 0) == 0) in_bonds = false;
      std::istringstream words(line);
      long id, type, a, b;
      if (in_bonds && (words >> id >> type >> a >> b) && std::min(a, b) == 40 && std::max(a, b) == 41) continue;
      out << line << "\n";
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  const std::string setup = "units micro\ndimension 2\natom_style hybrid angle sph\n"
                            "boundary p p p\nbond_style plantcell/wall\n"
                            "angle_style plantcell/bend\nfix PLANTCELL_REST all property/atom "
                            "i2_plantcell_wall_key 1 d2_plantcell_wall_value 1 "
                            "i2_plantcell_bend_key 3 d2_plantcell_bend_value 2\n";
  const std::string styles =
      "\npair_style plantcell/sph h 6.563 thickness 100.0\npair_coeff * * file " PLANTCELL_SOURCE_DIR
      "/potentials/apple.plantcell protoplasm wall\n"
      "bond_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry prestretch 1.01377\n"
      "angle_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry\n"
      "compute cell all plantcell/cell fluid_type 1 wall_type 2\nthermo_style custom step "
      "c_cell[3]\ntimestep 0.002\nfix integrate all plantcell/integrate\nfix plane all enforce2d\n";
  // the intact file runs
  command(setup + "read_data " + good + " fix PLANTCELL_REST NULL PLANTCELL_REST" + styles);
  EXPECT_EQ(error_of("run 0"), "");
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(setup + "read_data " + bad + " fix PLANTCELL_REST NULL PLANTCELL_REST" + styles);
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("Compute plantcell/cell: the wall atoms of cell 1 do not form one closed "
                        "ring in atom-ID order (wall atom 40 has 1 bonded partners among them, "
                        "IDs 1 to 96, 96 wall atoms)"));
  if (rank() == 0) {
    std::remove(good.c_str());
    std::remove(bad.c_str());
  }
}
