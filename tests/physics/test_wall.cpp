// bond plantcell/wall and angle plantcell/bend driven through LAMMPS: hand-computed forces,
// forces against finite differences of the energy, Newton's third law, a damped ring relaxing
// with conserved momentum, compute bond/local through single(), restart and data-file round
// trips that keep the reference state, the time-step limits, per-cell drying factors (also in a
// bond_style hybrid), and bad input.
#include "plantcell_model.h"
#include "plantcell_test.h"
#include "plantcell_wall.h"

#include "angle.h"
#include "bond.h"
#include "force.h"
#include "lammps.h"

#include <cmath>
#include <cstdio>
#include <functional>

using namespace PlantCellTest;
using namespace PlantCell;
using ::testing::HasSubstr;

namespace {

std::string fmt_xy(double x, double y)
{
  char buf[128];
  snprintf(buf, sizeof buf, "%.17g %.17g", x, y);
  return buf;
}

// box and settings for n wall particles; style: "hybrid angle sph" or "angle"
std::string box(const std::string &style = "hybrid angle sph", const std::string &newton = "on")
{
  return "units micro\ndimension 2\natom_style " + style + "\nnewton on " + newton +
      "\nboundary p p p\n"
      "region box block -60 60 -60 60 -1 1 units box\n"
      "create_box 2 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
      "extra/angle/per/atom 3 extra/special/per/atom 6\n"
      "mass * 3210.0\n";    // pg: rho_w l0 t T = 1 * 5.35 * 6 * 100
}

// a closed ring of n particles, radius r, jittered, counter-clockwise; bonds (k,k+1), angles
// (k-1,k,k+1)
std::string ring(int n, double r, double jitter)
{
  std::string d;
  for (int k = 0; k < n; k++) {
    const double a = 2 * M_PI * k / n;
    const double rk = r * (1.0 + jitter * std::sin(3.7 * k + 0.4));
    d += "create_atoms 1 single " + fmt_xy(rk * std::cos(a), rk * std::sin(a)) + " 0 units box\n";
  }
  return d;
}
std::string ring_topology(int n, int first = 1)
{
  std::string d;
  for (int k = 0; k < n; k++)
    d += "create_bonds single/bond 1 " + std::to_string(first + k) + " " +
        std::to_string(first + (k + 1) % n) + "\n";
  for (int k = 0; k < n; k++)
    d += "create_bonds single/angle 1 " + std::to_string(first + (k + n - 1) % n) + " " +
        std::to_string(first + k) + " " + std::to_string(first + (k + 1) % n) + "\n";
  return d;
}

const char *RUN_SETUP = "pair_style zero 12.0\npair_coeff * *\nneighbor 2.0 bin\n"
                        "comm_modify vel yes\nthermo_modify norm no\n";

}    // namespace

class Wall : public LammpsTest {
 protected:
  std::map<long, double> fx() { return peratom_by_tag("f", 0); }
  std::map<long, double> fy() { return peratom_by_tag("f", 1); }
  // total force and torque about the origin
  void expect_balanced(double scale)
  {
    const auto x = peratom_by_tag("x", 0), y = peratom_by_tag("x", 1);
    const auto gx = fx(), gy = fy();
    double sx = 0, sy = 0, tz = 0;
    for (const auto &kv : gx) {
      sx += kv.second;
      sy += gy.at(kv.first);
      tz += x.at(kv.first) * gy.at(kv.first) - y.at(kv.first) * kv.second;
    }
    EXPECT_NEAR(sx, 0.0, 1e-12 * scale);
    EXPECT_NEAR(sy, 0.0, 1e-12 * scale);
    EXPECT_NEAR(tz, 0.0, 1e-10 * scale);
  }
};

