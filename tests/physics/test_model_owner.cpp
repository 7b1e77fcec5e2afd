// One owner of the model's shared parameters: pair_style plantcell/sph. The other styles take the
// slab thickness, the kernel, h and the type roles from it and refuse a value that differs,
// naming both commands; magnitudes that would overflow the sums are refused where they are read;
// masses made for another slab thickness than the pair style's are caught before the first stage.
#include "drying_deck.h"
#include "plantcell_test.h"

using namespace PlantCellTest;
using ::testing::AllOf;
using ::testing::HasSubstr;

class ModelOwner : public LammpsTest {};

// the two inputs of the bad-input sweep that ran to the end with NaN rows reported converged
TEST_F(ModelOwner, HugeThicknessAndBackgroundAreRefused)
{
  EXPECT_THAT(error_of(singlecell_deck("", "thickness 1e300")),
              HasSubstr("Pair style plantcell/sph: thickness = 1e+300 is outside the accepted "
                        "range (0, 6.563e+06] = (0, 1e+06 h]"));
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(drying_deck("fix dry fluid plantcell/drying cell cell", "background 1e300"));
  EXPECT_THAT(error_of("run 10"),
              HasSubstr("Pair style plantcell/sph: background pressure 1e+300 is outside the "
                        "accepted range [0, K) = [0, 19000) set by the bulk modulus of atom type 1"));
}

// a thickness given to a second style must be the pair style's
TEST_F(ModelOwner, AThicknessGivenTwiceMustAgree)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell"));
  command("bond_coeff 1 modulus 1.85e5 6.0 50.0 rest geometry prestretch 1.01377");
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("Bond plantcell/wall (type 1): out-of-plane thickness T = 50 differs from "
                        "the out-of-plane thickness T = 100 of pair_style plantcell/sph, which "
                        "owns it"));
  command("bond_coeff 1 modulus 1.85e5 6.0 rest geometry prestretch 1.01377\n"
          "angle_coeff 1 modulus 1.85e5 6.0 80.0 rest geometry");
  EXPECT_THAT(error_of("run 0"), HasSubstr("Angle plantcell/bend (type 1): out-of-plane "
                                           "thickness T = 80 differs"));
  command("angle_coeff 1 modulus 1.85e5 6.0 rest geometry\n"
          "compute rs all plantcell/rhosum/atom thickness 10.0");
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("Compute plantcell/rhosum/atom: thickness = 10 differs from the "
                        "thickness = 100 of pair_style plantcell/sph"));
  command("uncompute rs\ncompute rs all plantcell/rhosum/atom 3.0");
  EXPECT_THAT(error_of("run 0"), HasSubstr("Compute plantcell/rhosum/atom: h = 3 differs"));
  command("uncompute rs\nrun 0");    // each value given once runs
}

// the type roles are pair_coeff's: a compute that names a wall type as fluid is refused
TEST_F(ModelOwner, TypeRolesComeFromThePairStyle)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell"));
  command("compute wrong all plantcell/cell fluid_type 2 wall_type 1");
  EXPECT_THAT(error_of("run 0"),
              HasSubstr("Compute plantcell/cell: atom type 1 is given as a wall type but "
                        "pair_style plantcell/sph (pair_coeff) makes it a fluid type"));
  command("uncompute wrong\ncompute h all plantcell/cell h 3.0");
  EXPECT_THAT(error_of("run 0"), HasSubstr("Compute plantcell/cell: h = 3 differs"));
  // without keywords the compute takes the roles and h from the pair style
  command("uncompute h\ncompute roles all plantcell/cell\n"
          "thermo_style custom step c_roles[11] c_roles[12]\nrun 0");
  EXPECT_EQ(evaluate("c_roles[12]"), 656.0);    // fluid particles of the cell
  EXPECT_EQ(evaluate("c_roles[11]"), 96.0);     // wall particles
}

// a scene whose masses were made for another slab thickness than the pair style's: the fluid
// volume sum m/(rho T) no longer fills the cell (silent before: every force and pressure off)
TEST_F(ModelOwner, MassesForAnotherThicknessAreCaught)
{
  command(drying_deck("fix dry fluid plantcell/drying cell cell", "") +
          "pair_style plantcell/sph h 6.563 thickness 250.0\npair_coeff * * file " +
          PLANTCELL_SOURCE_DIR + "/potentials/apple.plantcell protoplasm wall\n");
  EXPECT_THAT(error_of("run 10"),
              AllOf(HasSubstr("Fix plantcell/drying: the fluid particles' volume sum m/(rho T) "
                              "is"),
                    HasSubstr("the masses were made for another slab thickness")));
}
