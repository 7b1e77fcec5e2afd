// plantcell/create scenes (counts, topology, masses) and compute plantcell/cell metrics against
// analytic polygon values: circles, hexagons, an affinely stretched ring, a cell across periodic
// boundaries, leaks, newton_bond off and atom_style hybrid bond sph.
#include "plantcell_scene.h"
#include "plantcell_test.h"

#include "compute.h"
#include "plantcell_columns.h"
#include "force.h"

#include <cmath>

using namespace PlantCellTest;
using namespace PlantCell;
using ::testing::HasSubstr;
using C = PlantCell::CellCol;

namespace {

constexpr double D = 163.5;    // um

// box of half-width `half` (um) around the origin, periodic x y, types 1 fluid 2 wall
std::string box(double half, const std::string &style = "hybrid angle sph",
                const std::string &extra = "", int ntypes = 2)
{
  const std::string h = std::to_string(half);
  return "units micro\ndimension 2\natom_style " + style + "\nboundary p p p\n" + extra +
      "region box block -" + h + " " + h + " -" + h + " " + h + " -0.5 0.5 units box\n" +
      "create_box " + std::to_string(ntypes) + " box bond/types 1" + (style.find("angle") != std::string::npos ? " angle/types 1" : "") +
      "\n";
}

// zero pair style for the ghost cutoff, harmonic wall bonds K = 1000 nN/um, r0 = 5 um
const std::string forces = R"(pair_style zero 20.0
pair_coeff * *
bond_style harmonic
bond_coeff 1 1000.0 5.0
)";

// regular n-gon of equivalent diameter d: circumradius R, apothem a
struct Regular {
  int n;
  double d;
  double area() const { return 0.25 * M_PI * d * d; }
  double R() const { return std::sqrt(2.0 * area() / (n * std::sin(2.0 * M_PI / n))); }
  double perimeter() const { return 2.0 * n * R() * std::sin(M_PI / n); }
  double roundness() const { return (M_PI / n) / std::tan(M_PI / n); }
  double major() const { return 4.0 * R() * std::sqrt((2.0 + std::cos(2.0 * M_PI / n)) / 12.0); }
};

class SceneCell : public LammpsTest {
 protected:
  // row `cell` (1-based) of the per-cell array, current step
  std::vector<double> row(int cell)
  {
    auto c = lmp->modify->compute[lmp->modify->find_compute("c")];
    c->compute_array();
    return std::vector<double>(c->array[cell - 1], c->array[cell - 1] + c->size_array_cols);
  }
  double global(int k)
  {
    auto c = lmp->modify->compute[lmp->modify->find_compute("c")];
    c->compute_vector();
    return c->vector[k];
  }
  void check_regular(const std::vector<double> &r, const Regular &p)
  {
    EXPECT_NEAR(r[C::AREA], p.area(), 1e-10 * p.area());
    EXPECT_NEAR(r[C::PERIMETER], p.perimeter(), 1e-10 * p.perimeter());
    EXPECT_NEAR(r[C::DIAMETER], p.d, 1e-10 * p.d);
    EXPECT_NEAR(r[C::ROUNDNESS], p.roundness(), 1e-10);
    EXPECT_NEAR(r[C::ELONGATION], 1.0, 1e-7);
    EXPECT_NEAR(r[C::MAJOR_AXIS], p.major(), 1e-7 * p.major());
    EXPECT_NEAR(r[C::COMPACTNESS], p.d / p.major(), 1e-7);
    EXPECT_EQ(r[C::LEAKS], 0.0);
  }
};

}    // namespace


