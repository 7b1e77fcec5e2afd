// Drying laws: mass bookkeeping, thickness, wall contraction and stiffening, per-cell moisture,
// schedules, stage convergence.
#include "plantcell_drying.h"

#include <gtest/gtest.h>

using namespace PlantCell;

TEST(DryingLaws, MassFollowsWaterPlusSolids)
{
  // apple, 14 % solids on a wet basis: at x = 0.2 the protoplasm keeps 0.14 + 0.86 * 0.2
  EXPECT_DOUBLE_EQ(mass_ratio(1.0, 0.14), 1.0);
  EXPECT_NEAR(mass_ratio(0.2, 0.14), 0.312, 1e-15);
  EXPECT_DOUBLE_EQ(mass_ratio(0.0, 0.14), 0.14);
  // the moisture content on a dry basis is (m - m_solid)/m_solid: x times the fresh X0
  const double s = 0.14, X0 = (1.0 - s) / s;
  for (double x : {1.0, 0.8, 0.37, 0.05}) {
    const double m = mass_ratio(x, s);
    EXPECT_NEAR((m - s) / s, x * X0, 1e-13);
  }
}

TEST(DryingLaws, ThicknessLaws)
{
  EXPECT_DOUBLE_EQ(thickness_ratio(ThicknessLaw::PLANE_STRAIN, 0.4), 1.0);
  // isotropic: the volume A T scales as (T/T0)^3
  const double a = 0.4, t = thickness_ratio(ThicknessLaw::ISOTROPIC, a);
  EXPECT_NEAR(a * t, t * t * t, 1e-15);
}

TEST(DryingLaws, WallContractionAndStiffening)
{
  EXPECT_DOUBLE_EQ(rest_length_factor(1.0, 0.3), 1.0);
  EXPECT_NEAR(rest_length_factor(0.2, 0.3), 0.76, 1e-15);
  EXPECT_DOUBLE_EQ(stiffness_factor(1.0, 2.0), 1.0);
  EXPECT_NEAR(stiffness_factor(0.4, 2.0), 2.2, 1e-15);
}

TEST(DryingLaws, CellMoistureScalesTheWaterLoss)
{
  // 1 - x_c = rate (1 - x): a cell at rate 1.2 has lost 1.2 times the schedule's water
  EXPECT_NEAR(cell_moisture(0.6, 1.2), 0.52, 1e-15);
  EXPECT_NEAR(cell_moisture(0.2, 0.8), 0.36, 1e-15);
  for (double x : {1.0, 0.8, 0.37, 0.2, 0.05})
    for (double rate : {0.3, 0.8, 1.2, 2.5}) {
      EXPECT_NEAR(1.0 - cell_moisture(x, rate), rate * (1.0 - x), 1e-15) << x << " " << rate;
      // the faster cell is the drier one
      EXPECT_LE(cell_moisture(x, rate + 0.1), cell_moisture(x, rate));
    }
  // every cell starts fresh; rate 1 is the schedule itself, bit for bit, also where
  // 1 - (1 - x) rounds
  EXPECT_EQ(cell_moisture(1.0, 1.7), 1.0);
  for (double x : {1.0, 0.8, 0.6, 0.4, 0.2, 0.05, 0.1 / 3.0}) EXPECT_EQ(cell_moisture(x, 1.0), x);
  EXPECT_NE(1.0 - (1.0 - 0.2), 0.2);    // why the law is not written 1 - rate (1 - x)
  // the cell's masses follow the same law of its own moisture
  EXPECT_NEAR(mass_ratio(cell_moisture(0.5, 1.5), 0.2), 0.2 + 0.8 * 0.25, 1e-15);
}

TEST(DryingLaws, CellRatesMustLeaveSomeWaterAtEveryStage)
{
  const std::vector<double> schedule = {1.0, 0.8, 0.5, 0.2};
  EXPECT_EQ(first_stage_beyond_dry(schedule, 1.0), -1);
  EXPECT_EQ(first_stage_beyond_dry(schedule, 1.2), -1);     // x_c = 0.04 at the last stage
  EXPECT_EQ(first_stage_beyond_dry(schedule, 1.25), 3);     // x_c = 0 there: no water left
  EXPECT_EQ(first_stage_beyond_dry(schedule, 2.5), 2);      // x_c = -0.25 already at x = 0.5
  EXPECT_EQ(first_stage_beyond_dry(schedule, 1e-3), -1);    // barely drying
  EXPECT_TRUE(valid_moisture(1.0));
  EXPECT_FALSE(valid_moisture(0.0));
  EXPECT_FALSE(valid_moisture(1.0 + 1e-15));
}

TEST(DryingLaws, SchedulesMustDecreaseWithinUnitInterval)
{
  EXPECT_EQ(invalid_schedule_entry({1.0, 0.8, 0.6, 0.4, 0.2}), -1);
  EXPECT_EQ(invalid_schedule_entry({1.0, 0.5, 0.05}), -1);
  EXPECT_EQ(invalid_schedule_entry({1.0, 0.8, 0.8}), 2);
  EXPECT_EQ(invalid_schedule_entry({1.0, 0.9, 1.2}), 2);
  EXPECT_EQ(invalid_schedule_entry({0.6, 0.0}), 1);
  EXPECT_EQ(invalid_schedule_entry({}), 0);
}

TEST(DryingLaws, StageConvergenceNeedsBothCriteria)
{
  StageConvergence c(1e-6, 1e-4);
  c.start();
  EXPECT_FALSE(c.update(1.0, 100.0));       // first check: no metric history
  EXPECT_FALSE(c.update(1e-7, 90.0));       // kinetic energy low, metric still moving
  EXPECT_FALSE(c.update(1e-3, 90.0001));    // metric settled, kinetic energy too high
  EXPECT_TRUE(c.update(1e-7, 90.0002));     // both
  c.start();                                // a new stage forgets the old peak
  EXPECT_FALSE(c.update(1e-7, 90.0002));
}

TEST(DryingLaws, StageConvergenceStateRestoresIdentically)
{
  // a restart mid-stage: the restored tracker must answer the next checks like the original
  StageConvergence a(1e-3, 1e-4), b(1e-3, 1e-4);
  a.start();
  a.update(2.0, 50.0);
  a.update(0.5, 49.0);
  b.start();
  b.restore(a.state());
  EXPECT_DOUBLE_EQ(b.peak(), 2.0);
  for (auto [ke, m] : {std::pair{1e-2, 48.999}, {1e-3, 48.9989}, {1e-4, 48.99885}})
    EXPECT_EQ(a.update(ke, m), b.update(ke, m));
  EXPECT_TRUE(b.update(1e-4, 48.99885));
}
