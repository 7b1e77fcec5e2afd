// The turgid-stage wall-force consistency of the drying setup (Wendland C2 kernel at h = 1.2
// fluid spacings, EOS background pressure 200 kPa with the same ambient pressure on the wall):
// without fix plantcell/drying's virial correction the SPH fluid transmits only sum V G / A
// (~0.95) of its ABSOLUTE pressure to the wall, so the wall force falls short by ~10 %, twice the
// shortfall without a background; with it (plantcell_gradient.h) the background cancels the
// ambient load and the consistency is that of the gauge turgor alone. The deck's heavy damping
// (30000 pg/us) relaxes the turgid cell in 6000 steps.
#include "drying_deck.h"
#include "drying_rows.h"
#include "plantcell_test.h"

#include <cmath>

using namespace PlantCellTest;

namespace {
// the drying deck with the drying examples' fluid: Wendland kernel, background pressure PB
std::string wendland_deck(double background, const std::string &fix_line,
                          const std::string &wall_pressure)
{
  return drying_deck(fix_line, "kernel wendland background " + std::to_string(background) +
                         " wall_pressure " + wall_pressure);
}

std::string turgid_stage(double background, bool correction, const std::string &wall_pressure)
{
  return wendland_deck(background,
                       std::string("fix dry fluid plantcell/drying cell cell schedule 1.0 "
                                   "every 200 ke_tol 1e-3 area_tol 1e-5 max_steps 6000 "
                                   "virial_correction ") +
                           (correction ? "yes" : "no"),
                       wall_pressure) +
      "run 100000\n";
}
}    // namespace

class DryingConsistency : public LammpsTest {
 protected:
  double consistency(double background, bool correction,
                     const std::string &wall_pressure = "mirror")
  {
    command(turgid_stage(background, correction, wall_pressure));
    EXPECT_GT(evaluate("f_dry[1][" + std::to_string(TURGOR + 1) + "]"), 150.0);    // kPa, turgid
    return evaluate("f_dry[1][" + std::to_string(CONSIST + 1) + "]");
  }
};

TEST_F(DryingConsistency, WithoutTheCorrectionTheBackgroundDoublesTheShortfall)
{
  const double c = consistency(200.0, false);
  EXPECT_LT(c, -0.07);    // -10.5 % measured
  EXPECT_GT(c, -0.12);
}

TEST_F(DryingConsistency, WithTheCorrectionTheWallCarriesTheTurgor)
{
  EXPECT_LT(std::fabs(consistency(200.0, true)), 0.01);    // +0.38 % measured
}

TEST_F(DryingConsistency, WithTheCorrectionWithoutBackground)
{
  EXPECT_LT(std::fabs(consistency(0.0, true)), 0.01);    // +0.18 % measured
}

