/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   The output columns of compute plantcell/cell and fix plantcell/drying, each defined once:
   {id, name, unit, description}. The styles, their doc pages (checked by a test against these
   tables), the CSV header, the restart layout and the tests' readers all take them from here.
   New columns go at the end: existing column numbers never change.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_COLUMNS_H
#define LMP_PLANTCELL_COLUMNS_H

namespace PlantCell {

// how the cluster value (the global vector) of a per-cell column is formed
enum class Reduction {
  MEAN_RING,    // mean over the cells with a wall ring (>= 3 wall particles)
  SUM,          // sum over all cells
  MAX_FLUID,    // largest over the cells with fluid particles
  MIN_FLUID,    // smallest over the cells with fluid particles
  MEAN_FLUID    // mean over the fluid particles (each cell weighted by its fluid count)
};

struct ColumnInfo {
  const char *name;    // short name (CSV header)
  const char *unit;    // in LAMMPS terms (distance, pressure, ...), "" if dimensionless
  const char *description;
};

struct CellColumnInfo {
  ColumnInfo info;
  Reduction reduction;
};

// compute plantcell/cell: one row per cell (molecule ID); CellCol::AREA etc. (0-based)
struct CellCol {
  enum : int {
    AREA, PERIMETER, DIAMETER, ROUNDNESS, ELONGATION, COMPACTNESS, MAJOR_AXIS, MINOR_AXIS,
    CENTROID_X, CENTROID_Y, NWALL, NFLUID, FLUID_MASS, PRESSURE, DENSITY, STRETCH, BOND_LENGTH,
    BOND_FORCE, FORCE_THEORY, CONSISTENCY, LEAKS, RING, NEIGH_MAX, NEIGH_MIN, NEIGH_AVE,
    NEIGH_NONE, FLUID_FILL, COUNT
  };
};

constexpr CellColumnInfo CELL_COLUMNS[CellCol::COUNT] = {
    {{"area", "distance^2", "area A of the wall polygon"}, Reduction::MEAN_RING},
    {{"perimeter", "distance", "perimeter P of the wall polygon"}, Reduction::MEAN_RING},
    {{"diameter", "distance", "equivalent diameter D = sqrt(4 A / pi)"}, Reduction::MEAN_RING},
    {{"roundness", "", "roundness R = 4 pi A / P^2"}, Reduction::MEAN_RING},
    {{"elongation", "", "major over minor axis of the equal-second-moment ellipse"},
     Reduction::MEAN_RING},
    {{"compactness", "", "D over the major axis"}, Reduction::MEAN_RING},
    {{"major_axis", "distance", "major axis of the equal-second-moment ellipse"},
     Reduction::MEAN_RING},
    {{"minor_axis", "distance", "minor axis of the equal-second-moment ellipse"},
     Reduction::MEAN_RING},
    {{"centroid_x", "distance", "centroid x of the wall polygon (unwrapped)"},
     Reduction::MEAN_RING},
    {{"centroid_y", "distance", "centroid y of the wall polygon (unwrapped)"},
     Reduction::MEAN_RING},
    {{"nwall", "", "wall particles"}, Reduction::MEAN_RING},
    {{"nfluid", "", "fluid particles"}, Reduction::MEAN_RING},
    {{"fluid_mass", "mass", "fluid mass"}, Reduction::MEAN_RING},
    {{"pressure", "pressure", "mean fluid pressure"}, Reduction::MEAN_RING},
    {{"density", "mass/volume", "mean fluid density"}, Reduction::MEAN_RING},
    {{"stretch", "", "mean wall stretch ratio r/r0"}, Reduction::MEAN_RING},
    {{"bond_length", "distance", "mean wall bond length"}, Reduction::MEAN_RING},
    {{"bond_force", "force", "mean wall bond tension"}, Reduction::MEAN_RING},
    {{"force_theory", "force", "Laplace wall tension P D T / 2 of the mean fluid pressure"},
     Reduction::MEAN_RING},
    {{"consistency", "", "consistency error (bond_force - force_theory) / force_theory"},
     Reduction::MEAN_RING},
    {{"leaks", "", "fluid particles outside their own wall polygon"}, Reduction::SUM},
    {{"ring", "", "1 if the cell has a wall ring (>= 3 wall particles), else 0"}, Reduction::SUM},
    {{"neigh_max", "", "largest number of interactions of a fluid particle within 2h"},
     Reduction::MAX_FLUID},
    {{"neigh_min", "", "smallest number of interactions of a fluid particle within 2h"},
     Reduction::MIN_FLUID},
    {{"neigh_ave", "", "mean number of interactions of a fluid particle within 2h"},
     Reduction::MEAN_FLUID},
    {{"neigh_none", "", "fluid particles without interactions within 2h"}, Reduction::SUM},
    {{"fluid_fill", "",
      "fluid volume sum m/(rho T) over the cell area A (below 1 by the fluid-free margin at the wall)"},
     Reduction::MEAN_RING},
};

// fix plantcell/drying: one row per finished stage; StageCol::AREA_RATIO etc. (0-based)
struct StageCol {
  enum : int {
    STAGE, MOISTURE, AREA_RATIO, DIAMETER_RATIO, PERIMETER_RATIO, ROUNDNESS_RATIO, ELONGATION,
    COMPACTNESS, TURGOR, DENSITY, CONSISTENCY, LEAKS, MIN_DISTANCE, NEIGH_MAX, MASS_RATIO,
    THICKNESS, STEPS, CONVERGED, WALL_TIME, NEIGHBOR_LOAD, RESIDUAL, BROKEN,
    TISSUE_AREA_RATIO, POROSITY, AREA_SD, AREA_MIN, AREA_MAX, ROUNDNESS_SD, ROUNDNESS_MIN,
    ROUNDNESS_MAX, AREA_INNER, AREA_BOUNDARY, ROUNDNESS_INNER, ROUNDNESS_BOUNDARY,
    FLUID_AREA_RATIO, MARGIN, COUNT
  };
};

constexpr ColumnInfo STAGE_COLUMNS[StageCol::COUNT] = {
    {"stage", "", "stage number (1-based)"},
    {"x", "", "normalised moisture X/X0 of the schedule"},
    {"A/A0", "", "mean cell area over its fresh value"},
    {"D/D0", "", "mean equivalent diameter over its fresh value"},
    {"P/P0", "", "mean perimeter over its fresh value"},
    {"R/R0", "", "mean roundness over its fresh value"},
    {"elongation", "", "mean elongation"},
    {"compactness", "", "mean compactness"},
    {"turgor", "pressure", "gauge turgor: mean fluid pressure less the ambient (background) pressure"},
    {"density", "mass/volume", "mean fluid density"},
    {"consistency", "", "consistency error (F_bond - F_theory)/F_theory, F_theory = turgor D T / 2"},
    {"leaks", "", "fluid particles outside their own wall polygon (total)"},
    {"dmin/spacing", "",
     "smallest distance of two group atoms of one cell over sqrt(cell area per group particle)"},
    {"neigh_max", "", "largest number of interactions of a fluid particle within 2h"},
    {"mass/m0", "", "group mass over the fresh group mass"},
    {"thickness", "distance", "slab thickness T"},
    {"steps", "", "time steps of the stage"},
    {"converged", "", "1 if the stage converged, 0 if it ended at the step cap"},
    {"walltime", "s", "wall-clock time of the stage"},
    {"neighbor_load", "",
     "share of the wall tension carried by the other cells' forces (cell mean of their virial "
     "about the centroid over the perimeter, over F_theory)"},
    {"residual", "",
     "force residual: largest force on an atom over p T s (p the fluid's absolute pressure, s the "
     "particle spacing); 0 at a mechanical equilibrium"},
    {"broken", "", "middle-lamella links broken so far (bond_style plantcell/wall role lamella)"},
    {"A_t/A_t0", "",
     "bulk tissue area: area of the outline through the boundary cells' centroids over its fresh "
     "value (A/A0 without an outline)"},
    {"porosity", "", "intercellular void fraction inside the outline (0 without an outline)"},
    {"A/A0_sd", "", "standard deviation over the cells of each cell's area over its fresh area"},
    {"A/A0_min", "", "smallest cell area over its fresh area"},
    {"A/A0_max", "", "largest cell area over its fresh area"},
    {"R/R0_sd", "", "standard deviation over the cells of each cell's roundness over its fresh one"},
    {"R/R0_min", "", "smallest cell roundness over its fresh one"},
    {"R/R0_max", "", "largest cell roundness over its fresh one"},
    {"A/A0_inner", "", "mean over the inner cells (six neighbours) of the cell area ratio"},
    {"A/A0_boundary", "", "mean over the boundary cells of the cell area ratio (0: none)"},
    {"R/R0_inner", "", "mean over the inner cells of the cell roundness ratio"},
    {"R/R0_boundary", "", "mean over the boundary cells of the cell roundness ratio (0: none)"},
    {"Af/Af0", "",
     "mean fluid area (fluid volume sum m/(rho T) of a cell) over its fresh value"},
    {"margin", "distance",
     "mean fluid-free margin inside the wall polygon: (A - fluid area)/P over the cells"},
};

}    // namespace PlantCell

#endif
