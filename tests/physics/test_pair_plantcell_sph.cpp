// pair_style plantcell/sph: two-particle forces against hand-computed values for every term,
// forces against the energy gradient (contact laws), Newton's third law, conservation over runs,
// restart continuation, hybrid/overlay with LAMMPS's SPH styles, per-atom mass, the parameter file,
// the time-step check and the refusal of bad input.
#include "plantcell_kernel.h"
#include "plantcell_test.h"
#include "plantcell_wall_contact.h"
#include "sph_test_cells.h"

#include <cmath>

using namespace PlantCellTest;
using namespace PlantCell;
using ::testing::HasSubstr;

namespace {

constexpr double K_BULK = 1.9e4;    // kPa (19 MPa)
constexpr double T_SLAB = 100.0;    // um
constexpr double H = 3.0;           // um, smoothing length
constexpr double MASS = 1000.0;     // pg

// box, types and the pair style for hand-placed particles (atom_style hybrid bond sph)
std::string small_box(int dimension, const std::string &pair_style_extra = "")
{
  return "units micro\ndimension " + std::to_string(dimension) + "\nboundary f f " +
      (dimension == 2 ? "p" : "f") +
      "\natom_style hybrid bond sph\natom_modify map array\n"
      "region box block -40 40 -40 40 " +
      (dimension == 2 ? "-1 1" : "-40 40") +
      " units box\n"
      "create_box 2 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4\n"
      "mass * " +
      std::to_string(MASS) +
      "\n"
      "pair_style plantcell/sph h 3.0 " +
      pair_style_extra +
      "\n"
      "pair_coeff 1 1 fluid 1.0 1.9e4 viscosity 1.0\n"
      "pair_coeff 2 2 wall 1.0 1.9e4 contact 2.0e3 2.0 4 2 adhesion 3.0e3 1.2 2.5 12 4\n"
      "pair_coeff 1 2 viscosity 1.0 boundary 2.0e3 2.6 4 2\n"
      "bond_style zero\nbond_coeff 1\n"
      "timestep 0.001\nfix integrate all plantcell/integrate\n";
}

// one atom: type, cell (molecule ID), position, density, velocity
std::string atom(int type, int mol, double x, double y, double rho, double vx = 0.0,
                 double vy = 0.0, double z = 0.0)
{
  return fmt::format("create_atoms {} single {} {} {} units box\n"
                     "set atom $(count(all)) mol {} sph/rho {} vx {} vy {}\n",
                     type, x, y, z, mol, rho, vx, vy);
}

double cubic_dwdr(double r, double h, int dim)
{
  return kernel_dwdr(KernelKind::CUBIC, r, h, dim);
}

}    // namespace

class PairSPH : public LammpsTest {
 protected:
  double fx(int tag) { return peratom_by_tag("f", 0).at(tag); }
  double fy(int tag) { return peratom_by_tag("f", 1).at(tag); }
  double drho(int tag) { return peratom_by_tag("drho").at(tag); }
  // hand values of the SPH pair of atoms 1 and 2 (both K_BULK, rho0 = 1, mass MASS, viscosity 1)
  // at r12 = (-4, -1), v12 = (0.3, -0.2), after a run 0: w1, w2 weigh their P/rho^2 in the
  // pressure term and their partner's mass in their continuity sums (1 1; a mirrored fluid-wall
  // pair 2 0)
  //   F_1 = -(1/T) m^2 (w1 P1/rho1^2 + w2 P2/rho2^2) gradW + (1/T) m^2 2 mu/(rho1 rho2) dW/dr/r v12
  //   drho_1 = w1 (1/T) m v12 . gradW, drho_2 = w2 (1/T) m v12 . gradW
  void expect_sph_pair(int dim, double rho1, double rho2, double w1, double w2)
  {
    const double inv_t = dim == 2 ? 1.0 / T_SLAB : 1.0;
    const double dx = -4.0, dy = -1.0, r = std::sqrt(17.0);
    const double g = cubic_dwdr(r, H, dim) / r;
    const double p1 = K_BULK * (rho1 - 1.0), p2 = K_BULK * (rho2 - 1.0);
    const double dvx = 0.3, dvy = -0.2;
    const double pterm = w1 * p1 / (rho1 * rho1) + w2 * p2 / (rho2 * rho2);
    const double fpress = -inv_t * MASS * MASS * pterm * g;
    const double fvisc = inv_t * MASS * MASS * 2.0 * 1.0 / (rho1 * rho2) * g;
    const double ex = fpress * dx + fvisc * dvx, ey = fpress * dy + fvisc * dvy;
    EXPECT_NEAR(fx(1), ex, 1e-12 * std::fabs(ex));
    EXPECT_NEAR(fy(1), ey, 1e-12 * std::fabs(ex));
    EXPECT_NEAR(fx(2), -ex, 1e-12 * std::fabs(ex));
    EXPECT_NEAR(fy(2), -ey, 1e-12 * std::fabs(ex));
    const double ed = inv_t * MASS * (dvx * dx + dvy * dy) * g;
    EXPECT_NEAR(drho(1), w1 * ed, 1e-12 * std::fabs(ed));
    EXPECT_NEAR(drho(2), w2 * ed, 1e-12 * std::fabs(ed));
  }
};

