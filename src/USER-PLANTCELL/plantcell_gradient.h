/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   How much of its pressure an SPH fluid transmits to its wall, and the
   per-cell kernel-gradient normalisation that makes it all of it.

   The symmetric SPH pressure force of a pair (i, j) (2-D slab, V = m/(rho T)) has the virial
       r_ij . F_ij = T (P_i + P_j) V_i V_j (-r_ij W'(r_ij))        (for P/rho^2 terms: exactly
   T V_i P_i V_j (-r W') + T V_j P_j V_i (-r W')), so the static virial theorem of a cell (fluid
   and wall particles, held by the wall tension and an ambient pressure P_amb on the ring) reads
       mean wall bond force x perimeter = 2 T (sum_i V_i P_i G_i - P_amb A),
       G_i = -(1/2) sum_j V_j r_ij W'(r_ij)   over the SPH neighbors j of i in its cell,
   with A the area of the wall polygon. The wall carries the gauge turgor P - P_amb exactly only
   if the cell's virial volume sum_i V_i G_i equals A. On a lattice G_i is the kernel's lattice
   sum (continuum value 1; Wendland C2 at h = 1.2 spacings ~0.967), and next to the wall the
   sum is short of the missing neighbors: a turgid drying cell has sum V G ~ 0.947 A, so the
   wall force falls 5 % short and, with a background pressure P_B = P_amb, by the shortfall
   times (P_B + P)/P (10 % at 200 kPa).
   Multiplying every kernel gradient of the cell's SPH sums by kappa = A / sum_i V_i G_i (one
   number per cell: the pair forces stay antisymmetric, momentum is exact, and continuity stays
   the conjugate of the pressure force) makes the virial volume equal A: a uniform pressure,
   in particular the background, then loads the wall exactly as the ambient pressure unloads
   it, whatever the kernel, h, particle arrangement or wall spacing.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_GRADIENT_H
#define LMP_PLANTCELL_GRADIENT_H

#include "plantcell_kernel.h"

#include <cmath>

namespace PlantCell {

// the virial volume of one SPH pair, V_i V_j (-r W'(r)) (area^2 x G units in 2-D): the sum over
// a cell's pairs is sum_i V_i G_i
inline double pair_virial_volume(double vi, double vj, double r, double dwdr)
{
  return -vi * vj * r * dwdr;
}

// kappa = A / sum_i V_i G_i; 1 when either is not positive (no ring, no SPH pairs)
inline double virial_normalisation(double area, double virial_volume)
{
  return area > 0.0 && virial_volume > 0.0 ? area / virial_volume : 1.0;
}

// G of the staggered-row lattice of plantcell/create's fluid (rows one spacing d = 1 apart,
// particles d apart along a row, consecutive rows shifted by d/2; area d^2 per particle) for the
// smoothing length h_over_spacing (units of d), 2-D
inline double lattice_gradient_sum(KernelKind kind, double h_over_spacing)
{
  const double h = h_over_spacing;
  const int n = (int) std::ceil(KERNEL_SUPPORT * h) + 2;
  double sum = 0.0;
  for (int row = -n; row <= n; row++)
    for (int k = -n; k <= n; k++) {
      const double x = k + 0.5 * row, y = row;
      const double r = std::sqrt(x * x + y * y);
      if (r > 0.0) sum += 0.5 * pair_virial_volume(1.0, 1.0, r, kernel_dwdr(kind, r, h, 2));
    }
  return sum;
}

}    // namespace PlantCell

#endif
