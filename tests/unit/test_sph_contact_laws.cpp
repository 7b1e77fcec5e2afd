// Wall contact laws (boundary, self-contact, adhesion) and the elastic energy of the equations of
// state: forces are minus the derivative of the energies, zero force at r0, continuity at rc.
#include "plantcell_eos.h"
#include "plantcell_wall_contact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PlantCell;

TEST(ContactLaw, IntegerPower)
{
  for (int n = 0; n <= 13; n++)
    EXPECT_NEAR(int_pow(1.37, n), std::pow(1.37, n), 1e-12 * std::pow(1.37, n));
}

TEST(ContactLaw, ForceIsMinusEnergyDerivative)
{
  for (auto exps : {std::make_pair(4, 2), std::make_pair(12, 4), std::make_pair(12, 6)})
    for (double rc : {5.0, 7.5}) {
      const ContactLaw l{3.0e5, 5.0, rc, exps.first, exps.second};
      for (double r = 3.2; r < rc; r += 0.173) {
        const double eps = 1e-6 * r;
        const double fd = -(l.energy(r + eps) - l.energy(r - eps)) / (2 * eps);
        EXPECT_NEAR(l.fpair(r) * r, fd, 1e-6 * std::fabs(fd) + 1e-6) << "r = " << r;
      }
    }
}

TEST(ContactLaw, RepulsiveBelowR0AttractiveAboveAndContinuous)
{
  const ContactLaw boundary{1.0e5, 5.0, 5.0, 4, 2};
  EXPECT_NEAR(boundary.fpair(5.0), 0.0, 1e-12);
  EXPECT_NEAR(boundary.energy(5.0), 0.0, 1e-9);
  EXPECT_GT(boundary.fpair(4.0), 0.0);
  EXPECT_GT(boundary.energy(4.0), 0.0);
  // hand value: F(r) r = D [(r0/r)^4 - (r0/r)^2] at r = 4, with F = fpair r
  EXPECT_NEAR(boundary.fpair(4.0) * 4.0 * 4.0, 1.0e5 * (std::pow(1.25, 4) - std::pow(1.25, 2)),
              1e-6);

  const ContactLaw adhesion{2.0e5, 5.0, 7.0, 12, 4};
  EXPECT_LT(adhesion.fpair(6.0), 0.0);             // attraction between r0 and rc
  EXPECT_NEAR(adhesion.energy(7.0), 0.0, 1e-9);    // shifted to zero at the cutoff
  EXPECT_LT(adhesion.energy(5.0), 0.0);            // a well at the equilibrium distance
  EXPECT_LT(adhesion.energy(5.0), adhesion.energy(4.9));
  EXPECT_LT(adhesion.energy(5.0), adhesion.energy(5.1));
}

TEST(ContactLaw, StiffnessAtEquilibrium)
{
  const ContactLaw l{2.0e5, 5.0, 7.0, 12, 4};
  const double eps = 1e-5;
  const double k_fd =
      -(l.fpair(5.0 + eps) * (5.0 + eps) - l.fpair(5.0 - eps) * (5.0 - eps)) / (2 * eps);
  EXPECT_NEAR(l.stiffness(), k_fd, 1e-5 * k_fd);
  EXPECT_DOUBLE_EQ(l.stiffness(), 2.0e5 * 8 / 25.0);
}

TEST(EOSEnergy, DerivativeIsPressureOverDensitySquared)
{
  const double K = 1.9e4;
  for (double pb : {0.0, 150.0}) {
    const EOS laws[] = {EOS(EOSKind::LINEAR, 1.0, K, pb, 7.0), EOS(EOSKind::TAIT, 1.0, K, pb, 7.0),
                        EOS(EOSKind::TAIT, 1.2, K, pb, 3.0)};
    for (const EOS &eos : laws) {
      const double rho0 = eos.linear.rho0;
      EXPECT_NEAR(eos.specific_energy(rho0), 0.0, 1e-14);
      for (double x = 0.97; x < 1.03; x += 0.0047) {
        const double rho = x * rho0, d = 1e-7;
        const double fd = (eos.specific_energy(rho + d) - eos.specific_energy(rho - d)) / (2 * d);
        const double p = eos.pressure(rho);
        EXPECT_NEAR(fd, p / (rho * rho), 1e-6 * (std::fabs(p) + 1.0)) << "x = " << x;
      }
      // the energy has a minimum where P = 0 (compression and tension both cost energy)
      const double rho_zero = eos.density(0.0);
      EXPECT_LT(eos.specific_energy(rho_zero), eos.specific_energy(rho_zero * 1.001));
      EXPECT_LT(eos.specific_energy(rho_zero), eos.specific_energy(rho_zero * 0.999));
    }
  }
}
