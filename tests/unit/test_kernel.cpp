// SPH kernels: normalisation, gradient consistency, support and the LAMMPS Lucy convention.
#include "plantcell_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

namespace {

const KernelKind kinds[] = {KernelKind::CUBIC, KernelKind::WENDLAND, KernelKind::LUCY};

// integral of W over the plane (2-D) or space (3-D) by radial Gauss-Legendre-free midpoint rule
double integral(KernelKind kind, double h, int dim)
{
  const int n = 200000;
  const double rmax = KERNEL_SUPPORT * h, dr = rmax / n;
  double sum = 0.0;
  for (int k = 0; k < n; k++) {
    const double r = (k + 0.5) * dr;
    const double shell = dim == 2 ? 2.0 * PI * r : 4.0 * PI * r * r;
    sum += kernel_w(kind, r, h, dim) * shell * dr;
  }
  return sum;
}

}    // namespace

TEST(Kernel, NormalisedInTwoAndThreeDimensions)
{
  for (KernelKind kind : kinds)
    for (int dim : {2, 3})
      for (double h : {0.37, 1.0, 6.6}) {
        SCOPED_TRACE(std::string(kernel_name(kind)) + " dim " + std::to_string(dim));
        EXPECT_NEAR(integral(kind, h, dim), 1.0, 1e-9);
      }
}

TEST(Kernel, GradientIsDerivativeOfKernel)
{
  const double h = 1.3, eps = 1e-6;
  for (KernelKind kind : kinds)
    for (int dim : {2, 3})
      for (double q = 0.05; q < 2.0; q += 0.0731) {
        const double r = q * h;
        const double fd =
            (kernel_w(kind, r + eps, h, dim) - kernel_w(kind, r - eps, h, dim)) / (2.0 * eps);
        EXPECT_NEAR(kernel_dwdr(kind, r, h, dim), fd, 1e-7 * std::fabs(kernel_w(kind, 0, h, dim)))
            << kernel_name(kind) << " q = " << q;
      }
}

TEST(Kernel, GradientFactorIsDerivativeOverDistance)
{
  // the pair loops' division-free dW/dr / r against dW/dr divided by r, both sides of the
  // cubic spline's join at q = 1 and up to the support
  const double h = 6.563;
  auto check = [&](const auto &w, const char *name) {
    for (double q = 0.01; q < 2.0; q += 0.0137) {
      const double r = q * h;
      EXPECT_NEAR(w.dwdr_over_r(r), w.dwdr(r) / r, 1e-13 * std::fabs(w.dwdr(h) / h))
          << name << " q = " << q;
    }
    EXPECT_EQ(w.dwdr_over_r(2.0 * h), 0.0) << name;
    EXPECT_LT(w.dwdr_over_r(1e-9 * h), 0.0) << name;    // finite and repulsive at the centre
  };
  for (int dim : {2, 3}) {
    check(BoundKernel<CubicSpline>(h, dim), "cubic");
    check(BoundKernel<WendlandC2>(h, dim), "wendland");
    check(BoundKernel<Lucy>(h, dim), "lucy");
  }
}

TEST(Kernel, CompactSupportAndSmoothAtJoins)
{
  const double h = 2.0;
  for (KernelKind kind : kinds)
    for (int dim : {2, 3}) {
      EXPECT_EQ(kernel_w(kind, 2.0 * h, h, dim), 0.0);
      EXPECT_EQ(kernel_w(kind, 2.5 * h, h, dim), 0.0);
      EXPECT_EQ(kernel_dwdr(kind, 2.0 * h, h, dim), 0.0);
      EXPECT_NEAR(kernel_w(kind, 2.0 * h * (1 - 1e-9), h, dim), 0.0, 1e-20);
      EXPECT_DOUBLE_EQ(kernel_dwdr(kind, 0.0, h, dim), 0.0);    // smooth at the centre
      // strictly decreasing inside the support
      double previous = kernel_w(kind, 0.0, h, dim);
      for (double q = 0.1; q < 2.0; q += 0.1) {
        const double w = kernel_w(kind, q * h, h, dim);
        EXPECT_LT(w, previous);
        previous = w;
      }
    }
  // the cubic spline's two branches meet with equal value and slope at q = 1
  EXPECT_NEAR(CubicSpline::f(1.0 - 1e-12), CubicSpline::f(1.0), 1e-11);
  EXPECT_NEAR(CubicSpline::df(1.0 - 1e-12), CubicSpline::df(1.0), 1e-11);
}

TEST(Kernel, CubicSplineTextbookValues)
{
  // Monaghan & Lattanzio, 2-D: W(0) = 10/(7 pi h^2), W(h) = W(0)/4
  const double h = 3.0;
  EXPECT_DOUBLE_EQ(kernel_w(KernelKind::CUBIC, 0.0, h, 2), 10.0 / (7.0 * PI * h * h));
  EXPECT_DOUBLE_EQ(kernel_w(KernelKind::CUBIC, h, h, 2), 10.0 / (7.0 * PI * h * h) / 4.0);
  EXPECT_DOUBLE_EQ(kernel_w(KernelKind::CUBIC, 0.0, h, 3), 1.0 / (PI * h * h * h));
}

TEST(Kernel, LucyMatchesLammpsSphConvention)
{
  // pair sph/taitwater (2-D) uses dW/dr / r = -60/pi (hc - r)^2 / hc^6 with the cutoff hc;
  // here the same kernel has h = hc / 2
  const double hc = 5.0, h = hc / 2.0;
  for (double r : {0.3, 1.7, 4.2}) {
    const double lammps = -60.0 / PI * (hc - r) * (hc - r) / std::pow(hc, 6);
    EXPECT_NEAR(kernel_dwdr(KernelKind::LUCY, r, h, 2) / r, lammps, 1e-14 * std::fabs(lammps));
  }
  // 3-D prefactor 315/(4 pi)
  for (double r : {0.3, 1.7, 4.2}) {
    const double lammps = -315.0 / (4.0 * PI) * (hc - r) * (hc - r) / std::pow(hc, 7);
    EXPECT_NEAR(kernel_dwdr(KernelKind::LUCY, r, h, 3) / r, lammps, 1e-14 * std::fabs(lammps));
  }
}

TEST(Kernel, NamesRoundTrip)
{
  for (KernelKind kind : kinds) {
    KernelKind back;
    ASSERT_TRUE(kernel_from_name(kernel_name(kind), back));
    EXPECT_EQ(back, kind);
  }
  KernelKind unused;
  EXPECT_FALSE(kernel_from_name("gaussian", unused));
}
