// fix plantcell/drying with per-cell rates (cell_rate) on three cells in a row (rates 0.8, 1.0,
// 1.2): every cell's fluid mass follows the mass law of its own moisture x_c = 1 - r (1 - x), the
// wall factors of each cell follow x_c, the faster cell shrinks more; rate 1 everywhere is the
// schedule bit for bit; a restart continues the rates identically; bad input. Cells in a line have
// no tissue outline: their tissue columns are those of a scene without one.
#include "drying_deck.h"
#include "plantcell_drying.h"
#include "plantcell_model.h"
#include "drying_rows.h"
#include "plantcell_test.h"

#include "bond.h"
#include "force.h"

#include <cmath>
#include <cstdio>

using namespace PlantCellTest;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {
const std::vector<double> SCHEDULE = {1.0, 0.8, 0.5, 0.2};    // capped_fix()
const double SOLIDS = 0.48;                                     // the fix's default
const std::string LAWS = "contraction 0.3 stiffening 0.5 ";
double rate_of(int cell)    // the deck's variable rate = 0.8 + 0.2 (mol - 1)
{
  return 0.8 + 0.2 * (cell - 1);
}
}    // namespace

class FixDryingRates : public DryingTest {
 protected:
  // fluid (type 1) mass of cells 1-3, summed in atom-ID order
  std::vector<double> cell_masses()
  {
    const auto m = peratom_by_tag("rmass"), type = peratom_by_tag("type"),
               mol = peratom_by_tag("mol");
    std::vector<double> sum(4, 0.0);
    for (const auto &kv : m)
      if (type.at(kv.first) == 1) sum[(int) mol.at(kv.first)] += kv.second;
    return sum;
  }
  // area of cells 1-3 now (compute plantcell/cell, invoked by the thermo output of a run 0)
  std::vector<double> cell_areas()
  {
    command("thermo_style custom step c_cell[1][1] c_cell[2][1] c_cell[3][1]\nrun 0 post no");
    return {0.0, evaluate("c_cell[1][1]"), evaluate("c_cell[2][1]"), evaluate("c_cell[3][1]")};
  }
};

TEST_F(FixDryingRates, EachCellFollowsTheMassLawOfItsOwnMoisture)
{
  command(rates_deck(capped_fix(LAWS + "cell_rate v_rate")));
  const auto m0 = peratom_by_tag("rmass"), type = peratom_by_tag("type");
  const std::vector<double> cell_m0 = cell_masses();
  const double total_m0 = cell_m0[1] + cell_m0[2] + cell_m0[3];
  command("run 100000");
  const auto r = rows(4);

  // every atom of cell c: m0 (s + (1 - s) x_c); walls (not in the group) keep their mass
  const auto m = peratom_by_tag("rmass"), mol = peratom_by_tag("mol");
  const double x_last = SCHEDULE.back();
  int fluid = 0;
  for (const auto &kv : m0) {
    const long id = kv.first;
    if (type.at(id) != 1) {
      EXPECT_EQ(m.at(id), kv.second) << "wall atom " << id;
      continue;
    }
    const double x_cell = PlantCell::cell_moisture(x_last, rate_of((int) mol.at(id)));
    EXPECT_NEAR(m.at(id) / kv.second, PlantCell::mass_ratio(x_cell, SOLIDS), 1e-14) << id;
    fluid++;
  }
  EXPECT_EQ(fluid, 3 * 656);
  const std::vector<double> cell_m = cell_masses();
  for (int c = 1; c <= 3; c++) {
    const double x_cell = PlantCell::cell_moisture(x_last, rate_of(c));
    EXPECT_NEAR(cell_m[c] / cell_m0[c], PlantCell::mass_ratio(x_cell, SOLIDS), 1e-14)
        << "cell " << c;
  }
  // every stage row: x is the schedule's; the group mass is the sum of the cells' laws, to the
  // round-off of the two sums of 1968 masses in different orders (bound ~2 n eps = 4e-13;
  // measured up to 1.8e-14, and 1e-14 for each cell's 656 masses above)
  for (int s = 0; s < 4; s++) {
    EXPECT_EQ(r[s][X], SCHEDULE[s]);
    double law = 0.0;
    for (int c = 1; c <= 3; c++)
      law += cell_m0[c] * PlantCell::mass_ratio(PlantCell::cell_moisture(SCHEDULE[s], rate_of(c)),
                                                SOLIDS);
    EXPECT_NEAR(r[s][MASS], law / total_m0, 1e-13) << "stage " << s + 1;
    EXPECT_EQ(r[s][LEAKS], 0.0);
    // cells in a line have no outline: the bulk area is the cells' mean, no porosity (before,
    // the outline through three collinear centroids gave A_t/A_t0 of -1.3 and porosity -5e15)
    EXPECT_EQ(r[s][TISSUE_AREA], r[s][AREA]) << "stage " << s + 1;
    EXPECT_EQ(r[s][POROSITY], 0.0) << "stage " << s + 1;
  }
  // the law is not the schedule's: the rows would fail against mass_ratio(x)
  EXPECT_GT(std::fabs(cell_m[3] / cell_m0[3] - PlantCell::mass_ratio(x_last, SOLIDS)), 0.05);    // 0.083 with s = 0.48

  // each cell's wall carries the contraction and stiffening of its own moisture
  auto wall = dynamic_cast<PlantCell::WallModel *>(lmp->force->bond);
  ASSERT_NE(wall, nullptr);
  for (int c = 1; c <= 3; c++) {
    const double x_cell = PlantCell::cell_moisture(x_last, rate_of(c));
    EXPECT_DOUBLE_EQ(wall->rest_length_factor(c), PlantCell::rest_length_factor(x_cell, 0.3));
    EXPECT_DOUBLE_EQ(wall->stiffness_factor(c), PlantCell::stiffness_factor(x_cell, 0.5));
  }
  // the faster the drying, the smaller the cell (same fresh size)
  const auto area = cell_areas();
  EXPECT_GT(area[1], area[2]);
  EXPECT_GT(area[2], area[3]);
  EXPECT_GT(area[1] / area[3], 1.05);    // measured 1.175 (15819 and 13468 um^2)
}

