/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.

   command plantcell/create: builds a single cell, the seven-cell cluster, the unit cell or a
   tissue (hexagonal packing of cells or of unit cells) inside the input script, after create_box.
   Every cell = a closed ring of wall particles joined by bonds (k,k+1) and angles (k-1,k,k+1)
   enclosing fluid particles; molecule ID = cell ID. Atom IDs follow from the scene alone (cell by
   cell, wall ring first in ring order, then the fluid), so they do not depend on the number of
   MPI ranks: each rank builds a contiguous block of cells and the atoms then migrate to their
   owners, as create_atoms does for molecules. Geometry: plantcell_scene.h.
------------------------------------------------------------------------- */

#include "command_plantcell_create.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "irregular.h"
#include "plantcell_compat.h"
#include "special.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace PlantCell;

namespace {

// the seed's single cell and unit cell (Hansani et al.): 96 + 656 and 252 + 1728 particles,
// turgid equivalent diameter 163.5 um; a unit cell stands for this many cells
constexpr int SINGLE_WALL = 96, SINGLE_FLUID = 656, UNIT_WALL = 252, UNIT_FLUID = 1728;
constexpr double SINGLE_DIAMETER = 163.5;
constexpr int CELLS_PER_UNIT = 7;

}    // namespace

/* ---------------------------------------------------------------------- */