TEST_F(Wall, TwoParticleSpringAndDashpotByHand)
{
  command(box() + "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 5.5 0 0 units box");
  command("bond_style plantcell/wall\nbond_coeff 1 k_s 10.0 rest 5.0 damping 2.0\n"
          "angle_style plantcell/bend\nangle_coeff 1 k_b 1.0 rest 180\n"
          "create_bonds single/bond 1 1 2");
  command(RUN_SETUP);
  command("velocity all set 0 0 0\nset atom 2 vx 0.25\n"
          "compute bl all bond/local dist force engpot\ncompute bf all reduce sum c_bl[2]\n"
          "thermo_style custom step pe c_bf\nrun 0 post no");
  // spring: -k (r - l0) = -5 (attractive); dashpot: -gamma vn = -2 * (0 - 0.25) on atom 1...
  // with e = (x1 - x2)/r = -x_hat, vn = (v1 - v2).e = +0.25: F1 along e = -5 - 0.5 -> +5.5 x_hat
  EXPECT_NEAR(fx().at(1), 5.5, 1e-12);
  EXPECT_NEAR(fx().at(2), -5.5, 1e-12);
  EXPECT_NEAR(evaluate("ebond"), 1.25, 1e-12);
  // compute bond/local reports the whole bond force (negative: tension) through single()
  EXPECT_NEAR(evaluate("c_bf"), -5.5, 1e-12);

  // from the modulus, rest length from the initial geometry with prestretch
  command("bond_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry prestretch 1.1\n"
          "velocity all set 0 0 0\nrun 0 post no");
  // first use of `rest geometry` takes the current length 5.5 as the initial length
  const double l0 = 5.5 / 1.1, ks = 1.85e5 * 600.0 / l0;
  EXPECT_NEAR(fx().at(1), ks * (5.5 - l0), 1e-9 * ks);
  EXPECT_NEAR(evaluate("ebond"), 0.5 * ks * 0.25, 1e-9 * ks);
  // the wall-model interface scales rest length and stiffness
  auto *wall = dynamic_cast<WallModel *>(lmp->force->bond);
  ASSERT_NE(wall, nullptr);
  wall->set_rest_length_factor(0.8);
  wall->set_stiffness_factor(2.0);
  command("run 0 post no");
  EXPECT_NEAR(fx().at(1), 2 * ks * (5.5 - 0.8 * l0), 1e-9 * ks);
  // time step: safety * 2 / sqrt(2 k (1/m + 1/m))
  EXPECT_NEAR(wall->timestep_limit(),
              WALL_TIMESTEP_SAFETY * 2.0 / std::sqrt(2 * 2 * ks * 2 / 3210.0), 1e-14);
}

TEST_F(Wall, ThreeParticleBendingByHand)
{
  // centre atom 2 at (5,0); atom 3 at (10,1): left turn by atan(1/5)
  command(box("angle") +
          "create_atoms 1 single 0 0 0 units box\n"
          "create_atoms 1 single 5 0 0 units box\ncreate_atoms 1 single 10 1 0 units box");
  command("bond_style zero\nbond_coeff *\nangle_style plantcell/bend\n"
          "angle_coeff 1 k_b 100.0 rest 180\ncreate_bonds single/angle 1 1 2 3");
  command(RUN_SETUP);
  command("run 0 post no");
  const double turn = std::atan2(1.0, 5.0), theta = M_PI - turn;
  EXPECT_NEAR(evaluate("eangle"), 0.5 * 100 * turn * turn, 1e-12);
  // dtheta/dx_3 = (s2y, -s2x)/|s2|^2 with s2 = (5, 1); F = -k (theta - pi) grad
  const double m = -100 * (theta - M_PI);
  EXPECT_NEAR(fx().at(3), m * 1.0 / 26.0, 1e-12);
  EXPECT_NEAR(fy().at(3), m * -5.0 / 26.0, 1e-12);
  // dtheta/dx_1 = (s1y, -s1x)/|s1|^2 with s1 = (5, 0)
  EXPECT_NEAR(fx().at(1), 0.0, 1e-12);
  EXPECT_NEAR(fy().at(1), m * -5.0 / 25.0, 1e-12);
  expect_balanced(100.0);
  // time step: safety * 2 / sqrt(16 k_b / (m l^2)) with l the mean initial segment length
  auto *bend = dynamic_cast<BendingModel *>(lmp->force->angle);
  ASSERT_NE(bend, nullptr);
  const double l = 0.5 * (5.0 + std::sqrt(26.0));
  EXPECT_NEAR(bend->timestep_limit(), bending_timestep(100.0, l, 3210.0), 1e-14);
}