TEST_F(PairSPH, TwoFluidParticlesPressureViscosityContinuity)
{
  for (int dim : {2, 3}) {
    SCOPED_TRACE("dimension " + std::to_string(dim));
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(small_box(dim));
    const double rho1 = 1.01, rho2 = 1.005;
    command(atom(1, 1, 0.0, 0.0, rho1, 0.3, 0.0) + atom(1, 1, 4.0, 1.0, rho2, 0.0, 0.2));
    command("run 0 post no");
    expect_sph_pair(dim, rho1, rho2, 1.0, 1.0);
    // pe: elastic energy m e(rho), e = K/rho0 ln(rho/rho0) + K (1/rho - 1/rho0)
    auto e = [](double rho) {
      return K_BULK * std::log(rho) + K_BULK * (1.0 / rho - 1.0);
    };
    EXPECT_NEAR(evaluate("pe"), MASS * (e(rho1) + e(rho2)), 1e-9 * MASS * e(rho1));
    EXPECT_GT(e(rho1), 0.0);
  }
}

// a fluid-wall pair of one cell (no contact law in range): with wall_pressure mirror (default)
// the pair acts with the fluid's P/rho^2 twice and only the fluid's density changes, by 2 m_w;
// with own, with both pressures, both densities change, as two fluid particles
TEST_F(PairSPH, FluidWallPairMirroredOrOwnPressure)
{
  for (const std::string mode : {"mirror", "own"}) {
    SCOPED_TRACE("wall_pressure " + mode);
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(small_box(2, "wall_pressure " + mode));
    const double rho_f = 1.01, rho_w = 1.004;
    command(atom(1, 1, 0.0, 0.0, rho_f, 0.3, 0.0) + atom(2, 1, 4.0, 1.0, rho_w, 0.0, 0.2));
    command("run 0 post no");
    if (mode == "mirror")
      expect_sph_pair(2, rho_f, rho_w, 2.0, 0.0);
    else
      expect_sph_pair(2, rho_f, rho_w, 1.0, 1.0);
  }
}

TEST_F(PairSPH, ArtificialViscosityTaitAndBackgroundPressure)
{
  command(small_box(2, "eos tait gamma 7 background 50.0 kernel wendland"));
  command("pair_coeff 1 1 fluid 1.0 1.9e4 viscosity 0.0 artvisc 0.5");
  const double rho1 = 1.002, rho2 = 0.999;
  // approaching pair (v12 . r12 < 0) and a receding pair far away (no artificial viscosity)
  command(atom(1, 1, 0.0, 0.0, rho1, 0.4, 0.1) + atom(1, 1, 3.5, 0.0, rho2, -0.2, 0.0));
  command(atom(1, 1, 20.0, 0.0, rho1, -0.4, 0.0) + atom(1, 1, 23.5, 0.0, rho2, 0.2, 0.0));
  command("run 0 post no");
  auto tait = [](double rho) {
    return K_BULK / 7.0 * (std::pow(rho, 7.0) - 1.0) + 50.0;
  };
  const double r = 3.5, dx = -3.5;
  const double g = kernel_dwdr(KernelKind::WENDLAND, r, H, 2) / r;
  const double pterm = tait(rho1) / (rho1 * rho1) + tait(rho2) / (rho2 * rho2);
  const double c = std::sqrt(K_BULK);
  const double dvdotr = 0.6 * dx;
  const double mu = H * dvdotr / (r * r + 0.01 * H * H);
  const double pi_visc = -0.5 * c * mu / (0.5 * (rho1 + rho2));
  const double approaching = -MASS * MASS / T_SLAB * (pterm + pi_visc) * g * dx;
  const double receding = -MASS * MASS / T_SLAB * pterm * g * dx;
  EXPECT_NEAR(fx(1), approaching, 1e-12 * std::fabs(approaching));
  EXPECT_NEAR(fx(3), receding, 1e-12 * std::fabs(receding));
  EXPECT_GT(std::fabs(approaching - receding), 1e-3 * std::fabs(receding));
  EXPECT_NEAR(fy(1), 0.0, 1e-12 * std::fabs(approaching));    // no shear viscosity (mu = 0)
}

