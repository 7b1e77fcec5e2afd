// The middle-lamella links between facing walls (plantcell_lamella.h) and the tissue metrics
// (plantcell_tissue.h): neighbour search against brute force, link symmetry, closed forms of the
// outline area and porosity of hexagonal packings.
#include "plantcell_lamella.h"
#include "plantcell_scene.h"
#include "plantcell_tissue.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace PlantCell;

namespace {

std::vector<Vec2> shifted(const std::vector<Vec2> &ring, double dx, double dy)
{
  std::vector<Vec2> out(ring);
  for (auto &p : out) p.x += dx, p.y += dy;
  return out;
}

}    // namespace

TEST(Lamella, NeighbourCellsEqualBruteForce)
{
  // a 6 x 4 hexagonal packing, open and periodic
  const double pitch = 168.85;
  std::vector<Vec2> centres;
  for (int c = 0; c < 24; c++) centres.push_back(hex_packing_centre(c, 6, pitch));
  const Vec2 period = hex_packing_period(6, 4, pitch);
  for (bool periodic : {false, true}) {
    const Vec2 p = periodic ? period : Vec2{0.0, 0.0};
    const double reach = 1.1 * pitch;
    std::set<std::pair<int, int>> expected;
    for (int a = 0; a < 24; a++)
      for (int b = a + 1; b < 24; b++) {
        double dx = centres[b].x - centres[a].x, dy = centres[b].y - centres[a].y;
        if (periodic) dx -= p.x * std::round(dx / p.x), dy -= p.y * std::round(dy / p.y);
        if (dx * dx + dy * dy < reach * reach) expected.insert({a, b});
      }
    std::set<std::pair<int, int>> found;
    for (const auto &n : neighbour_cells(centres, reach, p)) {
      found.insert({n.first, n.second});
      // the shift brings the second cell to its image next to the first
      const double dx = centres[n.second].x + n.shift.x - centres[n.first].x;
      const double dy = centres[n.second].y + n.shift.y - centres[n.first].y;
      EXPECT_NEAR(std::hypot(dx, dy), pitch, 1e-9);
    }
    EXPECT_EQ(found, expected) << (periodic ? "periodic" : "open");
    // every cell of the periodic packing has six neighbours: 24 x 6 / 2 pairs; the open
    // packing: 5 per row x 4 rows along x, 2 x 6 - 1 between each of the 3 pairs of rows
    EXPECT_EQ((int) expected.size(), periodic ? 72 : 5 * 4 + 3 * 11);
  }
}

TEST(Lamella, LinksAreSymmetricWithinRangeAndCoverTheContact)
{
  const WallPolygon w{CellShape::CIRCLE, 96, 163.5};
  const auto ring = wall_ring(w);
  const double gap = w.spacing(), pitch = 2.0 * w.circumradius() + gap;
  const auto a = ring, b = shifted(ring, pitch, 0.0);
  const double range = gap + w.spacing();
  const auto ab = lamella_links(a, b, range), ba = lamella_links(b, a, range);
  // the same links whichever cell comes first
  std::set<std::pair<int, int>> from_a, from_b;
  for (const auto &l : ab) from_a.insert({l.a, l.b});
  for (const auto &l : ba) from_b.insert({l.b, l.a});
  EXPECT_EQ(from_a, from_b);
  for (const auto &l : ab) EXPECT_LE(std::hypot(a[l.a].x - b[l.b].x, a[l.a].y - b[l.b].y), range);
  // the facing particles: wall particle 0 of A (at +x) and 48 of B (at -x) are linked, and the
  // patch is symmetric about the centre line: separations g + R phi^2 <= range, phi = 2 pi k / 96
  EXPECT_TRUE(std::find(ab.begin(), ab.end(), LamellaLink{0, 48}) != ab.end());
  const double R = w.circumradius();
  int expected = 0;
  for (int k = -48; k < 48; k++) {
    const double phi = 2.0 * M_PI * k / 96;
    if (2.0 * R * (1.0 - std::cos(phi)) + gap <= range) expected++;
  }
  EXPECT_EQ((int) ab.size(), expected);
  // far apart: no link
  EXPECT_TRUE(lamella_links(a, shifted(ring, pitch + 2.0 * range, 0.0), range).empty());
}