TEST_F(SceneCell, SingleCircleCountsTopologyMassesAndMetrics)
{
  command(box(150.0) + "plantcell/create single\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  auto *atom = lmp->atom;
  ASSERT_EQ(atom->natoms, 752);
  EXPECT_EQ(atom->nbonds, 96);
  EXPECT_EQ(atom->nangles, 96);
  int nwall = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    EXPECT_EQ(atom->molecule[i], 1);
    EXPECT_DOUBLE_EQ(atom->rho[i], 1.0);
    EXPECT_DOUBLE_EQ(atom->cv[i], 1.0);
    if (atom->type[i] != 2) continue;
    nwall++;
    // wall atoms 1..96 in ring order: bond to the next, angle centred here, 1-2 = both neighbors
    const LAMMPS_NS::tagint t = atom->tag[i], next = t % 96 + 1, prev = (t + 94) % 96 + 1;
    ASSERT_EQ(atom->num_bond[i], 1);
    EXPECT_EQ(atom->bond_atom[i][0], next);
    ASSERT_EQ(atom->num_angle[i], 1);
    EXPECT_EQ(atom->angle_atom1[i][0], prev);
    EXPECT_EQ(atom->angle_atom2[i][0], t);
    EXPECT_EQ(atom->angle_atom3[i][0], next);
    ASSERT_EQ(atom->nspecial[i][0], 2);
    EXPECT_EQ(atom->nspecial[i][1], 4);    // + the two second neighbors
  }
  EXPECT_EQ(nwall, 96);

  // masses: the fluid fills its region (the polygon inset by margin - d/2) at 1 pg/um^3 in a
  // 100 um slab; a wall particle carries rho l0 d T
  const WallPolygon w{CellShape::CIRCLE, 96, D};
  double d = 0.0;
  fluid_rings_for_count(w, 656, 0.0, 1.0, d);
  const double fluid_mass = w.inset_area(0.5 * d) * 100.0 / 656;
  EXPECT_NEAR(atom->mass[1], fluid_mass, 1e-9 * fluid_mass);
  EXPECT_NEAR(atom->mass[2], w.spacing() * d * 100.0, 1e-9 * atom->mass[2]);

  const auto r = row(1);
  check_regular(r, {96, D});
  EXPECT_EQ(r[C::NWALL], 96.0);
  EXPECT_EQ(r[C::NFLUID], 656.0);
  EXPECT_NEAR(r[C::FLUID_MASS], 656 * fluid_mass, 1e-9 * 656 * fluid_mass);
  EXPECT_NEAR(r[C::DENSITY], 1.0, 1e-15);
  EXPECT_NEAR(r[C::CENTROID_X], 0.0, 1e-9);
  EXPECT_NEAR(r[C::CENTROID_Y], 0.0, 1e-9);
  // harmonic wall bonds: tension 2 K (r - r0), stretch r/r0
  const double l0 = w.spacing();
  EXPECT_NEAR(r[C::BOND_LENGTH], l0, 1e-10);
  EXPECT_NEAR(r[C::STRETCH], l0 / 5.0, 1e-12);
  EXPECT_NEAR(r[C::BOND_FORCE], 2000.0 * (l0 - 5.0), 1e-8);
  // no plantcell/sph pair: no pressure, no theory
  EXPECT_EQ(r[C::PRESSURE], 0.0);
  EXPECT_EQ(r[C::FORCE_THEORY], 0.0);
  // global vector: one cell; every fluid particle has neighbors within 2h
  EXPECT_EQ(global(C::RING), 1.0);
  EXPECT_NEAR(global(C::AREA), r[C::AREA], 1e-12 * r[C::AREA]);
  EXPECT_EQ(global(C::NEIGH_NONE), 0.0);
  EXPECT_GE(global(C::NEIGH_MIN), 8.0);
  EXPECT_LE(global(C::NEIGH_MAX), 30.0);
  EXPECT_NEAR(global(C::NEIGH_AVE), 17.5, 2.5);
}