TEST_F(PairSPH, ContactLawsAndTheCellInteractionMatrix)
{
  command(small_box(2));
  // (1,2) fluid-wall, one cell, r = 2.0 < r0 = 2.6: boundary law (P = 0, v = 0: no SPH force)
  command(atom(1, 1, -30.0, 0.0, 1.0) + atom(2, 1, -28.0, 0.0, 1.0));
  // (3,4) fluid-wall of different cells: nothing; (5,6) fluid-fluid of different cells: nothing
  command(atom(1, 1, -20.0, 0.0, 1.01, 0.1) + atom(2, 2, -18.5, 0.0, 1.0));
  command(atom(1, 1, -10.0, 0.0, 1.01, 0.1) + atom(1, 2, -8.0, 0.0, 1.0));
  // (7,8) walls of different cells at 1.8, between r0 = 1.2 and rc = 2.5: adhesion attracts
  command(atom(2, 1, 0.0, 0.0, 1.0) + atom(2, 2, 1.8, 0.0, 1.0));
  // (9,10) walls of one cell at 1.5 < r0 = 2.0, not bonded: self-contact repels
  command(atom(2, 1, 10.0, 0.0, 1.0) + atom(2, 1, 11.5, 0.0, 1.0));
  // (11,12) the same, bonded: no contact force
  command(atom(2, 1, 20.0, 0.0, 1.0) + atom(2, 1, 21.5, 0.0, 1.0));
  command("create_bonds single/bond 1 11 12");
  command("run 0 post no");
  const double f12 = ContactLaw{2.0e3, 2.6, 2.6, 4, 2}.fpair(2.0) * (-2.0);
  EXPECT_LT(f12, 0.0);
  EXPECT_NEAR(fx(1), f12, 1e-12 * std::fabs(f12));
  EXPECT_NEAR(fx(2), -f12, 1e-12 * std::fabs(f12));
  for (int tag : {3, 4, 5, 6, 11, 12}) {
    EXPECT_EQ(fx(tag), 0.0) << "atom " << tag;
    EXPECT_EQ(drho(tag), 0.0) << "atom " << tag;
  }
  const double f78 = ContactLaw{3.0e3, 1.2, 2.5, 12, 4}.fpair(1.8) * (-1.8);
  EXPECT_GT(f78, 0.0);    // atom 7 pulled towards atom 8
  EXPECT_NEAR(fx(7), f78, 1e-12 * f78);
  const double f910 = ContactLaw{2.0e3, 2.0, 2.0, 4, 2}.fpair(1.5) * (-1.5);
  EXPECT_LT(f910, 0.0);
  EXPECT_NEAR(fx(9), f910, 1e-12 * std::fabs(f910));
  // energy: the three laws (fluid at rho0 stores no elastic energy)
  const double pe = ContactLaw{2.0e3, 2.6, 2.6, 4, 2}.energy(2.0) +
      ContactLaw{3.0e3, 1.2, 2.5, 12, 4}.energy(1.8) +
      ContactLaw{2.0e3, 2.0, 2.0, 4, 2}.energy(1.5) +
      MASS * (K_BULK * std::log(1.01) + K_BULK * (1.0 / 1.01 - 1.0)) * 2;
  EXPECT_NEAR(evaluate("pe"), pe, 1e-10 * std::fabs(pe));

  // bonded neighbors kept in the list with special bits are still skipped by the contact law
  command("special_bonds lj 0.5 0.5 0.5\nrun 0 post no");
  EXPECT_EQ(fx(11), 0.0);
  EXPECT_NEAR(fx(9), f910, 1e-12 * std::fabs(f910));
  // weights 1.0 for lj and coul hide the bonds from the list: refused
  command("special_bonds lj/coul 1.0 1.0 1.0");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("hides bonded wall pairs"));
}

