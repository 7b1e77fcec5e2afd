// Stability matrix of the turgid single cell (examples/singlecell) under stiff and extreme
// parameters. Each case takes the time step the package allows (0.95 x the smallest printed limit,
// read from the error of a too-large step), runs NSTEPS with the light damping of the example and
// must end with all atoms, zero leaks and every fluid density within 5 % of rho0 of its start;
// 1.05 x the limit must stop at setup with the time-step error. The per-case dt limit and outcome
// are printed (the table of doc/src/Howto_plantcell_stability.rst).
#include "plantcell_test.h"

#include <cmath>
#include <cstdio>
#include <regex>

using namespace PlantCellTest;
using ::testing::HasSubstr;

namespace {

constexpr int NSTEPS = 5000;

struct Case {
  const char *name;
  double wall = 1.0, bend = 1.0, bulk = 1.0, turgor = 1.0, viscosity = 1.0;
  int nwall = 96;
  double diameter = 163.5;    // um
  double perturb = 0.0;       // um, random displacement of every fluid particle
  // the fraction of the printed limit the case runs at. The acoustic limit is integrator-aware:
  // 0.25 h/c with fix plantcell/integrate, 0.0625 h/c under fix sph (whose half-step density
  // anti-damps the acoustic modes: bulk x100, 20000 steps at 0.95, 0.6, 0.4, 0.32 of 0.25 h/c
  // grow, 0.25 of it stays bounded over 60000 steps)
  double fraction = 0.95;
  // the package's integrator (density predicted to the full step), or LAMMPS's fix sph
  const char *integrator = "plantcell/integrate";
  bool damped = true;    // fix viscous (the example's light damping); false: relax fire alone
};

// the single cell of examples/singlecell with factors on its parameters; fluid spacing, h and the
// contact-law distances follow the wall spacing (nwall) and the diameter
std::string deck(const Case &c)
{
  const double scale = (c.diameter / 163.5) * (96.0 / c.nwall);    // of the resolution
  const double spacing = 5.469 * scale, h = 1.2 * spacing;          // um
  const double K = 1.9e4 * c.bulk, P = 187.0 * c.turgor;            // kPa
  const double E = 1.85e5 * c.wall, t = 6.0 * c.diameter / 163.5, T = 100.0;
  const double r = 0.5 * c.diameter, rho_t = 1.0 + P / K;
  const double prestretch = 1.0 + P * r / (E * t);
  const double half = 0.75 * c.diameter + 3.0 * h, mu = 1.0 * c.viscosity;
  auto f = [](double v) { return std::to_string(v); };
  std::string d = "units micro\ndimension 2\natom_style hybrid angle sph\nboundary p p p\n"
                  "region box block -" + f(half) + " " + f(half) + " -" + f(half) + " " + f(half) +
      " -0.5 0.5 units box\ncreate_box 2 box bond/types 1 angle/types 1\n"
      "plantcell/create single fluid_type 1 wall_type 2 diameter " + f(c.diameter) + " wall " +
      std::to_string(c.nwall) + " spacing " + f(spacing) + " density " + f(rho_t) +
      " thickness " + f(T) + "\npair_style plantcell/sph h " + f(h) + " thickness " + f(T) +
      "\npair_coeff 1 1 fluid 1.0 " + f(K) + " viscosity " + f(mu) + "\npair_coeff 2 2 wall 1.0 " +
      f(K) + " contact 5.0e5 " + f(4.3 * scale) + " 4 2\npair_coeff 1 2 viscosity " + f(mu) +
      " boundary 5.0e5 " + f(4.5 * scale) + " 4 2\nbond_style plantcell/wall\nbond_coeff 1 "
      "modulus " + f(E) + " " + f(t) + " " + f(T) + " rest geometry prestretch " + f(prestretch) +
      "\nangle_style plantcell/bend\nangle_coeff 1 modulus " + f(E * c.bend) + " " + f(t) + " " +
      f(T) + " rest geometry\nspecial_bonds lj/coul 0.0 0.0 0.0\nneighbor " + f(0.2 * h) +
      " bin\nneigh_modify every 1 delay 0 check yes\nfix integrate all " + c.integrator + "\n"
      "fix plane all enforce2d\ngroup fluid type 1\n";
  if (c.perturb > 0.0)
    d += "displace_atoms fluid random " + f(c.perturb) + " " + f(c.perturb) + " 0 2026 units box\n";
  // the damping of the example: m/gamma = 0.1 us
  if (c.damped)
    d += "variable gamma equal mass[" + std::to_string(c.nwall + 1) + "]/0.1\n"
         "fix damp all viscous ${gamma}\n";
  d += "compute cell all plantcell/cell fluid_type 1 wall_type 2\n"
       "compute rho fluid property/atom rho\ncompute rhomax fluid reduce max c_rho\n"
       "compute rhomin fluid reduce min c_rho\nthermo_style custom step c_rhomin c_rhomax "
       "c_cell[21]\nthermo 1000\n";
  return d;
}

double limit_of(const std::string &msg)
{
  std::smatch m;
  const std::regex re("exceeds the stable limit ([0-9.eE+-]+)");
  return std::regex_search(msg, m, re) ? std::stod(m[1]) : -1.0;
}

// the name of the printed limit that binds (the one equal to the smallest)
std::string binding_of(const std::string &msg, double limit)
{
  const char *names[][2] = {{"acoustic", "acoustic [^=]*= ([0-9.eE+-]+)"},
                            {"viscous", "viscous [^=]*= ([0-9.eE+-]+)"},
                            {"contact laws", "contact laws ([0-9.eE+-]+)"},
                            {"wall springs", "wall springs ([0-9.eE+-]+)"},
                            {"bending", "bending ([0-9.eE+-]+)"}};
  for (const auto &n : names) {
    std::smatch m;
    if (std::regex_search(msg, m, std::regex(n[1])) &&
        std::fabs(std::stod(m[1]) / limit - 1.0) < 1e-3)
      return n[0];
  }
  return "?";
}

}    // namespace

