// The middle lamella: plantcell/create links the facing wall particles of neighbouring cells
// (bond type of their own, rest length = the created distance), bond_style plantcell/wall
// role lamella gives them the spring k = E w T / l0 that the drying factors leave alone, and
// `break` makes them fail past a strain: the bond leaves the bond count, the data file and the
// force, is counted in the drying rows, and the count survives a restart. Bad input is refused.
#include "drying_deck.h"
#include "drying_rows.h"
#include "lamella_deck.h"
#include "plantcell_model.h"
#include "plantcell_reference.h"
#include "plantcell_test.h"

#include "atom.h"
#include "bond.h"
#include "domain.h"
#include "force.h"

#include <cmath>
#include <cstdio>
#include <map>

using namespace PlantCellTest;
using namespace PlantCell;
using ::testing::HasSubstr;

namespace {

// the default link range: created gap + one wall spacing (um); seven cells of 96 wall particles
constexpr double LINK_RANGE = 10.703;

struct LinkInfo {
  long a, b;
  int mol_a, mol_b, type_a, type_b;
  double length;
};

}    // namespace

class Lamella : public DryingTest {
 protected:
  // every bond of `type` stored on this rank's atoms (serial tests: all of them)
  std::vector<LinkInfo> links(int type)
  {
    LAMMPS_NS::Atom *atom = lmp->atom;
    std::vector<LinkInfo> out;
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        if (atom->bond_type[i][m] != type) continue;
        const int j = lmp->domain->closest_image(i, atom->map(atom->bond_atom[i][m]));
        const double dx = atom->x[i][0] - atom->x[j][0], dy = atom->x[i][1] - atom->x[j][1];
        out.push_back({(long) atom->tag[i], (long) atom->tag[j], (int) atom->molecule[i],
                       (int) atom->molecule[j], atom->type[i], atom->type[j], std::hypot(dx, dy)});
      }
    return out;
  }
  // energy and force/r of bond `type` between atoms a and b (local indices) from single()
  double link_energy(int type, long a, long b, double &fforce)
  {
    LAMMPS_NS::Atom *atom = lmp->atom;
    const int i = atom->map((LAMMPS_NS::tagint) a);
    const int j = lmp->domain->closest_image(i, atom->map((LAMMPS_NS::tagint) b));
    const double dx = atom->x[i][0] - atom->x[j][0], dy = atom->x[i][1] - atom->x[j][1];
    return lmp->force->bond->single(type, dx * dx + dy * dy, i, j, fforce);
  }
};

TEST_F(Lamella, LinksJoinFacingWallsOfNeighbouringCellsAtTheirCreatedLength)
{
  if (nranks() > 1) GTEST_SKIP() << "serial: inspects every atom's bonds";
  command(lamella_deck("cluster", 300.0, "neighbor 1.0 bin") + "run 0 post no");
  const auto found = links(2);
  // 12 touching pairs of circular cells, 7 links each (the unit test counts them from the
  // geometry); each one once with newton_bond on
  EXPECT_EQ(found.size(), 84u);
  EXPECT_EQ(lmp->atom->nbonds, 7 * 96 + 84);
  std::map<std::pair<int, int>, int> per_pair;
  for (const auto &l : found) {
    EXPECT_NE(l.mol_a, l.mol_b);
    EXPECT_EQ(l.type_a, 2);
    EXPECT_EQ(l.type_b, 2);
    EXPECT_LE(l.length, LINK_RANGE + 1e-3);
    per_pair[{std::min(l.mol_a, l.mol_b), std::max(l.mol_a, l.mol_b)}]++;
    // at its created length a link carries no force
    double fforce = 1.0;
    EXPECT_NEAR(link_energy(2, l.a, l.b, fforce), 0.0, 1e-12);
    EXPECT_NEAR(fforce, 0.0, 1e-9);
  }
  EXPECT_EQ(per_pair.size(), 12u);
  for (const auto &kv : per_pair)
    EXPECT_EQ(kv.second, 7) << kv.first.first << "-" << kv.first.second;
}

