/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   The laws of the DEM cell wall (stretching, damping, bending) and their stable
   explicit time steps. Pure functions; bond plantcell/wall and angle plantcell/bend only loop.

   Stretching of a wall segment (bond i-j, r = |x_i - x_j|, e = (x_i - x_j)/r):
     E = 1/2 k_s (r - l0)^2          (k_s is the physical spring constant: F = -k_s (r - l0))
     k_s = E_w t T / l0              (segment of length l0 and cross-section t x T)
   Dashpot along the bond:  F_i = -gamma ((v_i - v_j) . e) e
   Bending at wall particle k between its ring neighbors a (before) and b (after):
     theta = angle at k measured on the LEFT of the path a -> k -> b, in [0, 2 pi):
             theta = pi - atan2(s1 x s2, s1 . s2),  s1 = x_k - x_a,  s2 = x_b - x_k
             (pi = straight; < pi bent to the left, i.e. convex for a counter-clockwise ring)
     E = 1/2 k_b (theta - theta0)^2,  the difference wrapped into [-pi, pi)
     k_b = E_w I / l0,  I = T t^3 / 12
   atan2 of cross and dot products is regular at the straight wall (acos is singular there) and
   signed, so inward and outward buckling differ.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_WALL_H
#define LMP_PLANTCELL_WALL_H

#include <cmath>

namespace PlantCell {

// safety factor on the stability limit 2/omega_max of velocity Verlet for the wall ring's highest
// mode: the drying stages keep their metrics to 1e-4 up to about 0.7 x 2/omega_max and blow up
// just above 1 x, as the ring analysis predicts (doc/src/Howto_plantcell_stability.rst); 0.5
// leaves a factor 2 to the blow-up and 1.4 to the first loss of accuracy.
constexpr double WALL_TIMESTEP_SAFETY = 0.5;

// stretching stiffness of a segment of rest length l0, wall thickness t, out-of-plane depth T
inline double stretching_stiffness(double modulus, double t, double depth, double l0)
{
  return modulus * t * depth / l0;
}

// second moment of area of the wall cross-section t x T about its bending axis
inline double wall_second_moment(double t, double depth)
{
  return depth * t * t * t / 12.0;
}

inline double bending_stiffness(double modulus, double t, double depth, double l0)
{
  return modulus * wall_second_moment(t, depth) / l0;
}

// spring: energy and the force on i along e = (x_i - x_j)/r (positive pushes i away from j)
inline double spring_energy(double k, double l0, double r)
{
  return 0.5 * k * (r - l0) * (r - l0);
}
inline double spring_force(double k, double l0, double r)
{
  return -k * (r - l0);
}

// dashpot: force on i along e for the normal relative velocity vn = (v_i - v_j) . e
inline double dashpot_force(double gamma, double vn)
{
  return -gamma * vn;
}

// wrap an angle difference into [-pi, pi)
inline double wrap_angle(double d)
{
  return d - 2.0 * M_PI * std::floor((d + M_PI) / (2.0 * M_PI));
}

// left angle theta at k and its gradient with respect to x_a and x_b (2-D, x-y plane);
// the gradient with respect to x_k is -(ga + gb) (rotation and translation invariance)
struct BendGeometry {
  double theta;    // left angle in [0, 2 pi)
  double ga[2];    // d theta / d x_a
  double gb[2];    // d theta / d x_b
};

// s1 = x_k - x_a, s2 = x_b - x_k
inline BendGeometry bend_geometry(double s1x, double s1y, double s2x, double s2y)
{
  const double cross = s1x * s2y - s1y * s2x;
  const double dot = s1x * s2x + s1y * s2y;
  const double turn = std::atan2(cross, dot);    // signed turning angle in (-pi, pi]
  const double q1 = 1.0 / (s1x * s1x + s1y * s1y);
  const double q2 = 1.0 / (s2x * s2x + s2y * s2y);
  // d turn / d s1 = (s1y, -s1x)/|s1|^2, d turn / d s2 = (-s2y, s2x)/|s2|^2; theta = pi - turn
  BendGeometry g;
  g.theta = M_PI - turn;
  g.ga[0] = s1y * q1;    // d theta/d x_a = +d turn/d s1
  g.ga[1] = -s1x * q1;
  g.gb[0] = s2y * q2;    // d theta/d x_b = -d turn/d s2
  g.gb[1] = -s2x * q2;
  return g;
}

inline double bend_energy(double k, double theta0, double theta)
{
  const double d = wrap_angle(theta - theta0);
  return 0.5 * k * d * d;
}
// -dE/dtheta; the force on atom a is this times ga, on b times gb, on k times -(ga + gb)
inline double bend_moment(double k, double theta0, double theta)
{
  return -k * wrap_angle(theta - theta0);
}

// Stable time steps, WALL_TIMESTEP_SAFETY * 2 / omega_max, each from the highest mode of a
// uniform ring (neighboring particles in antiphase), evaluated per bond or angle with its masses.
// Spring: a particle between two springs k, neighbors in antiphase: omega^2 = 4k/m; per bond
// with masses m_i, m_j: omega^2 = 2 k (1/m_i + 1/m_j).
inline double spring_timestep(double k, double mi, double mj)
{
  return WALL_TIMESTEP_SAFETY * 2.0 / std::sqrt(2.0 * k * (1.0 / mi + 1.0 / mj));
}
// Dashpot: same mode, relative velocity 2v on two bonds: dv/dt = -2 gamma (1/m_i + 1/m_j) v;
// explicit stability needs dt < 2 / (2 gamma (1/m_i + 1/m_j)).
inline double dashpot_timestep(double gamma, double mi, double mj)
{
  return WALL_TIMESTEP_SAFETY * 2.0 / (2.0 * gamma * (1.0 / mi + 1.0 / mj));
}
// Bending: the transverse zigzag u_k = (-1)^k u changes every angle by 4u/l, so each particle
// feels the effective stiffness 16 k_b / l^2: omega^2 = 16 k_b / (m l^2), m the lightest of the
// angle's three particles, l its segment length.
inline double bending_timestep(double kb, double l, double m)
{
  return WALL_TIMESTEP_SAFETY * 2.0 / std::sqrt(16.0 * kb / (m * l * l));
}

}    // namespace PlantCell

#endif
