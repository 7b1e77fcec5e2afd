/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   SPH smoothing kernels.
   Convention used everywhere in the package: h is the SMOOTHING LENGTH and every kernel has
   compact support 2h (the cutoff). LAMMPS's own SPH pair styles call their cutoff "h": their Lucy
   kernel with cutoff h_LAMMPS is the Lucy kernel here with h = h_LAMMPS/2.

   Each kernel is a stateless type with q = r/h:
     W(r)     = norm(dim) / h^dim     * f(q)
     dW/dr(r) = norm(dim) / h^(dim+1) * df(q)
     dW/dr / r = norm(dim) / h^(dim+2) * df_over_q(q)   (the gradient factor of the pair loops,
                                                         without a division per pair)
   so that styles can be templated on the kernel (no per-pair branch).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_KERNEL_H
#define LMP_PLANTCELL_KERNEL_H

#include <cmath>
#include <string>

namespace PlantCell {

constexpr double PI = 3.14159265358979323846;

// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h.
struct CubicSpline {
  static constexpr const char *name = "cubic";
  static double norm(int dim) { return dim == 3 ? 1.0 / PI : 10.0 / (7.0 * PI); }
  static double f(double q)
  {
    if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * t * t * t;
    }
    return 0.0;
  }
  static double df(double q)
  {
    if (q < 1.0) return q * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t;
    }
    return 0.0;
  }
  static double df_over_q(double q)
  {
    if (q < 1.0) return -3.0 + 2.25 * q;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * t * t / q;
    }
    return 0.0;
  }
};

// Wendland C2 (Wendland 1995; Dehnen & Aly 2012), support 2h. Free of the pairing instability.
struct WendlandC2 {
  static constexpr const char *name = "wendland";
  static double norm(int dim) { return dim == 3 ? 21.0 / (16.0 * PI) : 7.0 / (4.0 * PI); }
  static double f(double q)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return t2 * t2 * (1.0 + 2.0 * q);
  }
  static double df(double q)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * q * t * t * t;
  }
  static double df_over_q(double q)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * t * t * t;
  }
};

// Lucy (1977) quartic, as in LAMMPS pair sph/*: support 2h (= LAMMPS's "h").
struct Lucy {
  static constexpr const char *name = "lucy";
  static double norm(int dim) { return dim == 3 ? 105.0 / (128.0 * PI) : 5.0 / (4.0 * PI); }
  static double f(double q)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return (1.0 + 1.5 * q) * t * t * t;
  }
  static double df(double q)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -3.0 * q * t * t;
  }
  static double df_over_q(double q)
  {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -3.0 * t * t;
  }
};

constexpr double KERNEL_SUPPORT = 2.0;    // support radius in units of h, all kernels

enum class KernelKind { CUBIC, WENDLAND, LUCY };

// name -> kind; returns false for an unknown name
inline bool kernel_from_name(const std::string &name, KernelKind &kind)
{
  if (name == CubicSpline::name) kind = KernelKind::CUBIC;
  else if (name == WendlandC2::name) kind = KernelKind::WENDLAND;
  else if (name == Lucy::name) kind = KernelKind::LUCY;
  else return false;
  return true;
}

inline const char *kernel_name(KernelKind kind)
{
  switch (kind) {
    case KernelKind::WENDLAND: return WendlandC2::name;
    case KernelKind::LUCY: return Lucy::name;
    default: return CubicSpline::name;
  }
}

// A kernel bound to one smoothing length and dimension, with the prefactors precomputed.
template <class K> struct BoundKernel {
  double h, inv_h, w_prefactor, dw_prefactor, dw_over_r_prefactor, cutoff, cutoff_sq;
  BoundKernel(double h_, int dim) :
      h(h_), inv_h(1.0 / h_), w_prefactor(K::norm(dim) / std::pow(h_, dim)),
      dw_prefactor(K::norm(dim) / std::pow(h_, dim + 1)),
      dw_over_r_prefactor(K::norm(dim) / std::pow(h_, dim + 2)), cutoff(KERNEL_SUPPORT * h_),
      cutoff_sq(cutoff * cutoff)
  {
  }
  double w(double r) const { return w_prefactor * K::f(r * inv_h); }
  double dwdr(double r) const { return dw_prefactor * K::df(r * inv_h); }
  // dW/dr / r: grad_i W_ij = dwdr_over_r(r_ij) * (x_i - x_j)
  double dwdr_over_r(double r) const { return dw_over_r_prefactor * K::df_over_q(r * inv_h); }
};

// Runtime evaluation for setup code and tests (not for inner loops).
inline double kernel_w(KernelKind kind, double r, double h, int dim)
{
  switch (kind) {
    case KernelKind::WENDLAND: return BoundKernel<WendlandC2>(h, dim).w(r);
    case KernelKind::LUCY: return BoundKernel<Lucy>(h, dim).w(r);
    default: return BoundKernel<CubicSpline>(h, dim).w(r);
  }
}
inline double kernel_dwdr(KernelKind kind, double r, double h, int dim)
{
  switch (kind) {
    case KernelKind::WENDLAND: return BoundKernel<WendlandC2>(h, dim).dwdr(r);
    case KernelKind::LUCY: return BoundKernel<Lucy>(h, dim).dwdr(r);
    default: return BoundKernel<CubicSpline>(h, dim).dwdr(r);
  }
}

// Call fn(BoundKernel<K>) with the kernel type selected once, outside any loop.
template <class Fn> inline void with_kernel(KernelKind kind, double h, int dim, Fn &&fn)
{
  switch (kind) {
    case KernelKind::WENDLAND: fn(BoundKernel<WendlandC2>(h, dim)); break;
    case KernelKind::LUCY: fn(BoundKernel<Lucy>(h, dim)); break;
    default: fn(BoundKernel<CubicSpline>(h, dim)); break;
  }
}

}    // namespace PlantCell

#endif