TEST_F(Wall, ForcesAreMinusEnergyGradientOnAJitteredRing)
{
  const int n = 10;
  command(box() + ring(n, 8.0, 0.08));
  // soft springs so that energy differences are well resolved; rest state differs from the
  // current shape (prestretch, given rest angle 170 deg) so that all forces are non-zero
  command("bond_style plantcell/wall\nbond_coeff 1 k_s 10.0 rest geometry prestretch 1.05\n"
          "angle_style plantcell/bend\nangle_coeff 1 k_b 50.0 rest 170\n" +
          ring_topology(n));
  command(RUN_SETUP);
  command("run 0 post no");
  const auto x = peratom_by_tag("x", 0), y = peratom_by_tag("x", 1);
  const auto f0x = fx(), f0y = fy();
  expect_balanced(50.0);
  const double h = 1e-5;
  for (int id = 1; id <= n; id++)
    for (int d = 0; d < 2; d++) {
      const double fd = energy_force(id, d, d == 0 ? x.at(id) : y.at(id), h);
      const double f = d == 0 ? f0x.at(id) : f0y.at(id);
      EXPECT_NEAR(fd, f, 1e-6 * (1 + std::fabs(f))) << "atom " << id << " dim " << d;
    }
}

TEST_F(Wall, StraightWallAngleIsRegular)
{
  // three collinear atoms, rest 170 deg: the force is finite and equals -dE/dx across the line
  command(box("angle") +
          "create_atoms 1 single 0 0 0 units box\n"
          "create_atoms 1 single 5 0 0 units box\ncreate_atoms 1 single 10 0 0 units box");
  command("bond_style zero\nbond_coeff *\nangle_style plantcell/bend\n"
          "angle_coeff 1 k_b 100.0 rest 170\ncreate_bonds single/angle 1 1 2 3");
  command(RUN_SETUP);
  command("run 0 post no");
  const double fy2 = fy().at(2);
  const double h = 1e-6;
  command("set atom 2 y 1e-6\nrun 0 post no");
  const double ep = evaluate("pe");
  command("set atom 2 y -1e-6\nrun 0 post no");
  const double em = evaluate("pe");
  // moving the centre up (+y) turns the path right: theta grows beyond 180
  const double expected = -100 * (M_PI - 170.0 / 180 * M_PI) * (-2.0 / 5.0) * -1.0;
  EXPECT_NEAR(-(ep - em) / (2 * h), fy2, 1e-6 * std::fabs(fy2));
  EXPECT_NEAR(fy2, expected, 1e-9 * std::fabs(expected));
}