TEST_F(PairSPH, ConservativeForcesAreMinusEnergyGradient)
{
  command(small_box(2));
  // fluid with two walls of its cell and one wall of the neighbor cell: boundary, self-contact
  // and adhesion all act; rho = rho0 and v = 0, so the SPH forces vanish
  command(atom(1, 1, 0.0, 0.0, 1.0) + atom(2, 1, 1.9, 0.4, 1.0) + atom(2, 1, 0.8, 1.6, 1.0) +
          atom(2, 2, 2.5, 1.6, 1.0));
  command("run 0 post no");
  const auto f0 = peratom_by_tag("f", 0), f1 = peratom_by_tag("f", 1);
  const auto x0 = peratom_by_tag("x", 0), y0 = peratom_by_tag("x", 1);
  const double eps = 1e-5;
  double fmax = 0.0;
  for (int tag = 1; tag <= 4; tag++)
    for (int d = 0; d < 2; d++) {
      const double fd = energy_force(tag, d, d == 0 ? x0.at(tag) : y0.at(tag), eps);
      const double f = d == 0 ? f0.at(tag) : f1.at(tag);
      fmax = std::max(fmax, std::fabs(f));
      EXPECT_NEAR(f, fd, 1e-6 * std::fabs(f) + 1e-4) << "atom " << tag << " dim " << d;
    }
  EXPECT_GT(fmax, 100.0);    // the laws really act
}

TEST_F(PairSPH, NewtonThirdLawZeroNetForceAndNewtonOff)
{
  TestCells cells;
  cells.write("pair_sph_cells.data");
  command(test_cells_deck("pair_sph_cells.data", cells));
  command("run 0 post no");
  const auto fxs = peratom_by_tag("f", 0), fys = peratom_by_tag("f", 1);
  const auto d_on = peratom_by_tag("drho");
  double sx = 0.0, sy = 0.0, fmax = 0.0;
  for (const auto &kv : fxs) {
    sx += kv.second;
    sy += fys.at(kv.first);
    fmax = std::max(fmax, std::fabs(kv.second));
  }
  EXPECT_GT(fmax, 1e3);
  EXPECT_NEAR(sx, 0.0, 1e-12 * fmax * fxs.size());
  EXPECT_NEAR(sy, 0.0, 1e-12 * fmax * fxs.size());

  // newton off computes the same forces and density rates
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("newton off\n" + test_cells_deck("pair_sph_cells.data", cells) + "run 0 post no");
  const auto fx_off = peratom_by_tag("f", 0);
  const auto d_off = peratom_by_tag("drho");
  for (const auto &kv : fxs) {
    EXPECT_NEAR(fx_off.at(kv.first), kv.second, 1e-11 * fmax);
    EXPECT_NEAR(d_off.at(kv.first), d_on.at(kv.first),
                1e-11 * std::fabs(d_on.at(kv.first)) + 1e-14);
  }
}