TEST_F(Lamella, LinkSpringByHandAndUntouchedByTheDryingFactors)
{
  if (nranks() > 1) GTEST_SKIP() << "serial: inspects every atom's bonds";
  command(lamella_deck("cluster", 300.0, "neighbor 1.0 bin") + "run 0 post no");
  std::map<std::pair<long, long>, double> created;
  for (const auto &l : links(2)) created[{l.a, l.b}] = l.length;
  // pull cell 2 (at +x) 1.5 um further out; a drying stage shortens every wall bond by 20 %
  command("group moved molecule 2\ndisplace_atoms moved move 1.5 0.0 0.0 units box\nrun 0 post no");
  dynamic_cast<WallModel *>(lmp->force->bond)->set_rest_length_factor(0.8);
  dynamic_cast<WallModel *>(lmp->force->bond)->set_stiffness_factor(2.0);
  int stretched = 0;
  for (const auto &l : links(2)) {
    const double l0 = created.at({l.a, l.b});
    const double k = LAMELLA_MODULUS * LAMELLA_WIDTH * 100.0 / l0;    // E w T / l0 (nN/um)
    double fforce = 0.0;
    const double e = link_energy(2, l.a, l.b, fforce);
    EXPECT_NEAR(e, 0.5 * k * (l.length - l0) * (l.length - l0), 1e-9 * std::max(1.0, e));
    EXPECT_NEAR(fforce * l.length, -k * (l.length - l0), 1e-9 * k);
    if (l.length > l0 + 1e-6) stretched++;
  }
  EXPECT_EQ(stretched, 21);    // the links of cell 2 to the centre cell and to its two neighbours
  // the wall bonds do feel the factors: a ring bond at its created length now carries energy
  const auto ring = links(1);
  double fforce = 0.0;
  EXPECT_GT(link_energy(1, ring[0].a, ring[0].b, fforce), 1.0);
}

TEST_F(Lamella, LinksBreakPastTheirStrainAndLeaveTheBondCount)
{
  const double strain = 0.3;
  command(lamella_deck("cluster", 300.0, "neighbor 1.0 bin", "break " + std::to_string(strain)) +
          "run 0 post no");
  EXPECT_EQ(lmp->atom->nbonds, 7 * 96 + 84);
  // cell 2 (at +x) 3 um further out: its links to the centre cell stretch by about 3 um (strain
  // > 0.28 for every one of them), those to its two ring neighbours by 1.5 um
  std::map<std::pair<long, long>, double> created;
  if (nranks() == 1)
    for (const auto &l : links(2)) created[{l.a, l.b}] = l.length;
  command("group moved molecule 2\ndisplace_atoms moved move 3.0 0.0 0.0 units box");
  long expected = 0;
  if (nranks() == 1)
    for (const auto &l : links(2))
      if (l.length > (1.0 + strain) * created.at({l.a, l.b})) expected++;
  command("run 0 post no");
  auto *wall = dynamic_cast<WallModel *>(lmp->force->bond);
  const double broken = wall->broken_links();
  EXPECT_GT(broken, 0.0);
  if (nranks() == 1) EXPECT_EQ(broken, (double) expected);
  EXPECT_EQ(lmp->atom->nbonds, 7 * 96 + 84 - (long) broken);
  // a broken link stays broken when the cell comes back
  command("displace_atoms moved move -3.0 0.0 0.0 units box\nrun 0 post no");
  EXPECT_EQ(wall->broken_links(), broken);
  if (nranks() == 1) EXPECT_EQ((long) links(2).size(), 84 - (long) broken);

  // restart and data files keep the links that are left and the count
  command("write_restart lamella_test.restart\nwrite_data lamella_test.data");
  const std::string storage = ReferenceStore::fix_command(lmp.get());
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart lamella_test.restart\nrun 0 post no");
  EXPECT_EQ(dynamic_cast<WallModel *>(lmp->force->bond)->broken_links(), broken);
  EXPECT_EQ(lmp->atom->nbonds, 7 * 96 + 84 - (long) broken);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units micro\ndimension 2\natom_style hybrid angle sph\n" + storage +
          "\n"
          "bond_style plantcell/wall\nangle_style plantcell/bend\n"
          "pair_style plantcell/sph h 6.563 thickness 100.0\n"
          "read_data lamella_test.data fix PLANTCELL_REST NULL PLANTCELL_REST\n");
  EXPECT_EQ(lmp->atom->nbonds, 7 * 96 + 84 - (long) broken);
  if (rank() == 0) std::remove("lamella_test.restart"), std::remove("lamella_test.data");
}