TEST_F(Wall, DampedRingRelaxesAndConservesMomentum)
{
  const int n = 24;
  command(box() + ring(n, 20.0, 0.03));
  command("bond_style plantcell/wall\n"
          "bond_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry prestretch 1.02 damping 2.0e5\n"
          "angle_style plantcell/bend\nangle_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry\n" +
          ring_topology(n));
  command(RUN_SETUP);
  // a drift velocity on top: the internal forces must not change the total momentum
  command("velocity all set 0.3 -0.2 0.0\nfix 1 all nve\nfix 2 all enforce2d\n"
          "timestep 0.001\nvariable px equal vcm(all,x)*mass(all)\n"
          "variable py equal vcm(all,y)*mass(all)\nrun 0 post no");
  const double e0 = evaluate("pe"), px0 = evaluate("v_px"), py0 = evaluate("v_py");
  EXPECT_GT(e0, 0.0);
  double e_prev = e0;
  for (int block = 0; block < 5; block++) {
    command("run 400 post no");
    const double e = evaluate("pe+ke-0.5*mass(all)*(vcm(all,x)^2+vcm(all,y)^2)");
    EXPECT_LT(e, e_prev) << "block " << block;
    e_prev = e;
    EXPECT_NEAR(evaluate("v_px"), px0, 1e-12 * std::fabs(px0));
    EXPECT_NEAR(evaluate("v_py"), py0, 1e-12 * std::fabs(py0));
  }
  EXPECT_LT(e_prev, 0.2 * e0);
  expect_balanced(1e6);
}

TEST_F(Wall, FixSphIntegratesTheWall)
{
  // the package's integrator: fix sph on atom_style hybrid angle sph
  const int n = 16;
  command(box() + ring(n, 14.0, 0.05));
  command("set group all sph/rho 1.0\nbond_style plantcell/wall\n"
          "bond_coeff 1 k_s 2.0e7 rest geometry prestretch 1.01 damping 1.0e5\n"
          "angle_style plantcell/bend\nangle_coeff 1 k_b 6.0e7 rest geometry\n" +
          ring_topology(n));
  command(RUN_SETUP);
  command("fix 1 all sph\nfix 2 all enforce2d\ntimestep 0.001\nrun 0 post no");
  const double e0 = evaluate("pe");
  command("run 1000 post no");
  EXPECT_LT(evaluate("pe"), 0.5 * e0);
  EXPECT_NEAR(evaluate("vcm(all,x)"), 0.0, 1e-12);
}

namespace {
// a damped, deforming ring: 60 steps, then the state is saved
std::string restart_deck(int n)
{
  return box() + ring(n, 15.0, 0.06) +
      "bond_style plantcell/wall\n"
      "bond_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry prestretch 1.03 damping 1.0e5\n"
      "angle_style plantcell/bend\nangle_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry\n" +
      ring_topology(n) + RUN_SETUP +
      "fix 1 all nve\nfix 2 all enforce2d\ntimestep 0.001\nrun 60 post no\n";
}
}    // namespace

TEST_F(Wall, RestartContinuesExactly)
{
  const std::string file = "wall_test.restart";
  command(restart_deck(12));
  auto *wall = dynamic_cast<WallModel *>(lmp->force->bond);
  wall->set_rest_length_factor(0.97);    // a drying stage
  command("write_restart " + file + "\nrun 100 post no");
  const auto x_ref = peratom_by_tag("x", 0), y_ref = peratom_by_tag("x", 1);

  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart " + file + "\n" + RUN_SETUP +
          "fix 1 all nve\nfix 2 all enforce2d\ntimestep 0.001\nrun 100 post no");
  EXPECT_DOUBLE_EQ(dynamic_cast<WallModel *>(lmp->force->bond)->rest_length_factor(0), 0.97);
  const auto x = peratom_by_tag("x", 0), y = peratom_by_tag("x", 1);
  ASSERT_EQ(x.size(), x_ref.size());
  for (const auto &kv : x_ref) {
    EXPECT_NEAR(x.at(kv.first), kv.second, 1e-10 * 15.0);
    EXPECT_NEAR(y.at(kv.first), y_ref.at(kv.first), 1e-10 * 15.0);
  }
  std::remove(file.c_str());
}

