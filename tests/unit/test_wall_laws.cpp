// Wall laws (plantcell_wall.h): stiffness formulas, spring/dashpot/bending forces against their
// energies, the signed angle, and the stable time steps against the exact highest ring modes and
// against velocity Verlet itself.
#include "plantcell_wall.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace PlantCell;

TEST(WallLaws, StiffnessFromWallModulus)
{
  // units micro: E_w = 185 MPa = 1.85e5 kPa, t = 6 um, T = 100 um, l0 = 5.35 um
  const double ks = stretching_stiffness(1.85e5, 6.0, 100.0, 5.35);
  EXPECT_NEAR(ks, 1.85e5 * 6.0 * 100.0 / 5.35, 1e-6);
  EXPECT_NEAR(ks * 1e-3, 2.0748e4, 1.0);    // nN/um -> N/m: 2.07e4 N/m
  EXPECT_DOUBLE_EQ(wall_second_moment(6.0, 100.0), 100.0 * 216.0 / 12.0);
  const double kb = bending_stiffness(1.85e5, 6.0, 100.0, 5.35);
  EXPECT_NEAR(kb, 1.85e5 * 1800.0 / 5.35, 1e-6);    // energy units pg um^2/us^2 = 1e-15 J
  // the ratio k_b / (k_s l0^2) = t^2 / (12 l0^2) does not depend on E_w or T
  EXPECT_NEAR(kb / (ks * 5.35 * 5.35), 36.0 / (12.0 * 5.35 * 5.35), 1e-15);
}

TEST(WallLaws, SpringAndDashpot)
{
  EXPECT_DOUBLE_EQ(spring_force(10.0, 5.0, 5.5), -5.0);    // stretched: pulls i towards j
  EXPECT_DOUBLE_EQ(spring_force(10.0, 5.0, 4.0), 10.0);
  EXPECT_DOUBLE_EQ(spring_energy(10.0, 5.0, 5.5), 1.25);
  const double h = 1e-6;
  for (double r : {3.0, 5.0, 6.2})
    EXPECT_NEAR(-(spring_energy(7.0, 5.0, r + h) - spring_energy(7.0, 5.0, r - h)) / (2 * h),
                spring_force(7.0, 5.0, r), 1e-8);
  EXPECT_DOUBLE_EQ(dashpot_force(2.0, 0.5), -1.0);    // separating: pulled back
  EXPECT_DOUBLE_EQ(dashpot_force(2.0, -0.5), 1.0);
}

TEST(WallLaws, SignedAngleIsLeftAngle)
{
  // straight, left (counter-clockwise) and right turns
  EXPECT_NEAR(bend_geometry(1, 0, 1, 0).theta, M_PI, 1e-15);
  EXPECT_NEAR(bend_geometry(1, 0, 0, 1).theta, M_PI / 2, 1e-15);        // left turn: convex
  EXPECT_NEAR(bend_geometry(1, 0, 0, -1).theta, 3 * M_PI / 2, 1e-15);   // right turn: concave
  // a regular counter-clockwise N-gon has the interior angle pi (1 - 2/N) everywhere
  const int n = 96;
  const double a = 2 * M_PI / n;
  const double s1x = std::cos(a) - 1, s1y = std::sin(a);
  const double s2x = std::cos(2 * a) - std::cos(a), s2y = std::sin(2 * a) - std::sin(a);
  EXPECT_NEAR(bend_geometry(s1x, s1y, s2x, s2y).theta, M_PI * (1 - 2.0 / n), 1e-12);
  // wrap into [-pi, pi)
  EXPECT_NEAR(wrap_angle(2 * M_PI - 0.1), -0.1, 1e-15);
  EXPECT_NEAR(wrap_angle(-0.3), -0.3, 1e-15);
  EXPECT_NEAR(bend_energy(1.0, 0.05, 2 * M_PI - 0.05), 0.5 * 0.01, 1e-14);
}

namespace {
// theta as a function of the three positions
double theta_of(const double p[3][2])
{
  return bend_geometry(p[1][0] - p[0][0], p[1][1] - p[0][1], p[2][0] - p[1][0], p[2][1] - p[1][1])
      .theta;
}
}    // namespace