TEST_F(PairSPH, MomentumAndEnergyConservedWithoutDamping)
{
  TestCells cells;
  cells.write("pair_sph_cells.data");
  // inviscid (mu = 0, alpha = 0): every force is conservative. fix plantcell/integrate predicts
  // the density to the full step: ke + pe drifts at second order in dt (fix sph, with the
  // half-step density, drifts at first order) and converges to conservation as dt -> 0
  double drift[2], ke_change = 0.0;
  const double duration = 0.3;    // us
  for (int k = 0; k < 2; k++) {
    const double dt = 0.001 / (1 << k);
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(test_cells_deck("pair_sph_cells.data", cells, "", 0.0, 0.0));
    command(fmt::format("timestep {}\nvariable px equal mass(all)*vcm(all,x)\n"
                        "variable py equal mass(all)*vcm(all,y)\nrun 0 post no",
                        dt));
    const double px0 = evaluate("v_px"), py0 = evaluate("v_py"), e0 = evaluate("etotal");
    const double ke0 = evaluate("ke");
    command(fmt::format("run {} post no", (int) std::lround(duration / dt)));
    const double scale = evaluate("mass(all)") * cells.v_amplitude;
    EXPECT_NEAR(evaluate("v_px"), px0, 1e-12 * scale);
    EXPECT_NEAR(evaluate("v_py"), py0, 1e-12 * scale);
    drift[k] = evaluate("etotal") - e0;
    ke_change = evaluate("ke") - ke0;
  }
  EXPECT_GT(ke_change, 5.0 * std::fabs(drift[1]));    // energy really moved between ke and pe
  EXPECT_NEAR(drift[0] / drift[1], 4.0, 1.0);         // second order in dt (measured 4.58)

  // with viscosity the energy decays, momentum still holds
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(test_cells_deck("pair_sph_cells.data", cells, "", 50.0, 0.5));
  command("variable px equal mass(all)*vcm(all,x)\nrun 0 post no");
  const double px0 = evaluate("v_px"), e1 = evaluate("etotal");
  command("run 300 post no");
  EXPECT_NEAR(evaluate("v_px"), px0, 1e-12 * evaluate("mass(all)") * cells.v_amplitude);
  EXPECT_LT(evaluate("etotal"), e1 - 0.1 * std::fabs(ke_change));
}

TEST_F(PairSPH, RestartContinuesTheRun)
{
  TestCells cells;
  cells.write("pair_sph_cells.data");
  command(test_cells_deck("pair_sph_cells.data", cells));
  command("run 50 post no\nwrite_restart pair_sph.restart\nrun 100 post no");
  const auto x = peratom_by_tag("x", 0), y = peratom_by_tag("x", 1), rho = peratom_by_tag("rho");
  // the pair style and its coefficients come from the restart file
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(
      "read_restart pair_sph.restart\nneighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\n"
      "fix integrate all plantcell/integrate\nfix plane all enforce2d\nrun 100 post no");
  const auto x2 = peratom_by_tag("x", 0), y2 = peratom_by_tag("x", 1), rho2 = peratom_by_tag("rho");
  ASSERT_EQ(x2.size(), x.size());
  for (const auto &kv : x) {
    EXPECT_NEAR(x2.at(kv.first), kv.second, 1e-10 * (std::fabs(kv.second) + 1.0));
    EXPECT_NEAR(y2.at(kv.first), y.at(kv.first), 1e-10 * (std::fabs(y.at(kv.first)) + 1.0));
    EXPECT_NEAR(rho2.at(kv.first), rho.at(kv.first), 1e-10 * rho.at(kv.first));
  }
}

TEST_F(PairSPH, HybridOverlayWithLammpsSPHAndPerAtomMass)
{
  const std::string atoms = atom(1, 1, 0.0, 0.0, 1.01, 0.3) + atom(1, 1, 4.0, 1.0, 1.005) +
      atom(2, 1, 2.0, 2.0, 1.0) + atom(1, 1, 20.0, 0.0, 1.01) + atom(1, 1, 22.0, 0.0, 1.0);
  command(small_box(2) + atoms + "run 0 post no");
  const auto fx_alone = peratom_by_tag("f", 0);

  // LAMMPS's sph/taitwater/morris on atoms of a third type next to the package's pair style
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  std::string deck = small_box(2);
  deck.replace(deck.find("create_box 2"), 12, "create_box 3");
  deck.replace(deck.find("pair_style plantcell/sph h 3.0 "), 31,
               "pair_style hybrid/overlay plantcell/sph h 3.0 sph/taitwater/morris\n#");
  for (const std::string term : {"pair_coeff 1 1 ", "pair_coeff 2 2 ", "pair_coeff 1 2 "})
    deck.replace(deck.find(term), term.size(), term + "plantcell/sph ");
  command(deck +
          "pair_coeff 3 3 sph/taitwater/morris 1.0 137.8 1.0 6.0\n"
          "pair_coeff 1 3 none\npair_coeff 2 3 none\n" +
          atoms + atom(3, 1, -20.0, 0.0, 1.01) + atom(3, 1, -18.0, 0.5, 1.0) + "run 0 post no");
  const auto fx_hybrid = peratom_by_tag("f", 0);
  for (int tag = 1; tag <= 5; tag++)
    EXPECT_NEAR(fx_hybrid.at(tag), fx_alone.at(tag), 1e-12 * std::fabs(fx_alone.at(1)));
  EXPECT_NE(fx_hybrid.at(6), 0.0);
  EXPECT_DOUBLE_EQ(fx_hybrid.at(6), -fx_hybrid.at(7));

  // per-atom masses (fix property/atom rmass) equal to the type masses give the same forces;
  // doubling one mass doubles its pressure force on a particle at rho0
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(small_box(2) + "fix m all property/atom rmass\n" + atoms +
          fmt::format("set group all mass {}\nrun 0 post no", MASS));
  const auto fx_rmass = peratom_by_tag("f", 0);
  for (int tag = 1; tag <= 5; tag++)
    EXPECT_NEAR(fx_rmass.at(tag), fx_alone.at(tag), 1e-12 * std::fabs(fx_alone.at(1)));
  command(fmt::format("set atom 4 mass {}\nrun 0 post no", 2 * MASS));
  // atom 5 is at rho0 (P = 0): F_5 = -(1/T) m4 m5 P4/rho4^2 gradW, linear in m4
  EXPECT_NEAR(peratom_by_tag("f", 0).at(5), 2.0 * fx_alone.at(5),
              1e-12 * std::fabs(fx_alone.at(5)));
}