TEST_F(Wall, DataFileKeepsTheReferenceState)
{
  const std::string file = "wall_test.data";
  command(restart_deck(12));
  command("write_data " + file + "\nrun 0 post no");
  const double e_ref = evaluate("pe");
  EXPECT_GT(e_ref, 0.0);
  command("run 100 post no");
  const auto x_ref = peratom_by_tag("x", 0);

  // the storage fixes must exist before read_data reads their sections
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units micro\ndimension 2\natom_style hybrid angle sph\n"
          "fix PLANTCELL_REST all property/atom i2_plantcell_wall_key 2 d2_plantcell_wall_value 2 "
          "i2_plantcell_bend_key 9 d2_plantcell_bend_value 6\n"
          "bond_style plantcell/wall\nangle_style plantcell/bend\npair_style zero 12.0\n"
          "read_data " +
          file + " fix PLANTCELL_REST NULL PLANTCELL_REST\n" + RUN_SETUP +
          "fix 1 all nve\nfix 2 all enforce2d\ntimestep 0.001\nrun 0 post no");
  // a reference re-taken from the deformed shape would give (nearly) zero energy here;
  // LAMMPS 2021 writes the section with 6 significant digits, later versions exactly
  const double tol = PLANTCELL_LAMMPS_VERSION < 20220324 ? 1e-3 : 1e-10;
  EXPECT_NEAR(evaluate("pe"), e_ref, tol * e_ref);
  command("run 100 post no");
  const auto x = peratom_by_tag("x", 0);
  for (const auto &kv : x_ref) EXPECT_NEAR(x.at(kv.first), kv.second, tol * 15.0);
  std::remove(file.c_str());
}

TEST_F(Wall, NewtonBondOffGivesTheSameForces)
{
  std::map<long, double> on_x, on_y;
  for (const char *newton : {"on", "off"}) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(box("hybrid angle sph", newton) + ring(9, 10.0, 0.1));
    command("bond_style plantcell/wall\nbond_coeff 1 k_s 100.0 rest geometry prestretch 1.1 "
            "damping 3.0\nangle_style plantcell/bend\nangle_coeff 1 k_b 500.0 rest 175\n" +
            ring_topology(9) + RUN_SETUP +
            "velocity all create 1e-3 4711 dist gaussian\n"
            "run 0 post no");
    if (std::string(newton) == "on") {
      on_x = fx(), on_y = fy();
    } else {
      for (const auto &kv : fx()) EXPECT_NEAR(kv.second, on_x.at(kv.first), 1e-12 * 100);
      for (const auto &kv : fy()) EXPECT_NEAR(kv.second, on_y.at(kv.first), 1e-12 * 100);
    }
  }
}