TEST(Tissue, SevenCellOutlineAndPorosityClosedForms)
{
  const double pitch = 168.85, D = 163.5;
  std::vector<Vec2> centres;
  for (int c = 0; c < 7; c++) centres.push_back(cluster_centre(c, pitch));
  const std::vector<double> diameters(7, D), areas(7, 0.25 * M_PI * D * D);
  const TissueLayout layout = tissue_layout(centres, diameters);
  ASSERT_TRUE(layout.has_outline());
  EXPECT_EQ(layout.outline.size(), 6u);
  EXPECT_EQ(layout.inner[0], 1);
  for (int c = 1; c < 7; c++) EXPECT_EQ(layout.inner[c], 0);
  const TissueMeasure m = tissue_measure(layout, centres, areas);
  // the regular hexagon through the six centroids, and a third of each corner cell inside it
  EXPECT_NEAR(m.outline_area, 1.5 * std::sqrt(3.0) * pitch * pitch, 1e-9 * pitch * pitch);
  EXPECT_NEAR(m.cell_area, 3.0 * areas[0], 1e-9 * areas[0]);
  EXPECT_NEAR(m.porosity(), 1.0 - M_PI * D * D / (2.0 * std::sqrt(3.0) * pitch * pitch), 1e-12);
  // a uniform shrink by s scales the outline by s^2 and keeps the porosity
  std::vector<Vec2> shrunk(centres);
  for (auto &p : shrunk) p.x *= 0.9, p.y *= 0.9;
  std::vector<double> shrunk_areas(7, areas[0] * 0.81);
  const TissueMeasure s = tissue_measure(layout, shrunk, shrunk_areas);
  EXPECT_NEAR(s.outline_area / m.outline_area, 0.81, 1e-12);
  EXPECT_NEAR(s.porosity(), m.porosity(), 1e-12);
}

TEST(Tissue, RectangularPatchPorosityIsThePackingFraction)
{
  // in a large hexagonal packing of touching circles the outline's porosity tends to the
  // packing's void fraction 1 - pi / (2 sqrt 3) (reflex and convex corners counted by angle)
  const double pitch = 10.0, D = 10.0;
  const int nx = 12, ny = 12;
  std::vector<Vec2> centres;
  for (int c = 0; c < nx * ny; c++) centres.push_back(hex_packing_centre(c, nx, pitch));
  const std::vector<double> diameters(nx * ny, D), areas(nx * ny, 0.25 * M_PI * D * D);
  const TissueLayout layout = tissue_layout(centres, diameters);
  int inner = 0;
  for (char f : layout.inner) inner += f;
  EXPECT_EQ(inner, (nx - 2) * (ny - 2));
  const TissueMeasure m = tissue_measure(layout, centres, areas);
  EXPECT_NEAR(m.porosity(), 1.0 - M_PI / (2.0 * std::sqrt(3.0)), 1e-9);
}

TEST(Tissue, SingleCellHasNoOutline)
{
  const TissueLayout layout = tissue_layout({{0.0, 0.0}}, {163.5});
  EXPECT_FALSE(layout.has_outline());
  EXPECT_EQ(layout.inner[0], 1);
  EXPECT_EQ(tissue_measure(layout, {{0.0, 0.0}}, {1.0}).porosity(), 0.0);
}

