// compute plantcell/rhosum/atom: summation density on lattices against direct lattice sums.
#include "plantcell_kernel.h"
#include "plantcell_test.h"

#include <cmath>

using namespace PlantCellTest;
using namespace PlantCell;

namespace {

// sum_j m W(|r_j|) over an infinite square lattice of spacing d (self term included)
double square_lattice_sum(KernelKind kind, double d, double h, double m)
{
  const int n = (int) std::ceil(KERNEL_SUPPORT * h / d) + 1;
  double sum = 0.0;
  for (int a = -n; a <= n; a++)
    for (int b = -n; b <= n; b++) sum += m * kernel_w(kind, d * std::hypot(a, b), h, 2);
  return sum;
}

class Rhosum : public LammpsTest {
 protected:
  // periodic 2-D square lattice, spacing 5 um, units micro
  void lattice(const std::string &mass_setup)
  {
    command(R"(units micro
dimension 2
atom_style sph
boundary p p p
lattice sq 5.0
region box block 0 12 0 10 -0.5 0.5
create_box 2 box
create_atoms 1 box
neighbor 1.0 bin
comm_modify cutoff 20.0)");
    command(mass_setup);
    command("pair_style zero 13.0\npair_coeff * *");
  }
};

}    // namespace

TEST_F(Rhosum, SquareLatticeMatchesDirectSumForEveryKernel)
{
  lattice("mass * 25.0");    // pg: rho0 d^2 T with rho0 = 1 pg/um^3, d = 5 um, T = 1 um
  const double d = 5.0, h = 6.0;
  for (KernelKind kind : {KernelKind::CUBIC, KernelKind::WENDLAND, KernelKind::LUCY}) {
    command(std::string("compute rs all plantcell/rhosum/atom 6.0 kernel ") + kernel_name(kind));
    command("run 0 post no");
    const double expected = square_lattice_sum(kind, d, h, 25.0);
    const auto rho = peratom_by_tag("c_rs");
    ASSERT_EQ(rho.size(), 120u);
    for (const auto &kv : rho) EXPECT_NEAR(kv.second, expected, 1e-12 * expected);
    // a normalised kernel on a uniform lattice recovers rho0 = 1 to within a few percent
    EXPECT_NEAR(expected, 1.0, 0.03) << kernel_name(kind);
    command("uncompute rs");
  }
}

TEST_F(Rhosum, ThicknessAndPerAtomMassScaleTheSum)
{
  lattice("mass * 2500.0");    // T = 100 um slab
  command("compute rs all plantcell/rhosum/atom 6.0 thickness 100.0\nrun 0 post no");
  const double expected = square_lattice_sum(KernelKind::CUBIC, 5.0, 6.0, 2500.0) / 100.0;
  for (const auto &kv : peratom_by_tag("c_rs")) EXPECT_NEAR(kv.second, expected, 1e-12);

  // mass of type 2 doubled on one atom: its neighbors within 2h see the difference
  command("set atom 1 type 2\nmass 2 5000.0\nrun 0 post no");
  const auto rho = peratom_by_tag("c_rs");
  const double w0 = kernel_w(KernelKind::CUBIC, 0.0, 6.0, 2) * 2500.0 / 100.0;
  EXPECT_NEAR(rho.at(1), expected + w0, 1e-12);
  const double w1 = kernel_w(KernelKind::CUBIC, 5.0, 6.0, 2) * 2500.0 / 100.0;
  EXPECT_NEAR(rho.at(2), expected + w1, 1e-12);    // atom 2 is one spacing from atom 1
}

TEST_F(Rhosum, BadArgumentsAreErrors)
{
  lattice("mass * 25.0");
  // without pair_style plantcell/sph (which owns h) h is required, at the run
  command("compute none all plantcell/rhosum/atom");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::HasSubstr("compute ID group plantcell/rhosum/atom h"));
  command("uncompute none");
  EXPECT_THAT(error_of("compute rs all plantcell/rhosum/atom -1.0"),
              ::testing::HasSubstr("h = -1.0 must be > 0"));
  EXPECT_THAT(error_of("compute rs all plantcell/rhosum/atom 1.0 kernel gauss"),
              ::testing::HasSubstr("unknown kernel 'gauss'"));
  EXPECT_THAT(error_of("compute rs all plantcell/rhosum/atom 1.0 colour red"),
              ::testing::HasSubstr("unknown keyword 'colour'"));
  command("compute big all plantcell/rhosum/atom 12.0");    // 2h + skin = 25 > 20
  EXPECT_THAT(error_of("run 0 post no"), ::testing::HasSubstr("exceeds the ghost cutoff"));
}