// two jittered rings of 9, cells (molecule IDs) 1 and 2, with `bond_style` and its bond_coeff
namespace {
std::string two_cells(const std::string &bond_style, const std::string &coeff)
{
  return box() + ring(9, 10.0, 0.1) + ring(9, 12.0, -0.1) +
      "group second id 10:18\ndisplace_atoms second move 30 0 0 units box\n"
      "set atom 1*9 mol 1\nset atom 10*18 mol 2\n"
      "bond_style " + bond_style + "\nbond_coeff " + coeff +
      "\nangle_style zero\nangle_coeff *\n" + ring_topology(9) + ring_topology(9, 10) + RUN_SETUP +
      "velocity all create 1e-3 4711 dist gaussian\n";
}
std::string error_of_call(const std::function<void()> &call)
{
  try {
    call();
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}
}    // namespace

TEST_F(Wall, PerCellFactorsScaleEachCellsBondsAlone)
{
  const std::string coeff = "1 k_s 100.0 rest geometry prestretch 1.1 damping 3.0";
  command(two_cells("plantcell/wall", coeff));
  auto *wall = dynamic_cast<WallModel *>(lmp->force->bond);
  ASSERT_NE(wall, nullptr);
  // reference runs with global factors: (0.9, 1.5) and (0.8, 3.0)
  auto forces = [&]() {
    command("run 0 post no");
    return std::make_pair(fx(), fy());
  };
  wall->set_rest_length_factor(0.9);
  wall->set_stiffness_factor(1.5);
  const auto first = forces();
  const double dt_first = wall->timestep_limit();
  wall->set_rest_length_factor(0.8);
  wall->set_stiffness_factor(3.0);
  const auto second = forces();
  const double dt_second = wall->timestep_limit();
  EXPECT_LT(dt_second, dt_first);

  // the same factor for every cell is the global factor, bit for bit
  wall->set_rest_length_factors({7.0, 0.9, 0.9});    // molecule ID 0 has no bonds
  wall->set_stiffness_factors({7.0, 1.5, 1.5});
  EXPECT_EQ(wall->rest_length_factor(2), 0.9);
  const auto same = forces();
  for (const auto &kv : first.first) {
    EXPECT_EQ(same.first.at(kv.first), kv.second) << "atom " << kv.first;
    EXPECT_EQ(same.second.at(kv.first), first.second.at(kv.first)) << "atom " << kv.first;
  }
  EXPECT_EQ(wall->timestep_limit(), dt_first);

  // cell 1 with the first factors, cell 2 with the second: each ring feels only its own
  wall->set_rest_length_factors({1.0, 0.9, 0.8});
  wall->set_stiffness_factors({1.0, 1.5, 3.0});
  const auto mixed = forces();
  for (const auto &kv : mixed.first) {
    const auto &ref = kv.first <= 9 ? first : second;
    EXPECT_EQ(kv.second, ref.first.at(kv.first)) << "atom " << kv.first;
    EXPECT_EQ(mixed.second.at(kv.first), ref.second.at(kv.first)) << "atom " << kv.first;
  }
  EXPECT_NE(mixed.first.at(1), second.first.at(1));    // the factors differ where it matters
  // the stable time step is that of the stiffest cell
  EXPECT_EQ(wall->timestep_limit(), dt_second);
  EXPECT_EQ(wall->stiffness_factor(1), 1.5);
  EXPECT_EQ(wall->stiffness_factor(2), 3.0);
  // the longest rest length of the bond type is that of the least contracted cell
  EXPECT_GT(lmp->force->bond->equilibrium_distance(1), 0.0);

  // the global setter returns every cell to one factor
  wall->set_rest_length_factor(0.9);
  wall->set_stiffness_factor(1.5);
  const auto global = forces();
  for (const auto &kv : global.first) EXPECT_EQ(kv.second, first.first.at(kv.first));

  // bad per-cell factors
  auto short_vector = [&]() { wall->set_rest_length_factors({1.0, 0.9}); };
  EXPECT_THAT(error_of_call(short_vector),
              HasSubstr("2 per-cell rest-length factors (molecule IDs 0 to 1) do not cover the "
                        "bonds of molecule ID 2"));
  auto zero = [&]() { wall->set_stiffness_factors({1.0, 0.9, 0.0}); };
  EXPECT_THAT(error_of_call(zero), HasSubstr("stiffness factor 0 must be > 0"));
  auto negative = [&]() { wall->set_rest_length_factor(-0.5); };
  EXPECT_THAT(error_of_call(negative), HasSubstr("rest-length factor -0.5 must be > 0"));
}

// through bond_style hybrid (the drying fix sets the factors of every plantcell/wall sub-style)
TEST_F(Wall, PerCellFactorsWorkInABondHybrid)
{
  const std::string coeff = "1 k_s 100.0 rest geometry prestretch 1.1 damping 3.0";
  std::map<long, double> plain_x, plain_y;
  for (const bool hybrid : {false, true}) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(two_cells(hybrid ? "hybrid plantcell/wall zero" : "plantcell/wall",
                      hybrid ? "1 plantcell/wall k_s 100.0 rest geometry prestretch 1.1 damping 3.0"
                             : coeff));
    WallModel *wall = dynamic_cast<WallModel *>(lmp->force->bond);
    if (hybrid) {
      ASSERT_EQ(wall, nullptr);
      wall = dynamic_cast<WallModel *>(lmp->force->bond_match("plantcell/wall"));
    }
    ASSERT_NE(wall, nullptr);
    wall->set_rest_length_factors({1.0, 0.9, 0.8});
    wall->set_stiffness_factors({1.0, 1.5, 3.0});
    command("run 0 post no");
    if (!hybrid) {
      plain_x = fx(), plain_y = fy();
    } else {
      for (const auto &kv : fx()) EXPECT_EQ(kv.second, plain_x.at(kv.first));
      for (const auto &kv : fy()) EXPECT_EQ(kv.second, plain_y.at(kv.first));
    }
  }
}

