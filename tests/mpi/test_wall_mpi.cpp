// bond plantcell/wall + angle plantcell/bend on 1 and 2 ranks: damped rings that cross the rank
// boundary and the periodic boundary agree with a serial reference (MPI_COMM_SELF) per atom ID
// to 1e-10 over 100 steps, for newton_bond on and off; the time-step limits (also before the
// first run, when no ghost atoms exist yet) agree; a restart written in parallel continues
// exactly.
#include "plantcell_model.h"
#include "plantcell_test.h"

#include "angle.h"
#include "bond.h"
#include "force.h"

#include <cmath>
#include <cstdio>
#include <memory>

using namespace PlantCellTest;
using namespace PlantCell;

namespace {

// rings created atom by atom in a fixed order, so atom IDs do not depend on the rank count
std::string setup_deck(const std::string &newton_bond)
{
  std::string d = "units micro\ndimension 2\natom_style hybrid angle sph\nnewton on " +
      newton_bond +
      "\nboundary p p p\nregion box block -60 60 -60 60 -1 1 units box\n"
      "create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
      "extra/angle/per/atom 3 extra/special/per/atom 6\nmass 1 3210.0\n";
  struct Ring {
    double cx, cy, r;
    int n;
  };
  // one ring across the rank boundary x = 0, one across the periodic boundary x = +-60
  const Ring rings[] = {{2.0, -5.0, 30.0, 36}, {52.0, 30.0, 16.0, 20}};
  std::string topo;
  int first = 1;
  char buf[160];
  for (const Ring &g : rings) {
    for (int k = 0; k < g.n; k++) {
      const double a = 2 * M_PI * k / g.n;
      const double rk = g.r * (1.0 + 0.04 * std::sin(2.3 * k + 0.7));
      double x = g.cx + rk * std::cos(a);
      if (x >= 60.0) x -= 120.0;
      snprintf(buf, sizeof buf, "create_atoms 1 single %.17g %.17g 0 units box\n", x,
               g.cy + rk * std::sin(a));
      d += buf;
    }
    for (int k = 0; k < g.n; k++)
      topo += "create_bonds single/bond 1 " + std::to_string(first + k) + " " +
          std::to_string(first + (k + 1) % g.n) + "\n";
    for (int k = 0; k < g.n; k++)
      topo += "create_bonds single/angle 1 " + std::to_string(first + (k + g.n - 1) % g.n) + " " +
          std::to_string(first + k) + " " + std::to_string(first + (k + 1) % g.n) + "\n";
    first += g.n;
  }
  d += "bond_style plantcell/wall\n"
       "bond_coeff 1 modulus 1.85e5 6.0 100.0 rest geometry prestretch 1.03 damping 1.0e5\n"
       "angle_style plantcell/bend\nangle_coeff 1 modulus 1.85e5 6.0 100.0 rest 179\n" +
      topo +
      "pair_style zero 12.0\npair_coeff * *\nneighbor 2.0 bin\nneigh_modify every 1 delay 0\n"
      "comm_modify vel yes\nfix 1 all nve\nfix 2 all enforce2d\ntimestep 0.001\n";
  return d;
}

const char *RUN = "run 100 post no\n";

struct Limits {
  double bond, angle;
};
Limits limits(LAMMPS_NS::LAMMPS *lmp)
{
  return {dynamic_cast<WallModel *>(lmp->force->bond)->timestep_limit(),
          dynamic_cast<BendingModel *>(lmp->force->angle)->timestep_limit()};
}

// a per-atom map computed on rank 0 alone, broadcast to all ranks
std::map<long, double> bcast(const std::map<long, double> &m)
{
  std::vector<double> v;
  for (const auto &kv : m) v.push_back((double) kv.first), v.push_back(kv.second);
  int n = (int) v.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  v.resize(n);
  MPI_Bcast(v.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::map<long, double> out;
  for (int k = 0; k < n; k += 2) out[(long) v[k]] = v[k + 1];
  return out;
}

}    // namespace

class WallMPI : public LammpsTest, public ::testing::WithParamInterface<const char *> {
 protected:
  // the serial reference of `deck`: x, y, vx, vy by atom ID
  std::vector<std::map<long, double>> serial(const std::string &deck, Limits *lim = nullptr)
  {
    std::vector<std::map<long, double>> out(4);
    double l[2] = {0, 0};
    if (rank() == 0) {
      std::unique_ptr<LAMMPS_NS::LAMMPS> one(make_lammps(MPI_COMM_SELF));
      run_commands(one.get(), deck);
      Limits s = limits(one.get());
      l[0] = s.bond, l[1] = s.angle;
      run_commands(one.get(), RUN);
      for (int c = 0; c < 4; c++) out[c] = gather_by_tag(one.get(), c < 2 ? "x" : "v", c % 2);
    }
    MPI_Bcast(l, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (lim) *lim = {l[0], l[1]};
    for (auto &m : out) m = bcast(m);
    return out;
  }
  void expect_same(const std::vector<std::map<long, double>> &ref)
  {
    double vmax = 0.0;
    for (const auto &kv : ref[2]) vmax = std::max(vmax, std::fabs(kv.second));
    ASSERT_GT(vmax, 1e-3);    // the rings really move
    double worst = 0.0;
    for (int c = 0; c < 4; c++) {
      const auto got = peratom_by_tag(c < 2 ? "x" : "v", c % 2);
      ASSERT_EQ(got.size(), ref[c].size());
      const double scale = c < 2 ? 60.0 : vmax;
      for (const auto &kv : ref[c]) {
        EXPECT_NEAR(got.at(kv.first), kv.second, 1e-10 * scale)
            << "atom " << kv.first << " component " << c;
        worst = std::max(worst, std::fabs(got.at(kv.first) - kv.second) / scale);
      }
    }
    if (rank() == 0)
      printf("[ measured ] %d rank(s) vs serial after 100 steps: max |diff|/scale = %.3g\n",
             nranks(), worst);
  }
};

TEST_P(WallMPI, DistributedEqualsSerialOver100Steps)
{
  const std::string deck = setup_deck(GetParam());
  Limits ref_limits;
  const auto ref = serial(deck, &ref_limits);
  command(deck);
  // before the first run: no ghost atoms yet, partners on the other rank come through the ring
  const Limits l = limits(lmp.get());
  EXPECT_NEAR(l.bond, ref_limits.bond, 1e-12 * ref_limits.bond);
  EXPECT_NEAR(l.angle, ref_limits.angle, 1e-12 * ref_limits.angle);
  EXPECT_GT(l.bond, 1e-3);    // us; the example time step 0.001 us is safe
  command(RUN);
  expect_same(ref);
}

INSTANTIATE_TEST_SUITE_P(NewtonBond, WallMPI, ::testing::Values("on", "off"));

class WallRestartMPI : public LammpsTest {};

TEST_F(WallRestartMPI, RestartWrittenInParallelContinuesExactly)
{
  const std::string file = "wall_mpi_test.restart";
  command(setup_deck("on") + "run 50 post no\nwrite_restart " + file + "\n" + RUN);
  std::vector<std::map<long, double>> ref(2);
  for (int c = 0; c < 2; c++) ref[c] = peratom_by_tag("x", c);

  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart " + file +
          "\npair_style zero 12.0\npair_coeff * *\nneighbor 2.0 bin\nneigh_modify every 1 "
          "delay 0\ncomm_modify vel yes\nfix 1 all nve\nfix 2 all enforce2d\ntimestep 0.001\n" +
          RUN);
  for (int c = 0; c < 2; c++) {
    const auto got = peratom_by_tag("x", c);
    ASSERT_EQ(got.size(), ref[c].size());
    for (const auto &kv : ref[c]) EXPECT_NEAR(got.at(kv.first), kv.second, 1e-10 * 60.0);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank() == 0) std::remove(file.c_str());
}