// a capped drying schedule of the cohesive seven cells with breakable links, interrupted by a
// restart: the rows (with the broken count and the tissue columns) continue as without it
TEST_F(Lamella, DryingWithBreakingLinksRestartsIdentically)
{
  const std::string deck = lamella_deck("cluster", 300.0, drying_setup(), "break 0.45") +
      "group fluid type 1\n" + capped_fix("max_steps 300") + "\n";
  command(deck + "run 1000\nrun 100000");
  const auto straight = rows(4);
  // with break 0.45 no link breaks in the first three stages and 66 of 84 in the last (after the
  // restart at step 1000): the cells unzip, the cluster opens
  EXPECT_EQ(straight[2][BROKEN], 0.0);
  EXPECT_GT(straight[3][BROKEN], 0.0);
  EXPECT_LT(straight[3][BROKEN], 84.0);
  EXPECT_GT(straight[3][POROSITY], 0.0);

  auto first = std::unique_ptr<LAMMPS_NS::LAMMPS>(make_lammps(MPI_COMM_WORLD));
  run_commands(first.get(), deck + "run 1000\nwrite_restart lamella_drying.restart");
  first.reset();
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("read_restart lamella_drying.restart\nfix integrate all plantcell/integrate\n"
          "fix plane all enforce2d\n" +
          drying_setup() + "group fluid type 1\n" + capped_fix("max_steps 300") + "\nrun 100000");
  const auto resumed = rows(4);
  for (int s = 0; s < 4; s++)
    for (int c = 0; c < NCOL; c++)
      if (c != WALLTIME)
        EXPECT_NEAR(resumed[s][c], straight[s][c], 1e-6 * std::max(1.0, std::fabs(straight[s][c])))
            << "stage " << s + 1 << " column " << c + 1;
  if (rank() == 0) std::remove("lamella_drying.restart");
}

TEST_F(Lamella, BadInputIsRefusedWithAMessage)
{
  std::string deck = lamella_deck("cluster", 300.0, "neighbor 1.0 bin");
  // everything up to the scene
  const std::string head = deck.substr(0, deck.find("plantcell/create"));
  command(head);
  EXPECT_THAT(error_of("plantcell/create single lamella 2"),
              HasSubstr("keyword 'lamella' is for clusters and tissues only"));
  EXPECT_THAT(error_of("plantcell/create cluster lamella 3"),
              HasSubstr("lamella = 3 is not between 1 and 2"));
  EXPECT_THAT(error_of("plantcell/create cluster lamella 1"),
              HasSubstr("lamella = 1 is the wall's bond type"));
  EXPECT_THAT(error_of("plantcell/create cluster lamella_range 8.0"),
              HasSubstr("lamella_range needs lamella"));
  EXPECT_THAT(error_of("plantcell/create cluster lamella 2 lamella_range -1"),
              HasSubstr("lamella_range = -1 must be > 0"));
  command("plantcell/create cluster lamella 2\nbond_style plantcell/wall");
  EXPECT_THAT(error_of("bond_coeff 2 modulus 1e4 5.35 role glue"),
              HasSubstr("role 'glue' must be wall or lamella"));
  EXPECT_THAT(error_of("bond_coeff 2 modulus 1e4 5.35 role lamella break 0"),
              HasSubstr("break strain 0 must be > 0"));
  EXPECT_THAT(error_of("bond_coeff 2 modulus 1e4 5.35 break 0.5"),
              HasSubstr("break applies to 'role lamella' links only"));
}