TEST_F(Wall, BadInputIsRefusedWithAMessage)
{
  command(box() + "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 5 0 0 units box");
  command("bond_style plantcell/wall\nangle_style plantcell/bend");
  EXPECT_THAT(error_of("bond_coeff 1 k_s"), HasSubstr("expected 'bond_coeff N k_s"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s -3"), HasSubstr("k_s = -3 must be > 0"));
  EXPECT_THAT(error_of("bond_coeff 1 modulus 1e5"), HasSubstr("'modulus' needs E_w t [T]"));
  EXPECT_THAT(error_of("bond_coeff 1 modulus 1e5 0 100"), HasSubstr("wall thickness t = 0"));
  EXPECT_THAT(error_of("bond_coeff 1 spring 3"), HasSubstr("unknown stiffness 'spring'"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s 3 colour red"), HasSubstr("unknown keyword 'colour'"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s 3 rest"), HasSubstr("keyword 'rest' needs a value"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s 3 rest -1"), HasSubstr("rest length -1 must be > 0"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s 3 rest 5 prestretch 1.1"),
              HasSubstr("prestretch applies to 'rest geometry' only"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s 3 damping -1"), HasSubstr("damping -1 must be >= 0"));
  EXPECT_THAT(error_of("angle_coeff 1 k_b"), HasSubstr("expected 'angle_coeff N k_b"));
  EXPECT_THAT(error_of("angle_coeff 1 k_b 0"), HasSubstr("k_b = 0 must be > 0"));
  EXPECT_THAT(error_of("angle_coeff 1 k_b 1 rest 400"), HasSubstr("rest angle 400 must be in"));
  EXPECT_THAT(error_of("angle_coeff 1 k_b 1 stiff 3"), HasSubstr("unknown keyword 'stiff'"));
  // extra arguments read as unknown keywords; a missing value is named
  EXPECT_THAT(error_of("bond_coeff 1 k_s 3 4"), HasSubstr("unknown keyword '4'"));
  EXPECT_THAT(error_of("bond_coeff 1 modulus 1e5 6 100 7"), HasSubstr("unknown keyword '7'"));
  EXPECT_THAT(error_of("angle_coeff 1 k_b 1 2"), HasSubstr("unknown keyword '2'"));
  EXPECT_THAT(error_of("angle_coeff 1 k_b 1 rest"), HasSubstr("keyword 'rest' needs a value"));
  EXPECT_THAT(error_of("bond_coeff 1 k_s abc"), HasSubstr("abc"));
  EXPECT_THAT(error_of("bond_coeff 7 k_s 3"), HasSubstr("7"));
  // the dashpot needs ghost velocities
  command("bond_coeff 1 k_s 3 damping 1.0\nangle_coeff 1 k_b 1\ncreate_bonds single/bond 1 1 2\n"
          "pair_style zero 12.0\npair_coeff * *");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("add 'comm_modify vel yes'"));
  command("comm_modify vel yes\nrun 0 post no");
}

TEST_F(Wall, SignedBendingNeedsTwoDimensions)
{
  command("units micro\natom_style angle\nregion box block -10 10 -10 10 -10 10\n"
          "create_box 1 box angle/types 1 extra/angle/per/atom 1\nmass 1 1.0\n"
          "angle_style plantcell/bend\nangle_coeff 1 k_b 1\npair_style zero 3.0\npair_coeff * *");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("needs dimension 2"));
}
