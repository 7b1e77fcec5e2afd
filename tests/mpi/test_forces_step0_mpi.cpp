// Step-0 forces and density rates of the seven-cell cluster (fluid, fluid-wall, wall springs and
// bending, self-contact, middle-lamella adhesion between cells) on N ranks equal the serial ones
// to 1e-12 of the largest value, with LAMMPS's Verlet list and with fix plantcell/fn.
// Registered for 1, 2 and 3 ranks.
#include "plantcell_test.h"
#include "singlecell_deck.h"

#include <cmath>
#include <memory>

using namespace PlantCellTest;

namespace {

const std::string verlet = "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes";
const std::string fn = verlet + "\nfix fn all plantcell/fn";
// a velocity field (m/s) so that the viscous and continuity terms are not zero
const std::string flow = "variable vx atom 0.3*sin(0.05*y)\nvariable vy atom 0.2*cos(0.04*x)\n"
                         "velocity all set v_vx v_vy NULL units box\nrun 0 post no";

double largest(const std::map<long, double> &a)
{
  double m = 0.0;
  for (const auto &kv : a) m = std::max(m, std::fabs(kv.second));
  return m;
}

}    // namespace

class ForcesStep0 : public LammpsTest {
 protected:
  // the forces of this instance against a serial run of the same deck
  void compare_with_serial(const std::string &deck)
  {
    LAMMPS_NS::LAMMPS *parallel = lmp.get();
    std::unique_ptr<LAMMPS_NS::LAMMPS> serial(make_lammps(MPI_COMM_SELF));
    run_commands(serial.get(), deck);
    for (const char *name : {"f", "drho"}) {
      for (int d = 0; d < (std::string(name) == "f" ? 2 : 1); d++) {
        const auto reference = gather_by_tag(serial.get(), name, d);
        const auto distributed = gather_by_tag(parallel, name, d);
        ASSERT_EQ(reference.size(), 5264u);
        ASSERT_EQ(distributed.size(), reference.size());
        const double scale = largest(reference);
        ASSERT_GT(scale, 0.0);
        for (const auto &kv : reference)
          ASSERT_NEAR(distributed.at(kv.first), kv.second, 1e-12 * scale)
              << name << "[" << d << "] of atom " << kv.first;
      }
    }
  }
};

TEST_F(ForcesStep0, VerletListEqualsSerial)
{
  const std::string deck = scene_deck("cluster", 300.0, verlet) + flow;
  command(deck);
  compare_with_serial(deck);
}

TEST_F(ForcesStep0, FixedNeighborhoodsEqualSerial)
{
  const std::string deck = scene_deck("cluster", 300.0, fn) + flow;
  command(deck);
  compare_with_serial(deck);
}