PlantCellCreate::CellTemplate PlantCellCreate::make_template(CellShape shape, int nwall,
                                                             double diameter, int nfluid,
                                                             double spacing, double inset0,
                                                             double inset_per_spacing)
{
  CellTemplate t;
  t.wall = {shape, nwall, diameter};
  FluidRings rings;
  if (spacing > 0.0) {
    t.fluid_spacing = spacing;
    rings = fluid_rings(t.wall, spacing, inset0 + inset_per_spacing * spacing);
  } else
    rings = fluid_rings_for_count(t.wall, nfluid, inset0, inset_per_spacing, t.fluid_spacing);
  t.fluid_inset = inset0 + inset_per_spacing * t.fluid_spacing;
  if (rings.total() < 1)
    error->all(FLERR,
               "plantcell/create: no fluid particle fits in a cell of diameter {} with "
               "fluid spacing {} and wall margin {}",
               diameter, t.fluid_spacing, t.fluid_inset);
  if (nfluid > 0 && spacing <= 0.0 && rings.total() != nfluid)
    error->all(FLERR,
               "plantcell/create: cannot place {} fluid particles in a cell of diameter {} "
               "(got {})",
               nfluid, diameter, rings.total());
  t.wall_xy = wall_ring(t.wall);
  t.fluid_xy = fluid_positions(shape, rings);
  return t;
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::command(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "plantcell/create command before simulation box is defined");
  if (domain->dimension != 2)
    error->all(FLERR, "plantcell/create builds 2-D scenes: use dimension 2 (found {})",
               domain->dimension);
  if (domain->triclinic) error->all(FLERR, "plantcell/create needs an orthogonal box");
  if (atom->molecular != Atom::MOLECULAR || !atom->molecule_flag || !atom->avec->bonds_allow)
    error->all(FLERR,
               "plantcell/create needs molecule IDs and bonds: use atom_style "
               "hybrid angle sph (or hybrid bond sph)");
  if (!atom->tag_enable) error->all(FLERR, "plantcell/create needs atom IDs");
  if (narg < 1)
    error->all(FLERR,
               "Illegal plantcell/create command: expected 'plantcell/create single|cluster|"
               "unitcell|tissue Nx Ny [keyword value ...]'");

  MPI_Barrier(world);
  const double time_start = MPI_Wtime();

  // ---- scene and options

  enum { SINGLE, CLUSTER, UNITCELL, TISSUE } scene;
  int nx = 1, ny = 1, iarg = 1;
  if (strcmp(arg[0], "single") == 0)
    scene = SINGLE;
  else if (strcmp(arg[0], "cluster") == 0)
    scene = CLUSTER;
  else if (strcmp(arg[0], "unitcell") == 0)
    scene = UNITCELL;
  else if (strcmp(arg[0], "tissue") == 0) {
    scene = TISSUE;
    if (narg < 3) error->all(FLERR, "plantcell/create tissue: expected 'tissue Nx Ny'");
    nx = utils::inumeric(FLERR, arg[1], false, lmp);
    ny = utils::inumeric(FLERR, arg[2], false, lmp);
    if (nx < 1 || ny < 1)
      error->all(FLERR, "plantcell/create tissue: Nx = {} and Ny = {} must be >= 1", arg[1],
                 arg[2]);
    iarg = 3;
  } else
    error->all(FLERR, "plantcell/create: unknown scene '{}' (single, cluster, unitcell or tissue)",
               arg[0]);

  CellShape shape = CellShape::CIRCLE;
  double diameter = SINGLE_DIAMETER, spacing = -1.0, margin = 1.0, gap = -1.0, pitch = -1.0;
  double density = 1.0, wall_density = -1.0, thickness = 100.0, jitter = 0.0;
  int nwall = -1, nfluid = -1, jitter_seed = 0, rings = 1;
  int fluid_type = 1, wall_type = 2, bond_type = 1, angle_type = 1;
  bool unit_cells = scene == UNITCELL, periodic = false, want_angles = atom->avec->angles_allow;
  bool center_given = false;
  double center[2] = {0.5 * (domain->boxlo[0] + domain->boxhi[0]),
                      0.5 * (domain->boxlo[1] + domain->boxhi[1])};

  auto need = [&](int n) {
    if (iarg + n > narg) error->all(FLERR, "plantcell/create: missing value after '{}'", arg[iarg]);
  };
  auto positive = [&](const char *name, double v, const char *text) {
    if (v <= 0.0) error->all(FLERR, "plantcell/create: {} = {} must be > 0", name, text);
    return v;
  };
  auto type_in = [&](const char *name, const char *text, int ntypes) {
    const int t = utils::inumeric(FLERR, text, false, lmp);
    if (t < 1 || t > ntypes)
      error->all(FLERR, "plantcell/create: {} = {} is not between 1 and {}", name, text, ntypes);
    return t;
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "shape") {
      need(2);
      if (strcmp(arg[iarg + 1], "circle") == 0)
        shape = CellShape::CIRCLE;
      else if (strcmp(arg[iarg + 1], "hexagon") == 0)
        shape = CellShape::HEXAGON;
      else
        error->all(FLERR, "plantcell/create: unknown shape '{}' (circle or hexagon)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "diameter") {
      need(2);
      diameter =
          positive("diameter", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "wall") {
      need(2);
      nwall = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nwall < 6) error->all(FLERR, "plantcell/create: wall = {} must be >= 6", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "fluid") {
      need(2);
      nfluid = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nfluid < 1) error->all(FLERR, "plantcell/create: fluid = {} must be >= 1", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "spacing") {
      need(2);
      spacing =
          positive("spacing", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "margin") {
      need(2);
      margin = positive("margin", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "gap") {
      need(2);
      gap = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (gap < 0.0) error->all(FLERR, "plantcell/create: gap = {} must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "pitch") {
      need(2);
      pitch = positive("pitch", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "center") {
      need(3);
      center[0] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      center[1] = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      center_given = true;
      iarg += 3;
    } else if (key == "rings") {
      need(2);
      if (scene != CLUSTER)
        error->all(FLERR, "plantcell/create: keyword 'rings' is for clusters only");
      rings = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (rings < 0 || rings > 1000)
        error->all(FLERR, "plantcell/create: rings = {} must be between 0 and 1000", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "cells") {
      need(2);
      if (scene != TISSUE && scene != CLUSTER)
        error->all(FLERR, "plantcell/create: keyword 'cells' is for clusters and tissues only");
      if (strcmp(arg[iarg + 1], "single") == 0)
        unit_cells = false;
      else if (strcmp(arg[iarg + 1], "unit") == 0)
        unit_cells = true;
      else
        error->all(FLERR, "plantcell/create: cells = '{}' must be single or unit", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "periodic") {
      need(2);
      if (scene != TISSUE)
        error->all(FLERR, "plantcell/create: keyword 'periodic' is for tissues only");
      if (strcmp(arg[iarg + 1], "yes") == 0)
        periodic = true;
      else if (strcmp(arg[iarg + 1], "no") == 0)
        periodic = false;
      else
        error->all(FLERR, "plantcell/create: periodic = '{}' must be yes or no", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "fluid_type") {
      need(2);
      fluid_type = type_in("fluid_type", arg[iarg + 1], atom->ntypes);
      iarg += 2;
    } else if (key == "wall_type") {
      need(2);
      wall_type = type_in("wall_type", arg[iarg + 1], atom->ntypes);
      iarg += 2;
    } else if (key == "bond_type") {
      need(2);
      bond_type = type_in("bond_type", arg[iarg + 1], atom->nbondtypes);
      iarg += 2;
    } else if (key == "angle_type") {
      need(2);
      angle_type = type_in("angle_type", arg[iarg + 1], atom->nangletypes);
      iarg += 2;
    } else if (key == "angles") {
      need(2);
      if (strcmp(arg[iarg + 1], "yes") == 0)
        want_angles = true;
      else if (strcmp(arg[iarg + 1], "no") == 0)
        want_angles = false;
      else
        error->all(FLERR, "plantcell/create: angles = '{}' must be yes or no", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "density") {
      need(2);
      density =
          positive("density", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "wall_density") {
      need(2);
      wall_density =
          positive("wall_density", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "thickness") {
      need(2);
      thickness =
          positive("thickness", utils::numeric(FLERR, arg[iarg + 1], false, lmp), arg[iarg + 1]);
      iarg += 2;
    } else if (key == "jitter") {
      need(3);
      jitter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      jitter_seed = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (jitter < 0.0 || jitter >= 0.5)
        error->all(FLERR, "plantcell/create: jitter = {} must be in [0, 0.5)", arg[iarg + 1]);
      if (jitter_seed <= 0)
        error->all(FLERR, "plantcell/create: jitter seed = {} must be > 0", arg[iarg + 2]);
      iarg += 3;
    } else
      error->all(FLERR, "plantcell/create: unknown keyword '{}'", key);
  }
  if (wall_density <= 0.0) wall_density = density;
  if (spacing > 0.0 && nfluid > 0)
    error->all(FLERR, "plantcell/create: give either 'fluid' (count) or 'spacing', not both");
  if (want_angles && !atom->avec->angles_allow)
    error->all(FLERR, "plantcell/create: this atom style has no angles (use 'angles no')");
  if (atom->nbondtypes < 1)
    error->all(FLERR, "plantcell/create: no bond types: add 'bond/types 1' to create_box");
  if (want_angles && atom->nangletypes < 1)
    error->all(FLERR,
               "plantcell/create: no angle types: add 'angle/types 1' to create_box "
               "(or 'angles no')");
  if (fluid_type == wall_type)
    error->all(FLERR, "plantcell/create: fluid_type and wall_type must differ (both {})",
               fluid_type);
  if (jitter > 0.0 && !atom->rmass_flag)
    error->all(FLERR,
               "plantcell/create: jitter gives every cell its own particle masses: needs "
               "per-atom masses (fix property/atom rmass)");
  if (periodic && center_given)
    error->all(FLERR,
               "plantcell/create: a periodic tissue starts at the box corner; drop 'center'");

  // ---- the cell template: the seed's single cell, or the unit cell derived from it

  const int nwall_default = unit_cells ? UNIT_WALL : SINGLE_WALL;
  if (nwall < 0) nwall = nwall_default;
  if (shape == CellShape::HEXAGON && nwall % 6)
    error->all(FLERR,
               "plantcell/create: a hexagonal cell needs a multiple of 6 wall particles "
               "(wall = {})",
               nwall);
  CellTemplate cell;
  if (!unit_cells) {
    if (nfluid < 0 && spacing < 0.0) nfluid = SINGLE_FLUID;
    cell = make_template(shape, nwall, diameter, nfluid, spacing, 0.0, margin);
  } else {
    // the unit cell has the total polygon area AND the total fluid area (hence fluid mass) of
    // CELLS_PER_UNIT single cells: its fluid region is the single cell's scaled by sqrt(7)
    const CellTemplate single =
        make_template(shape, SINGLE_WALL, diameter, SINGLE_FLUID, -1.0, 0.0, margin);
    const double scale = std::sqrt((double) CELLS_PER_UNIT);
    const double fluid_edge_single =
        single.wall.apothem() - (single.fluid_inset - 0.5 * single.fluid_spacing);
    const WallPolygon unit_wall{shape, nwall, scale * diameter};
    const double strip =
        unit_wall.apothem() - scale * fluid_edge_single;    // wall line to fluid edge
    if (nfluid < 0 && spacing < 0.0) nfluid = UNIT_FLUID;
    cell = make_template(shape, nwall, scale * diameter, nfluid, spacing, strip, 0.5);
  }
  const double wall_spacing = cell.wall.spacing();
  const double fluid_area = cell.wall.inset_area(cell.fluid_inset - 0.5 * cell.fluid_spacing);
  const int nfluid_cell = (int) cell.fluid_xy.size();
  const int natoms_cell = nwall + nfluid_cell;
  // slab masses: the fluid fills its region at the given density; a wall particle carries the
  // mass of a wall-spacing x fluid-spacing patch (comparable to a fluid particle's, so that it
  // takes its share in the SPH sums of the fluid next to it)
  cell.fluid_mass = density * fluid_area * thickness / nfluid_cell;
  cell.wall_mass = wall_density * wall_spacing * cell.fluid_spacing * thickness;

  // ---- cell centres

  if (gap < 0.0) gap = wall_spacing;
  const double rmax = cell.wall.circumradius() * (1.0 + jitter);
  const double reach = cell.wall.contact_radius() * (1.0 + jitter);
  if (pitch < 0.0) pitch = 2.0 * reach + gap;
  if (scene == CLUSTER || scene == TISSUE) {
    if (pitch < 2.0 * reach)
      error->all(FLERR, "plantcell/create: pitch {} is less than a cell's width {}: cells overlap",
                 pitch, 2.0 * reach);
  }
  const int ncells = scene == CLUSTER ? hex_cluster_cells(rings) : nx * ny;
  std::vector<Vec2> centres(ncells);
  if (scene == CLUSTER)
    for (int c = 0; c < ncells; c++) centres[c] = cluster_centre(c, pitch);
  else
    for (int c = 0; c < ncells; c++) centres[c] = hex_packing_centre(c, nx, pitch);

  const double *lo = domain->boxlo, *hi = domain->boxhi, *len = domain->prd;
  const int periodicity[2] = {domain->xperiodic, domain->yperiodic};
  if (periodic) {
    if (!periodicity[0] || !periodicity[1])
      error->all(FLERR, "plantcell/create tissue periodic needs a box periodic in x and y");
    if (ny % 2)
      error->all(FLERR, "plantcell/create tissue periodic needs an even number of rows (Ny = {})",
                 ny);
    const Vec2 want = hex_packing_period(nx, ny, pitch);
    if (std::fabs(len[0] - want.x) > 1e-6 * want.x || std::fabs(len[1] - want.y) > 1e-6 * want.y)
      error->all(FLERR,
                 "plantcell/create tissue periodic: the box must be {:.10g} x {:.10g} "
                 "(Nx pitch x Ny pitch sqrt(3)/2 with pitch {:.10g}) but is {:.10g} x {:.10g}",
                 want.x, want.y, pitch, len[0], len[1]);
    for (auto &p : centres) {
      p.x += lo[0] + 0.5 * pitch;
      p.y += lo[1] + 0.25 * std::sqrt(3.0) * pitch;
    }
  } else {
    // centre the scene's bounding box on `center`; it must not leave a non-periodic box nor
    // overlap its own periodic image
    double bmin[2] = {1e300, 1e300}, bmax[2] = {-1e300, -1e300};
    for (const auto &p : centres) {
      bmin[0] = std::min(bmin[0], p.x), bmax[0] = std::max(bmax[0], p.x);
      bmin[1] = std::min(bmin[1], p.y), bmax[1] = std::max(bmax[1], p.y);
    }
    const double shift[2] = {center[0] - 0.5 * (bmin[0] + bmax[0]),
                             center[1] - 0.5 * (bmin[1] + bmax[1])};
    for (auto &p : centres) p.x += shift[0], p.y += shift[1];
    for (int d = 0; d < 2; d++) {
      const double smin = bmin[d] + shift[d] - rmax, smax = bmax[d] + shift[d] + rmax;
      if (periodicity[d]) {
        if (smax - smin + gap > len[d])
          error->all(FLERR,
                     "plantcell/create: the scene ({:.6g} wide in {}) does not fit the "
                     "periodic box length {:.6g} (with gap {:.6g})",
                     smax - smin, "xy"[d], len[d], gap);
      } else if (smin < lo[d] || smax > hi[d])
        error->all(FLERR,
                   "plantcell/create: the scene spans {:.6g} to {:.6g} in {} but the box is "
                   "{:.6g} to {:.6g}",
                   smin, smax, "xy"[d], lo[d], hi[d]);
    }
  }

  // ---- topology capacity: 1 bond and 1 angle per wall atom with newton_bond on, 2 and 3 off

  const int bonds_needed = force->newton_bond ? 1 : 2;
  const int angles_needed = want_angles ? (force->newton_bond ? 1 : 3) : 0;
  if (atom->natoms == 0) {
    // nothing to keep yet: size the topology arrays as read_data does
    if (atom->bond_per_atom < bonds_needed || atom->angle_per_atom < angles_needed) {
      atom->bond_per_atom = std::max(atom->bond_per_atom, bonds_needed);
      if (want_angles) atom->angle_per_atom = std::max(atom->angle_per_atom, angles_needed);
      atom->deallocate_topology();
      atom->avec->grow(atom->nmax);
    }
  } else if (atom->bond_per_atom < bonds_needed || atom->angle_per_atom < angles_needed)
    error->all(FLERR,
               "plantcell/create: adding cells to existing atoms needs {} bond(s) and {} "
               "angle(s) per atom: use create_box ... extra/bond/per/atom {} "
               "extra/angle/per/atom {}",
               bonds_needed, angles_needed, bonds_needed, angles_needed);

  // ---- first atom ID and cell ID of this scene

  tagint maxtag = 0, maxmol = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    maxtag = std::max(maxtag, atom->tag[i]);
    maxmol = std::max(maxmol, atom->molecule[i]);
  }
  tagint maxtag_all, maxmol_all;
  MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  MPI_Allreduce(&maxmol, &maxmol_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if ((double) maxtag_all + (double) ncells * natoms_cell >= (double) MAXTAGINT)
    error->all(FLERR, "plantcell/create: too many atoms for the atom ID type (-DLAMMPS_BIGBIG)");

  // ---- create this rank's block of cells

  atom->nghost = 0;
  atom->avec->clear_bonus();
  const int nlocal_previous = atom->nlocal;
  const int c_begin = (int) ((long) ncells * comm->me / comm->nprocs);
  const int c_end = (int) ((long) ncells * (comm->me + 1) / comm->nprocs);
  const double zmid = 0.5 * (domain->boxlo[2] + domain->boxhi[2]);
  // grow the per-atom arrays once, not DELTA atoms at a time (O(N) for thousands of cells)
  const bigint nlocal_final = nlocal_previous + (bigint) (c_end - c_begin) * natoms_cell;
  if (nlocal_final > MAXSMALLINT)
    PlantCellCompat::error_one(
        lmp, FLERR, fmt::format("plantcell/create: too many atoms on one rank ({})", nlocal_final));
  if (nlocal_final > atom->nmax) atom->avec->grow((int) nlocal_final);

  for (int c = c_begin; c < c_end; c++) {
    const double s = jitter_scale(jitter, jitter_seed, c);
    const tagint first = maxtag_all + (tagint) c * natoms_cell + 1;
    const tagint mol = maxmol_all + c + 1;
    for (int k = 0; k < natoms_cell; k++) {
      const bool wall = k < nwall;
      const Vec2 &r = wall ? cell.wall_xy[k] : cell.fluid_xy[k - nwall];
      double x[3] = {centres[c].x + s * r.x, centres[c].y + s * r.y, zmid};
      imageint image = ((imageint) IMGMAX << IMG2BITS) | ((imageint) IMGMAX << IMGBITS) | IMGMAX;
      domain->remap(x, image);
      atom->avec->create_atom(wall ? wall_type : fluid_type, x);
      const int n = atom->nlocal - 1;
      atom->tag[n] = first + k;
      atom->molecule[n] = mol;
      atom->image[n] = image;
      if (atom->rho_flag) atom->rho[n] = wall ? wall_density : density;
      if (atom->cv_flag) atom->cv[n] = 1.0;
      if (atom->rmass_flag) atom->rmass[n] = s * s * (wall ? cell.wall_mass : cell.fluid_mass);
      if (!wall) continue;
      // ring neighbours in ring order: k-1 and k+1 (cyclic)
      const tagint prev = first + (k + nwall - 1) % nwall, next = first + (k + 1) % nwall;
      atom->num_bond[n] = 0;
      atom->bond_type[n][atom->num_bond[n]] = bond_type;
      atom->bond_atom[n][atom->num_bond[n]++] = next;
      if (!force->newton_bond) {
        atom->bond_type[n][atom->num_bond[n]] = bond_type;
        atom->bond_atom[n][atom->num_bond[n]++] = prev;
      }
      if (want_angles) {
        // angle (k-1, k, k+1) lives on its centre atom; with newton_bond off also on both ends
        const tagint prev2 = first + (k + nwall - 2) % nwall, next2 = first + (k + 2) % nwall;
        const tagint angles[3][3] = {
            {prev, first + k, next}, {first + k, next, next2}, {prev2, prev, first + k}};
        atom->num_angle[n] = 0;
        for (int a = 0; a < angles_needed; a++) {
          const int m = atom->num_angle[n]++;
          atom->angle_type[n][m] = angle_type;
          atom->angle_atom1[n][m] = angles[a][0];
          atom->angle_atom2[n][m] = angles[a][1];
          atom->angle_atom3[n][m] = angles[a][2];
        }
      }
    }
  }

  // ---- bookkeeping as create_atoms does, then migrate the atoms to their owners

  atom->data_fix_compute_variable(nlocal_previous, atom->nlocal);
  const bigint natoms_previous = atom->natoms;
  bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint created = atom->natoms - natoms_previous;
  if (created != (bigint) ncells * natoms_cell)
    error->all(FLERR, "plantcell/create: created {} atoms instead of {}", created,
               (bigint) ncells * natoms_cell);
  atom->nbonds += (bigint) ncells * nwall;
  if (want_angles) atom->nangles += (bigint) ncells * nwall;
  atom->tag_check();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  domain->reset_box();
  Irregular irregular(lmp);
  irregular.migrate_atoms(1);

  // per-type masses when every cell shares them (no jitter)
  if (jitter == 0.0) {
    for (const auto &tm :
         {std::make_pair(fluid_type, cell.fluid_mass), std::make_pair(wall_type, cell.wall_mass)}) {
      if (atom->mass_setflag[tm.first] &&
          std::fabs(atom->mass[tm.first] - tm.second) > 1e-12 * tm.second && !atom->rmass_flag)
        error->all(FLERR, "plantcell/create: type {} already has mass {} but this scene needs {}",
                   tm.first, atom->mass[tm.first], tm.second);
      atom->set_mass(FLERR, tm.first, tm.second);
    }
  }

  // 1-2 and 1-3 neighbours of the wall rings
  Special special(lmp);
  special.build();

  MPI_Barrier(world);
  const double seconds = MPI_Wtime() - time_start;
  if (comm->me == 0) {
    utils::logmesg(
        lmp,
        "plantcell/create: {} cell(s) ({}), {} atoms, {} bonds, {} angles\n"
        "  per cell: {} wall + {} fluid particles, equivalent diameter {:.6g}\n"
        "  wall spacing {:.6g}, fluid spacing {:.6g}, wall-to-fluid margin {:.6g}, "
        "gap {:.6g}, pitch {:.6g}\n"
        "  particle mass: fluid {:.6g}, wall {:.6g} (density {:.6g}, wall density {:.6g}, "
        "thickness {:.6g}); cell fluid mass {:.6g}\n"
        "  atom IDs {}-{}, cell (molecule) IDs {}-{}\n"
        "  plantcell/create CPU = {:.3f} seconds\n",
        ncells, unit_cells ? "unit cells" : "cells", created, (bigint) ncells * nwall,
        want_angles ? (bigint) ncells * nwall : 0, nwall, nfluid_cell, cell.wall.diameter,
        wall_spacing, cell.fluid_spacing, cell.fluid_inset, gap, pitch, cell.fluid_mass,
        cell.wall_mass, density, wall_density, thickness, cell.fluid_mass * nfluid_cell,
        maxtag_all + 1, maxtag_all + created, maxmol_all + 1, maxmol_all + ncells, seconds);
  }
}