TEST_F(FixDryingRates, RateOneEverywhereIsTheScheduleBitForBit)
{
  command(rates_deck(capped_fix(LAWS)) + "run 100000");
  const auto plain = rows(4);
  const auto plain_x = peratom_by_tag("x"), plain_m = peratom_by_tag("rmass");
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(rates_deck("variable one atom 1.0\n" + capped_fix(LAWS + "cell_rate v_one")) +
          "run 100000");
  const auto ones = rows(4);
  for (int s = 0; s < 4; s++)
    for (int c = 0; c < WALLTIME; c++)
      EXPECT_EQ(ones[s][c], plain[s][c]) << "stage " << s + 1 << " column " << c + 1;
  const auto x = peratom_by_tag("x"), m = peratom_by_tag("rmass");
  for (const auto &kv : plain_x) {
    EXPECT_EQ(x.at(kv.first), kv.second) << "atom " << kv.first;
    EXPECT_EQ(m.at(kv.first), plain_m.at(kv.first)) << "atom " << kv.first;
  }
  EXPECT_LT(plain[3][AREA], 0.9);    // the schedule did dry the cells
}

// the rates are stored in the restart record and evaluated again from the variable
TEST_F(FixDryingRates, RestartContinuesTheRatesIdentically)
{
  const std::string fix = capped_fix(LAWS + "cell_rate v_rate");
  command(rates_deck(fix) + "run 1000\nrun 100000");    // broken at 1000 like the restart
  const auto straight = rows(4);

  const std::string file = "fix_drying_rates_test.restart";
  auto first = std::unique_ptr<LAMMPS_NS::LAMMPS>(make_lammps(MPI_COMM_WORLD));
  run_commands(first.get(), rates_deck(fix) + "run 1000\nwrite_restart " + file);
  first.reset();
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart " + file + "\nfix rm all property/atom rmass ghost yes\n" +
          "fix integrate all plantcell/integrate\nfix plane all enforce2d\n" + drying_setup() +
          "group fluid type 1\nvariable rate atom 0.8+0.2*(mol-1)\n" + fix + "\nrun 100000");
  const auto resumed = rows(4);
  for (int s = 0; s < 4; s++)
    for (int c = 0; c < WALLTIME; c++)
      EXPECT_NEAR(resumed[s][c], straight[s][c], 1e-6 * std::max(1.0, std::fabs(straight[s][c])))
          << "stage " << s + 1 << " column " << c + 1;
  if (rank() == 0) std::remove(file.c_str());
}