TEST_F(SceneCell, HexagonalCell)
{
  command(box(150.0) + "plantcell/create single shape hexagon\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  ASSERT_EQ(lmp->atom->natoms, 752);
  check_regular(row(1), {6, D});
  EXPECT_NEAR(row(1)[C::COMPACTNESS], 0.99619, 1e-5);
}

TEST_F(SceneCell, StretchedRingMatchesTheAffineEllipse)
{
  // x -> 1.2 x, y -> 0.9 y about the centre: the polygon inscribed in an ellipse
  const double sx = 1.2, sy = 0.9;
  command(box(150.0) + "plantcell/create single\n" + forces +
          "variable dx atom 0.2*x\nvariable dy atom -0.1*y\n"
          "displace_atoms all move v_dx v_dy 0.0 units box\n"
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  const Regular p{96, D};
  const double R = p.R();
  double perimeter = 0.0;
  for (int k = 0; k < 96; k++) {
    const double a0 = 2.0 * M_PI * k / 96, a1 = 2.0 * M_PI * (k + 1) / 96;
    perimeter += std::hypot(sx * R * (std::cos(a1) - std::cos(a0)), sy * R * (std::sin(a1) - std::sin(a0)));
  }
  const auto r = row(1);
  const double area = p.area() * sx * sy;
  EXPECT_NEAR(r[C::AREA], area, 1e-10 * area);
  EXPECT_NEAR(r[C::PERIMETER], perimeter, 1e-10 * perimeter);
  EXPECT_NEAR(r[C::ELONGATION], sx / sy, 1e-9);
  EXPECT_NEAR(r[C::MAJOR_AXIS], sx * p.major(), 1e-9 * p.major());
  EXPECT_NEAR(r[C::MINOR_AXIS], sy * p.major(), 1e-9 * p.major());
  EXPECT_NEAR(r[C::COMPACTNESS], std::sqrt(4.0 * area / M_PI) / (sx * p.major()), 1e-9);
  // and the ellipse of semi-axes sx R, sy R itself (Ramanujan), to the polygon's resolution
  const double A = sx * R, B = sy * R, h = std::pow((A - B) / (A + B), 2);
  EXPECT_NEAR(r[C::PERIMETER], M_PI * (A + B) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h))), 1e-3 * perimeter);
  EXPECT_NEAR(r[C::ROUNDNESS], 4 * M_PI * area / (perimeter * perimeter), 1e-10);
  EXPECT_EQ(r[C::LEAKS], 0.0);
}