TEST(WallLaws, BendGradientMatchesFiniteDifferencesIncludingStraight)
{
  // generic, nearly straight (both sides) and exactly straight configurations
  const double configs[][3][2] = {{{0, 0}, {5, 0.3}, {9, 2}},
                                  {{0, 0}, {5, 1e-9}, {10, 0}},
                                  {{0, 0}, {5, -1e-9}, {10, 0}},
                                  {{0, 0}, {5, 0}, {10, 0}},
                                  {{0, 0}, {4, 1}, {3, 5}}};
  const double h = 1e-6;
  for (const auto &c : configs) {
    double p[3][2];
    std::copy(&c[0][0], &c[0][0] + 6, &p[0][0]);
    const BendGeometry g = bend_geometry(p[1][0] - p[0][0], p[1][1] - p[0][1], p[2][0] - p[1][0],
                                         p[2][1] - p[1][1]);
    const double grad[3][2] = {{g.ga[0], g.ga[1]},
                               {-g.ga[0] - g.gb[0], -g.ga[1] - g.gb[1]},
                               {g.gb[0], g.gb[1]}};
    for (int a = 0; a < 3; a++)
      for (int d = 0; d < 2; d++) {
        double q[3][2];
        std::copy(&p[0][0], &p[0][0] + 6, &q[0][0]);
        q[a][d] += h;
        const double tp = theta_of(q);
        q[a][d] -= 2 * h;
        const double tm = theta_of(q);
        EXPECT_NEAR((tp - tm) / (2 * h), grad[a][d], 1e-8) << "atom " << a << " dim " << d;
      }
    // energy and moment: E(theta) derivative, with a rest angle on the other side of straight
    const double k = 3.0, th0 = M_PI - 0.2;
    EXPECT_NEAR(-(bend_energy(k, th0, g.theta + h) - bend_energy(k, th0, g.theta - h)) / (2 * h),
                bend_moment(k, th0, g.theta), 1e-8);
  }
}

namespace {
// largest eigenvalue of M^-1 K for a ring of n equal masses
double max_omega_sq(const Eigen::MatrixXd &k, double m)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(k / m);
  return es.eigenvalues().maxCoeff();
}
}    // namespace

TEST(WallLaws, TimeStepsAreSafetyTimesExactRingLimits)
{
  const int n = 16;
  const double k = 7.0, m = 3.0, kb = 11.0, l = 2.0;
  Eigen::MatrixXd ks = Eigen::MatrixXd::Zero(n, n), kbend = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    ks(i, i) += k, ks(j, j) += k, ks(i, j) -= k, ks(j, i) -= k;
    // bending: E = 1/2 kb ((u_{i-1} - 2 u_i + u_{i+1}) / l)^2 for transverse displacements u
    const int idx[3] = {(i + n - 1) % n, i, (i + 1) % n};
    const double c[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) kbend(idx[a], idx[b]) += kb * c[a] * c[b] / (l * l);
  }
  const double w_spring = std::sqrt(max_omega_sq(ks, m));
  const double w_bend = std::sqrt(max_omega_sq(kbend, m));
  EXPECT_NEAR(w_spring * w_spring, 4 * k / m, 1e-10);
  EXPECT_NEAR(w_bend * w_bend, 16 * kb / (m * l * l), 1e-9);
  EXPECT_NEAR(spring_timestep(k, m, m), WALL_TIMESTEP_SAFETY * 2.0 / w_spring, 1e-12);
  EXPECT_NEAR(bending_timestep(kb, l, m), WALL_TIMESTEP_SAFETY * 2.0 / w_bend, 1e-12);
  // dashpot: relative-velocity damping of the antiphase mode, rate 4 gamma / m
  EXPECT_NEAR(dashpot_timestep(0.5, m, m), WALL_TIMESTEP_SAFETY * 2.0 / (4 * 0.5 / m), 1e-12);
}

namespace {
// velocity Verlet on the longitudinal ring of springs: largest |u| after many steps, starting
// from the antiphase (highest) mode plus a little of everything else
double verlet_amplitude(double dt, int steps)
{
  const int n = 16;
  const double k = 7.0, m = 3.0;
  std::vector<double> u(n), v(n, 0.0), f(n);
  for (int i = 0; i < n; i++) u[i] = (i % 2 ? 1.0 : -1.0) + 1e-3 * std::sin(1.3 * i);
  auto force = [&]() {
    for (int i = 0; i < n; i++)
      f[i] = -k * (2 * u[i] - u[(i + 1) % n] - u[(i + n - 1) % n]);
  };
  force();
  double amax = 0.0;
  for (int s = 0; s < steps; s++) {
    for (int i = 0; i < n; i++) v[i] += 0.5 * dt * f[i] / m, u[i] += dt * v[i];
    force();
    for (int i = 0; i < n; i++) v[i] += 0.5 * dt * f[i] / m, amax = std::max(amax, std::fabs(u[i]));
  }
  return amax;
}
}    // namespace

TEST(WallLaws, VerletIsStableBelowTheSpringLimitAndUnstableAbove)
{
  const double limit = spring_timestep(7.0, 3.0, 3.0) / WALL_TIMESTEP_SAFETY;    // 2/omega_max
  EXPECT_LT(verlet_amplitude(0.99 * limit, 2000), 10.0);
  EXPECT_GT(verlet_amplitude(1.01 * limit, 2000), 1e3);
  EXPECT_LT(verlet_amplitude(spring_timestep(7.0, 3.0, 3.0), 2000), 1.5);
}
