/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Short-range contact laws of the wall particles.
   One Lennard-Jones-type (p1, p2) law, p1 > p2 > 0 integers, serves three interactions:
     boundary  fluid-wall of one cell, purely repulsive (cutoff = r0): no fluid crosses its wall
     contact   non-bonded wall-wall of one cell, purely repulsive (cutoff = r0): self-contact
     adhesion  wall-wall of different cells, repulsive below r0 and attractive up to the cutoff
               rc > r0: the middle lamella, equilibrium distance r0
   Force along the pair axis (positive = repulsive):
     F(r) = (D/r) [ (r0/r)^p1 - (r0/r)^p2 ]                r < rc
   F(r0) = 0, and the energy, shifted to U(rc) = 0, is
     U(r) = D [ ((r0/r)^p1 - (r0/rc)^p1)/p1 - ((r0/r)^p2 - (r0/rc)^p2)/p2 ],
   so F = -dU/dr. Its stiffness at r0 is k = D (p1 - p2) / r0^2 (the time-step limit). With
   rc = r0 both F and U vanish continuously at the cutoff; with rc > r0 U is continuous and F
   jumps to zero at rc (as for a truncated, shifted LJ).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_WALL_CONTACT_H
#define LMP_PLANTCELL_WALL_CONTACT_H

namespace PlantCell {

// x^n for a small non-negative integer n (exponents of the contact law)
inline double int_pow(double x, int n)
{
  double result = 1.0;
  while (n > 0) {
    if (n & 1) result *= x;
    x *= x;
    n >>= 1;
  }
  return result;
}

struct ContactLaw {
  double depth = 0.0;     // D (energy); 0: the law is off
  double r0 = 0.0;        // zero-force (equilibrium) distance
  double cutoff = 0.0;    // rc >= r0
  int p1 = 4, p2 = 2;

  bool active() const { return depth > 0.0; }
  // F(r)/r: the force on i is fpair * (x_i - x_j)
  double fpair(double r) const
  {
    const double inv_r = 1.0 / r;
    const double s = r0 * inv_r;
    return depth * inv_r * inv_r * (int_pow(s, p1) - int_pow(s, p2));
  }
  double energy(double r) const
  {
    const double s = r0 / r, sc = r0 / cutoff;
    return depth *
        ((int_pow(s, p1) - int_pow(sc, p1)) / p1 - (int_pow(s, p2) - int_pow(sc, p2)) / p2);
  }
  double stiffness() const { return depth * (p1 - p2) / (r0 * r0); }
};

}    // namespace PlantCell

#endif