TEST_F(PairSPH, ParameterFileGivesTheSameForcesAsPairCoeff)
{
  TestCells cells;
  cells.write("pair_sph_cells.data");
  const std::string file = std::string(PLANTCELL_SOURCE_DIR) + "/potentials/apple.plantcell";
  std::string deck = test_cells_deck("pair_sph_cells.data", cells);
  const size_t from = deck.find("pair_coeff 1 1"), to = deck.find("bond_style");
  deck.replace(from, to - from, "pair_coeff * * file " + file + " protoplasm wall\n");
  command(deck + "run 0 post no");
  const auto f_file = peratom_by_tag("f", 0);

  // the explicit equivalent of the file's values (doc/src/pair_plantcell_sph.rst): its contact
  // laws are for h = 6.563 um (reference_h) and scale with the deck's h = 3 um
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  deck = test_cells_deck("pair_sph_cells.data", cells);
  const double s = 3.0 / 6.563;
  deck.replace(deck.find("pair_coeff 1 1"), to - from,
               fmt::format("pair_coeff 1 1 fluid 1.0 1.9e4 viscosity 1.0\n"
                           "pair_coeff 2 2 wall 1.0 1.9e4 contact 5.0e5 {} 4 2 adhesion 5.0e5 {} {} "
                           "4 2\npair_coeff 1 2 viscosity 1.0 boundary 5.0e5 {} 4 2\n",
                           4.3 * s, 5.4 * s, 8.0 * s, 4.5 * s));
  command(deck + "run 0 post no");
  const auto f_explicit = peratom_by_tag("f", 0);
  double fmax = 0.0;
  for (const auto &kv : f_explicit) fmax = std::max(fmax, std::fabs(kv.second));
  for (const auto &kv : f_explicit) EXPECT_NEAR(f_file.at(kv.first), kv.second, 1e-12 * fmax);

  lmp.reset(make_lammps(MPI_COMM_WORLD));
  deck = test_cells_deck("pair_sph_cells.data", cells);
  deck.replace(deck.find("pair_coeff 1 1"), to - from, "");
  command(deck.substr(0, deck.find("bond_style")));
  EXPECT_THAT(error_of("pair_coeff * * file " + file + " protoplasm"),
              HasSubstr("one material name"));
  EXPECT_THAT(error_of("pair_coeff * * file " + file + " protoplasm cellulose"),
              HasSubstr("material 'cellulose' (type 2) is not in"));
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units real\natom_style sph\nregion box block 0 10 0 10 0 10\ncreate_box 2 box\n"
          "pair_style plantcell/sph h 1.0");
  EXPECT_THAT(error_of("pair_coeff * * file " + file + " protoplasm wall"),
              HasSubstr("is in units micro, the run in units real"));
}