TEST_F(SceneCell, CellAcrossPeriodicBoundariesHasTheSameMetrics)
{
  command(box(150.0) + "plantcell/create single\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  const auto centred = row(1);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  // centre 20 um from the x and y boundaries: the ring crosses both
  command(box(150.0) + "plantcell/create single center 130.0 -135.0\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  ASSERT_EQ(lmp->atom->natoms, 752);
  const auto across = row(1);
  for (int k : {C::AREA, C::PERIMETER, C::DIAMETER, C::ROUNDNESS, C::ELONGATION, C::COMPACTNESS,
                C::BOND_LENGTH, C::BOND_FORCE, C::NWALL, C::NFLUID, C::FLUID_MASS})
    EXPECT_NEAR(across[k], centred[k], 1e-10 * std::fabs(centred[k])) << "column " << k;
  EXPECT_EQ(across[C::LEAKS], 0.0);
  EXPECT_NEAR(across[C::CENTROID_X], 130.0, 1e-9);
  EXPECT_NEAR(across[C::CENTROID_Y], -135.0, 1e-9);
  // the atoms really were wrapped
  int wrapped = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++) wrapped += lmp->atom->x[i][0] < 0.0;
  EXPECT_GT(wrapped, 100);
}

TEST_F(SceneCell, LeaksAreCounted)
{
  command(box(150.0) + "plantcell/create single center 130.0 0.0\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  EXPECT_EQ(row(1)[C::LEAKS], 0.0);
  // atom 97 is the first fluid particle (outermost ring, at +x): just beyond the wall, across the
  // periodic boundary (the wall is at x = 130 + 81.7 - 300)
  command("set atom 97 x -86.0 y 0.0\nrun 0 post no");
  EXPECT_EQ(row(1)[C::LEAKS], 1.0);
  // far from every wall particle of its cell: the fallback test
  command("set atom 98 x 0.0 y 0.0 image 0 0 0\nrun 0 post no");
  EXPECT_EQ(row(1)[C::LEAKS], 2.0);
  // back inside, near the wall and deep inside
  command("set atom 97 x -95.0 y 0.0\nset atom 98 x 130.0 y 0.0 image 0 0 0\nrun 0 post no");
  EXPECT_EQ(row(1)[C::LEAKS], 0.0);
  EXPECT_EQ(global(C::LEAKS), 0.0);
}

TEST_F(SceneCell, ClusterUnitCellAndTissueCounts)
{
  command(box(1200.0, "hybrid angle sph", "", 4) + "plantcell/create cluster wall_type 3\n"
          "plantcell/create unitcell center 700 700 fluid_type 2 wall_type 4\n" + forces +
          "compute c all plantcell/cell h 6.5 fluid_type 1*2 wall_type 3*4\nrun 0 post no");
  auto *atom = lmp->atom;
  ASSERT_EQ(atom->natoms, 7 * 752 + 1980);
  EXPECT_EQ(atom->nbonds, 7 * 96 + 252);
  EXPECT_EQ(atom->nangles, 7 * 96 + 252);
  const auto centre = row(1);
  const WallPolygon w{CellShape::CIRCLE, 96, D};
  const double pitch = 2.0 * w.circumradius() + w.spacing();
  for (int c = 1; c <= 7; c++) {
    const auto r = row(c);
    check_regular(r, {96, D});
    if (c > 1)
      EXPECT_NEAR(std::hypot(r[C::CENTROID_X] - centre[C::CENTROID_X], r[C::CENTROID_Y] - centre[C::CENTROID_Y]),
                  pitch, 1e-9);
  }
  // the unit cell: 252 + 1728, seven times the area and the fluid mass of a single cell
  const auto u = row(8);
  EXPECT_EQ(u[C::NWALL], 252.0);
  EXPECT_EQ(u[C::NFLUID], 1728.0);
  check_regular(u, {252, std::sqrt(7.0) * D});
  EXPECT_NEAR(u[C::AREA], 7.0 * centre[C::AREA], 1e-9 * u[C::AREA]);
  EXPECT_NEAR(u[C::FLUID_MASS], 7.0 * centre[C::FLUID_MASS], 1e-9 * u[C::FLUID_MASS]);
  EXPECT_NEAR(global(C::RING), 8.0, 0.0);
}

TEST_F(SceneCell, LargerClustersOfCellsAndUnitCells)
{
  // two rings = 19 cells; the outer ring's cells are their ring number of pitches out or less
  command(box(1600.0, "hybrid angle sph", "", 4) + "plantcell/create cluster rings 2 wall_type 3\n"
          "plantcell/create cluster rings 0 cells unit center 1100 1100 fluid_type 2 "
          "wall_type 4\n" + forces +
          "compute c all plantcell/cell h 6.5 fluid_type 1*2 wall_type 3*4\nrun 0 post no");
  ASSERT_EQ(lmp->atom->natoms, 19 * 752 + 1980);
  EXPECT_EQ(lmp->atom->nbonds, 19 * 96 + 252);
  const WallPolygon w{CellShape::CIRCLE, 96, D};
  const double pitch = 2.0 * w.circumradius() + w.spacing();
  const auto centre = row(1);
  int second_ring = 0;
  for (int c = 1; c <= 19; c++) {
    const auto r = row(c);
    check_regular(r, {96, D});
    const double dist = std::hypot(r[C::CENTROID_X] - centre[C::CENTROID_X],
                                   r[C::CENTROID_Y] - centre[C::CENTROID_Y]);
    if (c > 7) {
      EXPECT_GT(dist, pitch * 1.5) << c;
      second_ring++;
    }
  }
  EXPECT_EQ(second_ring, 12);
  // a cluster of no rings of unit cells is the unit cell
  check_regular(row(20), {252, std::sqrt(7.0) * D});
  EXPECT_EQ(row(20)[C::NFLUID], 1728.0);
  EXPECT_THAT(error_of("plantcell/create single rings 2"), HasSubstr("'rings' is for clusters only"));
  EXPECT_THAT(error_of("plantcell/create cluster rings -1"), HasSubstr("rings = -1 must be"));
}

TEST_F(SceneCell, PeriodicTissue)
{
  // 6 x 4 cells at pitch 175 um fill a 1050 x 606.2 um periodic box
  const double pitch = 175.0, lx = 6 * pitch, ly = 4 * pitch * std::sqrt(3.0) / 2.0;
  command("units micro\ndimension 2\natom_style hybrid angle sph\nboundary p p p\n"
          "region box block 0 " + std::to_string(lx) + " 0 " + std::to_string(ly) +
          " -0.5 0.5 units box\ncreate_box 2 box bond/types 1 angle/types 1\n");
  EXPECT_THAT(error_of("plantcell/create tissue 6 4 periodic yes pitch 170.0"),
              HasSubstr("the box must be 1020 x 588.8972746"));
  command("plantcell/create tissue 6 4 periodic yes pitch " + std::to_string(pitch) + "\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  ASSERT_EQ(lmp->atom->natoms, 24 * 752);
  EXPECT_EQ(lmp->atom->nbonds, 24 * 96);
  for (int c = 1; c <= 24; c++) check_regular(row(c), {96, D});
  EXPECT_EQ(global(C::RING), 24.0);
  EXPECT_EQ(global(C::LEAKS), 0.0);
}

TEST_F(SceneCell, JitteredPeriodicTissueHasNoLeaks)
{
  // cells cut by the periodic boundary, fluid particles on it: the leak test must only use wall
  // edges whose both ends are near (a regression: a far closest image of a ring neighbor)
  const double pitch = 175.0, lx = 10 * pitch, ly = 8 * pitch * std::sqrt(3.0) / 2.0;
  command("units micro\ndimension 2\natom_style hybrid angle sph\nboundary p p p\n"
          "region box block 0 " + std::to_string(lx) + " 0 " + std::to_string(ly) +
          " -0.5 0.5 units box\ncreate_box 2 box bond/types 1 angle/types 1\n"
          "fix m all property/atom rmass ghost yes\n"
          "plantcell/create tissue 10 8 periodic yes pitch 175.0 jitter 0.05 2026\n" + forces +
          "compute c all plantcell/cell h 6.563\nrun 0 post no");
  EXPECT_EQ(global(C::RING), 80.0);
  EXPECT_EQ(global(C::LEAKS), 0.0);
  EXPECT_EQ(global(C::NEIGH_NONE), 0.0);
}

TEST_F(SceneCell, JitterNeedsPerAtomMassAndScalesCells)
{
  const std::string deck = box(700.0) + "fix m all property/atom rmass\n"
                           "plantcell/create tissue 3 3 jitter 0.1 4711\n" + forces +
                           "compute c all plantcell/cell h 6.5\nrun 0 post no";
  command(deck);
  ASSERT_EQ(lmp->atom->natoms, 9 * 752);
  double dmin = 1e300, dmax = 0.0;
  for (int c = 1; c <= 9; c++) {
    const auto r = row(c);
    dmin = std::min(dmin, r[C::DIAMETER]);
    dmax = std::max(dmax, r[C::DIAMETER]);
    EXPECT_GT(r[C::DIAMETER], 0.9 * D - 1e-9);
    EXPECT_LT(r[C::DIAMETER], 1.1 * D + 1e-9);
    // every particle mass scales with the cell's area
    const double s = r[C::DIAMETER] / D;
    const WallPolygon w{CellShape::CIRCLE, 96, D};
    double d = 0.0;
    fluid_rings_for_count(w, 656, 0.0, 1.0, d);
    EXPECT_NEAR(r[C::FLUID_MASS], s * s * w.inset_area(0.5 * d) * 100.0, 1e-8 * r[C::FLUID_MASS]);
    EXPECT_EQ(r[C::LEAKS], 0.0);
  }
  EXPECT_GT(dmax - dmin, 0.05 * D);
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command(box(700.0));
  EXPECT_THAT(error_of("plantcell/create tissue 3 3 jitter 0.1 4711"),
              HasSubstr("needs per-atom masses (fix property/atom rmass)"));
}

TEST_F(SceneCell, NewtonBondOffAndBondStyleGiveTheSameMetrics)
{
  command(box(150.0) + "plantcell/create single\n" + forces +
          "compute c all plantcell/cell h 6.5\nrun 0 post no");
  const auto reference = row(1);
  for (const std::string &variant : {std::string("newton on off\n"), std::string("")}) {
    lmp.reset(make_lammps(MPI_COMM_WORLD));
    const std::string style = variant.empty() ? "hybrid bond sph" : "hybrid angle sph";
    command(box(150.0, style, variant) + "plantcell/create single\n" + forces +
            "compute c all plantcell/cell h 6.5\nrun 0 post no");
    EXPECT_EQ(lmp->atom->nbonds, 96);
    EXPECT_EQ(lmp->atom->nangles, variant.empty() ? 0 : 96);
    const auto r = row(1);
    for (int k = 0; k < C::COUNT; k++)
      EXPECT_NEAR(r[k], reference[k], 1e-12 * std::max(1.0, std::fabs(reference[k]))) << style << variant << k;
  }
}

TEST_F(SceneCell, PressureAndWallForceTheoryFromTheFluidModel)
{
  // fluid 1 % over-dense with a linear EOS of K = 19 MPa: P = 190 kPa in every fluid particle;
  // h and T come from the pair style
  command(box(150.0) + "plantcell/create single\nspecial_bonds lj/coul 1.0 1.0 1.0\n"
          "pair_style plantcell/sph h 6.563 thickness 100.0 dt_check no\n"
          "pair_coeff 1 1 fluid 1.0 1.9e4\npair_coeff 2 2 wall 1.0 1.9e4\npair_coeff 1 2 viscosity 1.0\n"
          "bond_style harmonic\nbond_coeff 1 1000.0 5.0\n"
          "set type 1 sph/rho 1.01\ncompute c all plantcell/cell\nrun 0 post no");
  const auto r = row(1);
  EXPECT_NEAR(r[C::PRESSURE], 190.0, 1e-9);
  EXPECT_NEAR(r[C::DENSITY], 1.01, 1e-14);
  const double theory = 190.0 * 0.5 * D * 100.0;    // nN: P r T (the seed: 1.531 mN at 187 kPa)
  EXPECT_NEAR(r[C::FORCE_THEORY], theory, 1e-9 * theory);
  const double tension = 2000.0 * (WallPolygon{CellShape::CIRCLE, 96, D}.spacing() - 5.0);
  EXPECT_NEAR(r[C::CONSISTENCY], (tension - theory) / theory, 1e-9);
  EXPECT_NEAR(global(C::NEIGH_AVE), 17.66, 0.01);    // h from the pair: 2h = 13.126 um
}

TEST_F(SceneCell, BadInputIsAnError)
{
  command(box(150.0));
  EXPECT_THAT(error_of("plantcell/create blob"), HasSubstr("unknown scene 'blob'"));
  EXPECT_THAT(error_of("plantcell/create single colour red"), HasSubstr("unknown keyword 'colour'"));
  EXPECT_THAT(error_of("plantcell/create single shape hexagon wall 100"),
              HasSubstr("multiple of 6 wall particles (wall = 100)"));
  EXPECT_THAT(error_of("plantcell/create single diameter -3"), HasSubstr("diameter = -3 must be > 0"));
  EXPECT_THAT(error_of("plantcell/create single fluid 10 spacing 3"), HasSubstr("not both"));
  EXPECT_THAT(error_of("plantcell/create single wall_type 7"), HasSubstr("wall_type = 7 is not between 1 and 2"));
  EXPECT_THAT(error_of("plantcell/create cluster"), HasSubstr("does not fit the periodic box"));
  EXPECT_THAT(error_of("compute c all plantcell/cell h -1"), HasSubstr("h = -1 must be > 0"));
  command("plantcell/create single\n" + forces + "compute c all plantcell/cell");
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("needs the smoothing length h"));
  lmp.reset(make_lammps(MPI_COMM_WORLD));
  command("units micro\ndimension 2\natom_style hybrid angle sph\nboundary f f p\n"
          "region box block -100 100 -100 100 -0.5 0.5 units box\n"
          "create_box 2 box bond/types 1 angle/types 1");
  EXPECT_THAT(error_of("plantcell/create single center 30 0"), HasSubstr("but the box is"));
}