TEST_F(FixDryingRates, RestartRefusesOtherRates)
{
  // both written in stage 2 (x applied < 1), with and without rates
  const std::string with = "fix_drying_rates_with.restart", without = "fix_drying_rates_no.restart";
  command(rates_deck(capped_fix("cell_rate v_rate")) + "run 500\nwrite_restart " + with);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(rates_deck(capped_fix()) + "run 500\nwrite_restart " + without);
  auto resume = [&](const std::string &file, const std::string &rate, const std::string &extra) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    return error_of("read_restart " + file + "\nfix rm all property/atom rmass ghost yes\n" +
                    "fix integrate all plantcell/integrate\nfix plane all enforce2d\n" +
                    drying_setup() + "group fluid type 1\nvariable rate atom " + rate + "\n" +
                    capped_fix(extra) + "\nrun 10");
  };
  EXPECT_THAT(resume(with, "1.0", ""),
              HasSubstr("the restart file continues a drying with cell_rate at x = 0.8"));
  EXPECT_THAT(resume(without, "1.0", "cell_rate v_rate"),
              HasSubstr("the restart file continues a drying without cell_rate at x = 0.8; the "
                        "fix must be defined without it too"));
  EXPECT_THAT(resume(with, "1.0", "cell_rate v_rate"),
              HasSubstr("cell 1 has cell_rate 1 but the restart file continues it at rate 0.8"));
  EXPECT_EQ(resume(with, "0.8+0.2*(mol-1)", "cell_rate v_rate"), "");
  if (rank() == 0) {
    std::remove(with.c_str());
    std::remove(without.c_str());
  }
}

TEST_F(FixDryingRates, BadInput)
{
  auto fails = [&](const std::string &deck) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    return error_of(deck + "run 0 post no");
  };
  auto rated = [&](const std::string &variable, const std::string &keyword) {
    return fails(rates_deck(variable + "\n" + capped_fix(keyword)));
  };
  EXPECT_THAT(rated("", "cell_rate rate"),
              HasSubstr("cell_rate 'rate' must name an atom-style variable as v_name"));
  EXPECT_THAT(rated("", "cell_rate v_nope"), HasSubstr("variable nope of cell_rate does not exist"));
  EXPECT_THAT(rated("variable eq equal 1.0", "cell_rate v_eq"),
              HasSubstr("variable eq of cell_rate is not atom-style"));
  // fluid atom IDs of cell 1 are 97-752
  EXPECT_THAT(rated("variable bad atom 1.0+1e-3*id", "cell_rate v_bad"),
              HasSubstr("Fix plantcell/drying dry: cell_rate v_bad differs within cell 1 "
                        "(molecule ID): 1.097 and 1.752"));
  EXPECT_THAT(rated("variable neg atom 1.0-mol", "cell_rate v_neg"),
              HasSubstr("Fix plantcell/drying dry: cell_rate 0 of cell 1 must be > 0"));
  // x_c = 1 - 2.5 (1 - x): 0.5 at x = 0.8, -0.25 at x = 0.5
  EXPECT_THAT(rated("variable fast atom 1.0+1.5*(mol==3)", "cell_rate v_fast"),
              AllOf(HasSubstr("Fix plantcell/drying dry: cell 3 at cell_rate 2.5 has no water "
                              "left at stage 3 (x = 0.5)"),
                    HasSubstr("= -0.25 must be > 0")));
  // at the last stage (x = 0.2) exactly none left: x_c = 1 - 1.25 * 0.8 = 0
  EXPECT_THAT(rated("variable edge atom 1.0+0.25*(mol==2)", "cell_rate v_edge"),
              HasSubstr("cell 2 at cell_rate 1.25 has no water left at stage 4 (x = 0.2)"));
  // per-type masses cannot follow per-cell rates
  EXPECT_THAT(fails(drying_deck("variable rate atom 1.0\n" + capped_fix("cell_rate v_rate"))),
              HasSubstr("cell_rate needs per-atom masses (fix property/atom rmass"));
}