TEST_F(PairSPH, TimeStepCheck)
{
  TestCells cells;
  cells.write("pair_sph_cells.data");
  command(test_cells_deck("pair_sph_cells.data", cells));
  // acoustic limit 0.25 h / (c (1 + 1.2 alpha) + v_max) = 0.75 / (137.8 * 1.12 + 0.07) = 0.00486 us
  command("timestep 0.006");
  const std::string message = error_of("run 0 post no");
  EXPECT_THAT(message, HasSubstr("time step 0.006 exceeds the stable limit 0.00485"));
  EXPECT_THAT(message, HasSubstr("acoustic"));
  EXPECT_THAT(message, HasSubstr("viscous"));
  EXPECT_THAT(message, HasSubstr("dt_check no"));
  // explicitly overridden: runs
  command("pair_style plantcell/sph h 3.0 thickness 100.0 dt_check no");
  EXPECT_EQ(error_of("run 0 post no"), "");
  // a large viscosity makes the viscous limit the smallest: 0.125 h^2 rho0 / mu = 0.0045 at mu = 250
  command("pair_style plantcell/sph h 3.0 thickness 100.0\npair_coeff 1 1 viscosity 250.0\n"
          "timestep 0.005");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("exceeds the stable limit 0.0045"));
}

TEST_F(PairSPH, BadInputIsRefused)
{
  command("units micro\ndimension 2\nboundary p p p\natom_style sph\n"
          "region box block 0 10 0 10 -1 1\ncreate_box 2 box\nmass * 1.0");
  EXPECT_THAT(error_of("pair_style plantcell/sph"), HasSubstr("give the smoothing length (h H)"));
  EXPECT_THAT(error_of("pair_style plantcell/sph h -1"), HasSubstr("h = -1 must be > 0"));
  EXPECT_THAT(error_of("pair_style plantcell/sph h 1 kernel gauss"),
              HasSubstr("unknown kernel 'gauss'"));
  EXPECT_THAT(error_of("pair_style plantcell/sph h 1 eos ideal"), HasSubstr("unknown eos 'ideal'"));
  EXPECT_THAT(error_of("pair_style plantcell/sph h 1 thickness 0"),
              HasSubstr("thickness = 0 must be > 0"));
  EXPECT_THAT(error_of("pair_style plantcell/sph h 1 dt_check maybe"),
              HasSubstr("dt_check 'maybe'"));
  EXPECT_THAT(error_of("pair_style plantcell/sph h 1 colour red"),
              HasSubstr("unknown keyword 'colour'"));
  command("pair_style plantcell/sph cutoff 2.0");    // h = 1
  EXPECT_THAT(error_of("pair_coeff 1 2 fluid 1.0 1.0"),
              HasSubstr("'fluid' sets a type: use it with I = J"));
  EXPECT_THAT(error_of("pair_coeff 1 1 fluid 1.0"), HasSubstr("'fluid' needs more values"));
  EXPECT_THAT(error_of("pair_coeff 1 1 fluid 1.0 -5"), HasSubstr("rho0 > 0 and K > 0"));
  EXPECT_THAT(error_of("pair_coeff 1 1 viscosity -1"), HasSubstr("viscosity = -1 must be >= 0"));
  EXPECT_THAT(error_of("pair_coeff 2 2 contact 1.0 1.0 2 4"), HasSubstr("p1 > p2 >= 1"));
  EXPECT_THAT(error_of("pair_coeff 2 2 adhesion 1.0 1.0 0.5 4 2"),
              HasSubstr("cutoff rc = 0.5 must be >= r0 = 1"));
  EXPECT_THAT(error_of("pair_coeff 1 1 stickiness 1"), HasSubstr("unknown keyword 'stickiness'"));
  command(
      "pair_coeff 1 1 fluid 1.0 1.0e4\npair_coeff 2 2 viscosity 1.0\ncreate_atoms 1 single 5 5 0\n"
      "timestep 0.001");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("atom type 2 has no role"));
  command("pair_coeff 2 2 fluid 1.0 1.0e4\npair_coeff 1 1 boundary 1.0 1.0 4 2");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("'boundary' acts between fluid and wall types"));
  command("pair_coeff 1 1 boundary 0.0 1.0 4 2");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("has density 0"));
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units real\natom_style sph\nregion box block 0 10 0 10 0 10\ncreate_box 1 box\n"
          "mass 1 1.0\npair_style plantcell/sph h 1\npair_coeff 1 1 fluid 1.0 1.0");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("requires a unit style with ftm2v = 1"));
}