class Stability : public LammpsTest, public ::testing::WithParamInterface<Case> {};

TEST_P(Stability, RunsAtTheAllowedStepAndRefusesALargerOne)
{
  const Case c = GetParam();
  command(deck(c) + "timestep 1000.0");
  const std::string refusal = error_of("run 0 post no");
  const double limit = limit_of(refusal);
  ASSERT_GT(limit, 0.0) << c.name;

  // above the limit: the time-step error at setup
  command("timestep " + std::to_string(1.05 * limit));
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("exceeds the stable limit"));

  command("timestep " + std::to_string(c.fraction * limit) + "\nrun 0 post no");
  const double natoms = evaluate("count(all)");
  const double rho_lo = evaluate("c_rhomin"), rho_hi = evaluate("c_rhomax");
  const std::string msg = error_of("run " + std::to_string(NSTEPS) + " post no");
  EXPECT_EQ(msg, "") << c.name;
  double leaks = -1, drho = -1;
  if (msg.empty()) {
    EXPECT_EQ(evaluate("count(all)"), natoms) << c.name;
    leaks = evaluate("c_cell[21]");
    EXPECT_EQ(leaks, 0.0) << c.name;
    // densities stay within 5 % of rho0 = 1 of their initial range
    drho = std::max(rho_lo - evaluate("c_rhomin"), evaluate("c_rhomax") - rho_hi);
    EXPECT_LT(drho, 0.05) << c.name;
  }
  if (rank() == 0)
    std::printf("[ stability ] %-14s dt limit %.4g us (%s, %s), dt %.4g us, %d steps: %s, "
                "leaks %g, density excursion %.3g rho0\n",
                c.name, limit, binding_of(refusal, limit).c_str(), c.integrator,
                c.fraction * limit, NSTEPS, msg.empty() ? "ran" : msg.c_str(), leaks, drho);
}

namespace {
Case make(const char *name) { Case c; c.name = name; return c; }
Case with(Case c, double Case::*field, double v) { c.*field = v; return c; }
}    // namespace

// the same cases relaxed as the drying examples relax (FIRE per cell's fluid and wall, walls with
// 4x inertia, no viscous damping), each at 0.95 x its printed limit (which uses the inertial mass)
namespace {
Case fire(Case c)
{
  c.integrator = "plantcell/integrate relax fire parts cell wall_inertia 4";
  c.damped = false;
  return c;
}
}    // namespace

INSTANTIATE_TEST_SUITE_P(
    MatrixFire, Stability,
    ::testing::Values(fire(make("base")), fire(with(make("wall_x10"), &Case::wall, 10.0)),
                      fire(with(make("wall_x100"), &Case::wall, 100.0)),
                      fire(with(make("bend_x100"), &Case::bend, 100.0)),
                      fire(with(make("bulk_x100"), &Case::bulk, 100.0)),
                      fire(with(make("turgor_x5"), &Case::turgor, 5.0)),
                      fire(with(make("visc_x100"), &Case::viscosity, 100.0)),
                      fire(with(make("visc_x0.01"), &Case::viscosity, 0.01)),
                      [] { Case c = make("coarse_24"); c.nwall = 24; return fire(c); }(),
                      [] { Case c = make("fine_400"); c.nwall = 400; return fire(c); }(),
                      fire(with(make("cell_20um"), &Case::diameter, 20.0)),
                      fire(with(make("cell_1mm"), &Case::diameter, 1000.0)),
                      fire(with(make("perturbed"), &Case::perturb, 0.5))),
    [](const ::testing::TestParamInfo<Case> &info) {
      std::string n = info.param.name;
      for (char &ch : n)
        if (ch == '.') ch = 'p';
      return n;
    });

INSTANTIATE_TEST_SUITE_P(
    Matrix, Stability,
    ::testing::Values(make("base"), with(make("wall_x10"), &Case::wall, 10.0),
                      with(make("wall_x100"), &Case::wall, 100.0),
                      with(make("bend_x100"), &Case::bend, 100.0),
                      with(make("bulk_x100"), &Case::bulk, 100.0),
                      [] {
                        Case c = with(make("bulk_x100_fix_sph"), &Case::bulk, 100.0);
                        c.integrator = "sph";
                        return c;
                      }(),
                      [] {
                        Case c = make("base_fix_sph");
                        c.integrator = "sph";
                        return c;
                      }(),
                      with(make("turgor_x5"), &Case::turgor, 5.0),
                      with(make("visc_x100"), &Case::viscosity, 100.0),
                      with(make("visc_x0.01"), &Case::viscosity, 0.01),
                      [] { Case c = make("coarse_24"); c.nwall = 24; return c; }(),
                      [] { Case c = make("fine_400"); c.nwall = 400; return c; }(),
                      with(make("cell_20um"), &Case::diameter, 20.0),
                      with(make("cell_1mm"), &Case::diameter, 1000.0),
                      with(make("perturbed"), &Case::perturb, 0.5)),
    [](const ::testing::TestParamInfo<Case> &info) {
      std::string n = info.param.name;
      for (char &ch : n)
        if (ch == '.') ch = 'p';
      return n;
    });