TEST_F(Lamella, PeriodicTissueLinksAcrossTheBoundaryAndRefusesASmallBox)
{
  if (nranks() > 1) GTEST_SKIP() << "serial: inspects every atom's bonds";
  // a 4 x 4 periodic tissue at pitch 168.85 um: every cell has six neighbours, 3 x 16 pairs
  const double pitch = 168.85, lx = 4 * pitch, ly = 4 * pitch * std::sqrt(3.0) / 2;
  std::string deck =
      lamella_deck("tissue 4 4 periodic yes pitch 168.85", 300.0, "neighbor 1.0 bin");
  const std::string region =
      deck.substr(deck.find("region"), deck.find("\n", deck.find("region")) - deck.find("region"));
  deck.replace(deck.find(region), region.size(),
               "region box block 0 " + std::to_string(lx) + " 0 " + std::to_string(ly) +
                   " -0.5 0.5 units box");
  command(deck + "run 0 post no");
  std::map<std::pair<int, int>, int> per_pair;
  for (const auto &l : links(2)) {
    EXPECT_LE(l.length, LINK_RANGE + 1e-3);
    per_pair[{std::min(l.mol_a, l.mol_b), std::max(l.mol_a, l.mol_b)}]++;
  }
  EXPECT_EQ(per_pair.size(), 48u);
  for (const auto &kv : per_pair) EXPECT_EQ(kv.second, 7);

  // a 2 x 2 periodic tissue: a cell would meet its own image's neighbours twice
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  std::string small =
      lamella_deck("tissue 2 2 periodic yes pitch 168.85", 300.0, "neighbor 1.0 bin");
  small.replace(small.find(region), region.size(),
                "region box block 0 " + std::to_string(2 * pitch) + " 0 " +
                    std::to_string(2 * pitch * std::sqrt(3.0) / 2) + " -0.5 0.5 units box");
  EXPECT_THAT(error_of(small), HasSubstr("is too small for lamella links"));
}

// FN-SPH neighbourhoods (fix plantcell/fn) with lamella links that break: the same rows as the
// Verlet list (the links are bonds: FN keeps the pair list fixed, the bond list is LAMMPS's)
TEST_F(Lamella, FixedNeighbourhoodsGiveTheRowsOfTheVerletList)
{
  auto run = [&](const std::string &extra) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    command(lamella_deck("cluster", 300.0, drying_setup() + extra, "break 0.45") +
            "group fluid type 1\n" + capped_fix("max_steps 300") + "\nrun 100000");
    return rows(4);
  };
  const auto verlet = run("");
  const auto fn = run("fix fn all plantcell/fn rebuild auto\n");
  EXPECT_GT(verlet[3][BROKEN], 0.0);
  for (int s = 0; s < 4; s++)
    for (int c = 0; c < NCOL; c++)
      if (c != WALLTIME && c != DMIN)
        EXPECT_NEAR(fn[s][c], verlet[s][c], 1e-6 * std::max(1.0, std::fabs(verlet[s][c])))
            << "stage " << s + 1 << " column " << c + 1;
}

// the point of the lamella: joined cells shrink as one body, lone cells in place. Same capped
// schedule (300 steps a stage, not at equilibrium), with and without links: measured A/A0 0.865
// and 0.806, A_t/A_t0 0.950 and 1.000, porosity 0.218 and 0.315 at the last stage
TEST_F(Lamella, JoinedCellsShrinkAsOneBodyLoneCellsInPlace)
{
  const std::string tail = "group fluid type 1\n" + capped_fix("max_steps 300") + "\nrun 100000";
  command(lamella_deck("cluster", 300.0, drying_setup()) + tail);
  const auto joined = rows(4);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(scene_deck("cluster", 300.0, drying_setup()) + tail);
  const auto apart = rows(4);
  EXPECT_EQ(joined[0][TISSUE_AREA], 1.0);
  EXPECT_LT(joined[3][AREA], 0.9);
  EXPECT_LT(apart[3][AREA], 0.9);
  EXPECT_LT(joined[3][TISSUE_AREA], 0.97);
  EXPECT_NEAR(apart[3][TISSUE_AREA], 1.0, 0.005);
  // lone cells that shrink in place open the voids between them
  EXPECT_GT(apart[3][POROSITY], joined[3][POROSITY] + 0.05);
}