TEST(Tissue, SpreadOfASample)
{
  const Spread s = spread({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(Tissue, PeriodicTissueSpansItsBoxAFreeClusterDoesNot)
{
  const double pitch = 168.85, D = 163.5;
  // a periodic 6 x 4 packing fills its box: in x its centroids reach over 5.5 of the period's 6
  // pitches, leaving a gap of half a pitch, less than 1.05 x its neighbour spacing (one pitch)
  std::vector<Vec2> packing;
  for (int c = 0; c < 24; c++) packing.push_back(hex_packing_centre(c, 6, pitch));
  const Vec2 period = hex_packing_period(6, 4, pitch);
  const std::vector<double> d24(24, D);
  auto box_of = [](bool periodic, double lx, double ly) {
    PeriodicBox box;
    box.periodic[0] = box.periodic[1] = periodic;
    box.length[0] = lx, box.length[1] = ly;
    return box;
  };
  EXPECT_TRUE(spans_periodic_box(packing, d24, box_of(true, period.x, period.y)));
  EXPECT_FALSE(spans_periodic_box(packing, d24, box_of(false, period.x, period.y)));
  // the layout of a periodic tissue has no outline, every cell inner
  const TissueLayout periodic_layout = tissue_layout(packing, d24, box_of(true, period.x, period.y));
  EXPECT_FALSE(periodic_layout.has_outline());
  for (int c = 0; c < 24; c++) EXPECT_EQ(periodic_layout.inner[c], 1);
  // the seven cells (3 pitches wide) in a periodic box of 4 pitches keep their outline; in one
  // of 3 pitches (the cells would touch their images) they span it
  std::vector<Vec2> cluster;
  for (int c = 0; c < 7; c++) cluster.push_back(cluster_centre(c, pitch));
  const std::vector<double> d7(7, D);
  EXPECT_FALSE(spans_periodic_box(cluster, d7, box_of(true, 4 * pitch, 4 * pitch)));
  EXPECT_TRUE(tissue_layout(cluster, d7, box_of(true, 4 * pitch, 4 * pitch)).has_outline());
  EXPECT_TRUE(spans_periodic_box(cluster, d7, box_of(true, 3 * pitch, 3 * pitch)));
  EXPECT_FALSE(spans_periodic_box({}, {}, box_of(true, 4 * pitch, 4 * pitch)));
  // the unit-cell tissue example: 19 unit cells (D = 432.58 um, pitch 437.97 um) in a box of
  // 2 x (2 pitches + 250 um), 68 um between the walls and their images: a free patch, with its
  // outline. A rule that reached NEIGHBOUR_REACH x D (541 um) across the 500 um gap took it for a
  // periodic tissue (porosity 0, every cell inner).
  const double unit_pitch = 437.97, unit_d = 432.58, unit_box = 2.0 * (2 * unit_pitch + 250.0);
  std::vector<Vec2> unit_patch;
  for (int c = 0; c < 19; c++) unit_patch.push_back(cluster_centre(c, unit_pitch));
  const std::vector<double> d19(19, unit_d);
  EXPECT_FALSE(spans_periodic_box(unit_patch, d19, box_of(true, unit_box, unit_box)));
  const TissueLayout unit_layout = tissue_layout(unit_patch, d19, box_of(true, unit_box, unit_box));
  EXPECT_EQ((int) unit_layout.outline.size(), 12);
  // the same patch in a box one pitch wider than its centroids' extent touches its images
  EXPECT_TRUE(spans_periodic_box(unit_patch, d19, box_of(true, 5 * unit_pitch, 5 * unit_pitch)));
  // a single cell: its diameter decides
  EXPECT_TRUE(spans_periodic_box({{0.0, 0.0}}, {D}, box_of(true, D, D)));
  EXPECT_FALSE(spans_periodic_box({{0.0, 0.0}}, {D}, box_of(true, 2 * D, 2 * D)));
}

TEST(Tissue, CellsInALineHaveNoOutline)
{
  // three cells in a row: every cell is a boundary cell, but their outline encloses no area
  const double pitch = 168.85, D = 163.5;
  const std::vector<Vec2> row = {{0.0, 0.0}, {pitch, 1e-9}, {2 * pitch, 0.0}};
  const std::vector<double> diameters(3, D), areas(3, 0.25 * M_PI * D * D);
  const TissueLayout layout = tissue_layout(row, diameters);
  EXPECT_FALSE(layout.has_outline());
  for (int c = 0; c < 3; c++) EXPECT_EQ(layout.inner[c], 1);
  EXPECT_EQ(tissue_measure(layout, row, areas).outline_area, 0.0);
  // a triangle of three touching cells keeps its outline
  const std::vector<Vec2> triangle = {{0.0, 0.0}, {pitch, 0.0}, {0.5 * pitch, 0.866 * pitch}};
  EXPECT_TRUE(tissue_layout(triangle, diameters).has_outline());
}
