/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.

   command plantcell/create: builds a single cell, the seven-cell cluster, the unit cell or a
   tissue (hexagonal packing of cells or of unit cells) inside the input script, after create_box.
   Every cell = a closed ring of wall particles joined by bonds (k,k+1) and angles (k-1,k,k+1)
   enclosing fluid particles; molecule ID = cell ID. Atom IDs follow from the scene alone (cell by
   cell, wall ring first in ring order, then the fluid), so they do not depend on the number of
   MPI ranks: each rank builds a contiguous block of cells and the atoms then migrate to their
   owners, as create_atoms does for molecules. Geometry: plantcell_scene.h.

   command() runs one pass per job, in order; the Scene that layout_scene() returns carries what
   the later passes need: the cell template, each cell's centre and jitter factor, its IDs.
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
#include "plantcell_lamella.h"
#include "plantcell_model.h"
#include "special.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace PlantCell;

namespace {

// `value` = the choice that `word` names; false if it names none of them
template <typename T>
bool choose(const char *word, std::initializer_list<std::pair<const char *, T>> choices, T &value)
{
  for (const auto &choice : choices)
    if (strcmp(word, choice.first) == 0) {
      value = choice.second;
      return true;
    }
  return false;
}

}    // namespace

/* ---------------------------------------------------------------------- */

void PlantCellCreate::command(int narg, char **arg)
{
  check_box_and_atom_style();
  MPI_Barrier(world);
  const double time_start = MPI_Wtime();

  const Options options = parse_options(narg, arg);
  Scene scene = layout_scene(options);
  assign_ids(scene);
  const Lamella lamella = find_lamella(options, scene);
  reserve_topology(options, lamella.per_atom);

  // each rank creates its block of cells with their topology; the atoms stay on this rank, at
  // local indices nlocal_previous onwards, until register_atoms migrates them to their owners
  const int nlocal_previous = atom->nlocal;
  create_cells(options, scene, lamella);
  register_atoms(options, scene, lamella, nlocal_previous);

  // per-type masses when every cell shares them (no jitter)
  if (options.jitter == 0.0) set_type_masses(options, scene.cell);
  // 1-2 and 1-3 neighbours of the wall rings
  Special special(lmp);
  special.build();

  MPI_Barrier(world);
  print_summary(options, scene, lamella, MPI_Wtime() - time_start);
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::check_box_and_atom_style()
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
}

/* ----------------------------------------------------------------------
   options: the scene word (tissue: Nx Ny), the keywords, their consistency
------------------------------------------------------------------------- */

PlantCellCreate::Options PlantCellCreate::parse_options(int narg, char **arg)
{
  if (narg < 1)
    error->all(FLERR,
               "Illegal plantcell/create command: expected 'plantcell/create single|cluster|"
               "unitcell|tissue Nx Ny [keyword value ...]'");
  Options opt;
  if (!choose(arg[0],
              {{"single", SceneKind::SINGLE},
               {"cluster", SceneKind::CLUSTER},
               {"unitcell", SceneKind::UNITCELL},
               {"tissue", SceneKind::TISSUE}},
              opt.scene))
    error->all(FLERR, "plantcell/create: unknown scene '{}' (single, cluster, unitcell or tissue)",
               arg[0]);
  int iarg = 1;
  if (opt.scene == SceneKind::TISSUE) {
    if (narg < 3) error->all(FLERR, "plantcell/create tissue: expected 'tissue Nx Ny'");
    opt.nx = utils::inumeric(FLERR, arg[1], false, lmp);
    opt.ny = utils::inumeric(FLERR, arg[2], false, lmp);
    if (opt.nx < 1 || opt.ny < 1)
      error->all(FLERR, "plantcell/create tissue: Nx = {} and Ny = {} must be >= 1", arg[1],
                 arg[2]);
    iarg = 3;
  }

  // the defaults that depend on the scene, the atom style or the box
  opt.unit_cells = opt.scene == SceneKind::UNITCELL;
  opt.angles = atom->avec->angles_allow;
  opt.center = {0.5 * (domain->boxlo[0] + domain->boxhi[0]),
                0.5 * (domain->boxlo[1] + domain->boxhi[1])};
  parse_keywords(opt, iarg, narg, arg);
  apply_fluid_model(opt);
  if (opt.wall_density <= 0.0) opt.wall_density = opt.density;
  check_options(opt);
  return opt;
}

/* ----------------------------------------------------------------------
   pair_style plantcell/sph owns the slab thickness and the type roles: the scene takes them
   from it (given ones must agree) and its turgid density from its equation of state; without
   it, the keywords or 100, types 1 (fluid) and 2 (wall)
------------------------------------------------------------------------- */

void PlantCellCreate::apply_fluid_model(Options &opt)
{
  const FluidModel *fluid = find_fluid_model(lmp);
  if (opt.turgor >= 0.0 && opt.density > 0.0)
    error->all(FLERR, "plantcell/create: give the density or the turgor, not both");
  if (!fluid) {
    if (opt.turgor >= 0.0)
      error->all(FLERR,
                 "plantcell/create: turgor needs pair_style plantcell/sph defined before (its "
                 "equation of state gives the density)");
    if (opt.thickness < 0.0) opt.thickness = 100.0;
    if (opt.fluid_type < 0) opt.fluid_type = 1;
    if (opt.wall_type < 0) opt.wall_type = 2;
    if (opt.density < 0.0) opt.density = 1.0;
    return;
  }
  if (opt.thickness > 0.0)
    check_owned(lmp, "plantcell/create", "thickness", opt.thickness, fluid->given_thickness());
  opt.thickness = fluid->slab_thickness();
  // the type of a role: the given one must have it; else the only type that has it
  auto type_of = [&](int &type, Role role, const char *keyword) {
    const char *name = role == FLUID ? "fluid" : "wall";
    if (type > 0) {
      if (fluid->role(type) != role)
        error->all(FLERR,
                   "plantcell/create: {} = {} is not a {} type of pair_style plantcell/sph "
                   "(pair_coeff)",
                   keyword, type, name);
      return;
    }
    for (int t = 1; t <= atom->ntypes; t++)
      if (fluid->role(t) == role) {
        if (type > 0)
          error->all(FLERR,
                     "plantcell/create: types {} and {} are both {} types of pair_style "
                     "plantcell/sph: choose one with {}",
                     type, t, name, keyword);
        type = t;
      }
    if (type < 0)
      error->all(FLERR,
                 "plantcell/create: pair_style plantcell/sph has no {} type (pair_coeff I I {} "
                 "rho0 K)",
                 name, name);
  };
  type_of(opt.fluid_type, FLUID, "fluid_type");
  type_of(opt.wall_type, WALL, "wall_type");
  if (opt.turgor >= 0.0) opt.density = fluid->density_at_turgor(opt.fluid_type, opt.turgor);
  if (opt.density < 0.0) opt.density = 1.0;
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::parse_keywords(Options &opt, int iarg, int narg, char **arg)
{
  while (iarg < narg) {
    const std::string key = arg[iarg];
    // the keyword's n values: checks that they are there and moves iarg past them
    auto values = [&](int n) {
      if (iarg + n >= narg) error->all(FLERR, "plantcell/create: missing value after '{}'", key);
      char **v = arg + iarg + 1;
      iarg += 1 + n;
      return v;
    };
    auto value = [&]() {
      return values(1)[0];
    };
    auto positive = [&](const char *text) {
      const double v = utils::numeric(FLERR, text, false, lmp);
      if (v <= 0.0) error->all(FLERR, "plantcell/create: {} = {} must be > 0", key, text);
      return v;
    };
    auto type_in = [&](const char *text, int ntypes) {
      const int t = utils::inumeric(FLERR, text, false, lmp);
      if (t < 1 || t > ntypes)
        error->all(FLERR, "plantcell/create: {} = {} is not between 1 and {}", key, text, ntypes);
      return t;
    };

    if (key == "shape") {
      const char *v = value();
      if (!choose(v, {{"circle", CellShape::CIRCLE}, {"hexagon", CellShape::HEXAGON}}, opt.shape))
        error->all(FLERR, "plantcell/create: unknown shape '{}' (circle or hexagon)", v);
    } else if (key == "diameter") {
      opt.diameter = positive(value());
    } else if (key == "wall") {
      const char *v = value();
      opt.nwall = utils::inumeric(FLERR, v, false, lmp);
      if (opt.nwall < 6) error->all(FLERR, "plantcell/create: wall = {} must be >= 6", v);
    } else if (key == "fluid") {
      const char *v = value();
      opt.nfluid = utils::inumeric(FLERR, v, false, lmp);
      if (opt.nfluid < 1) error->all(FLERR, "plantcell/create: fluid = {} must be >= 1", v);
    } else if (key == "spacing") {
      opt.spacing = positive(value());
    } else if (key == "margin") {
      opt.margin = positive(value());
    } else if (key == "gap") {
      const char *v = value();
      opt.gap = utils::numeric(FLERR, v, false, lmp);
      if (opt.gap < 0.0) error->all(FLERR, "plantcell/create: gap = {} must be >= 0", v);
    } else if (key == "pitch") {
      opt.pitch = positive(value());
    } else if (key == "center") {
      char **v = values(2);
      opt.center = {utils::numeric(FLERR, v[0], false, lmp),
                    utils::numeric(FLERR, v[1], false, lmp)};
      opt.center_given = true;
    } else if (key == "rings") {
      const char *v = value();
      if (opt.scene != SceneKind::CLUSTER)
        error->all(FLERR, "plantcell/create: keyword 'rings' is for clusters only");
      opt.rings = utils::inumeric(FLERR, v, false, lmp);
      if (opt.rings < 0 || opt.rings > 1000)
        error->all(FLERR, "plantcell/create: rings = {} must be between 0 and 1000", v);
    } else if (key == "cells") {
      const char *v = value();
      if (opt.scene != SceneKind::TISSUE && opt.scene != SceneKind::CLUSTER)
        error->all(FLERR, "plantcell/create: keyword 'cells' is for clusters and tissues only");
      if (!choose(v, {{"single", false}, {"unit", true}}, opt.unit_cells))
        error->all(FLERR, "plantcell/create: cells = '{}' must be single or unit", v);
    } else if (key == "periodic") {
      const char *v = value();
      if (opt.scene != SceneKind::TISSUE)
        error->all(FLERR, "plantcell/create: keyword 'periodic' is for tissues only");
      if (!choose(v, {{"yes", true}, {"no", false}}, opt.periodic))
        error->all(FLERR, "plantcell/create: periodic = '{}' must be yes or no", v);
    } else if (key == "fluid_type") {
      opt.fluid_type = type_in(value(), atom->ntypes);
    } else if (key == "wall_type") {
      opt.wall_type = type_in(value(), atom->ntypes);
    } else if (key == "bond_type") {
      opt.bond_type = type_in(value(), atom->nbondtypes);
    } else if (key == "lamella") {
      if (opt.scene != SceneKind::TISSUE && opt.scene != SceneKind::CLUSTER)
        error->all(FLERR, "plantcell/create: keyword 'lamella' is for clusters and tissues only");
      opt.lamella_type = type_in(value(), atom->nbondtypes);
    } else if (key == "lamella_range") {
      opt.lamella_range = positive(value());
    } else if (key == "angle_type") {
      opt.angle_type = type_in(value(), atom->nangletypes);
    } else if (key == "angles") {
      const char *v = value();
      if (!choose(v, {{"yes", true}, {"no", false}}, opt.angles))
        error->all(FLERR, "plantcell/create: angles = '{}' must be yes or no", v);
    } else if (key == "density") {
      opt.density = positive(value());
    } else if (key == "wall_density") {
      opt.wall_density = positive(value());
    } else if (key == "thickness") {
      opt.thickness = positive(value());
    } else if (key == "turgor") {
      const char *v = value();
      opt.turgor = utils::numeric(FLERR, v, false, lmp);
      if (opt.turgor < 0.0) error->all(FLERR, "plantcell/create: turgor = {} must be >= 0", v);
    } else if (key == "resolution") {
      opt.resolution = positive(value());
    } else if (key == "jitter") {
      char **v = values(2);
      opt.jitter = utils::numeric(FLERR, v[0], false, lmp);
      opt.jitter_seed = utils::inumeric(FLERR, v[1], false, lmp);
      if (opt.jitter < 0.0 || opt.jitter >= 0.5)
        error->all(FLERR, "plantcell/create: jitter = {} must be in [0, 0.5)", v[0]);
      if (opt.jitter_seed <= 0)
        error->all(FLERR, "plantcell/create: jitter seed = {} must be > 0", v[1]);
    } else
      error->all(FLERR, "plantcell/create: unknown keyword '{}'", key);
  }
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::check_options(const Options &opt)
{
  if (opt.spacing > 0.0 && opt.nfluid > 0)
    error->all(FLERR, "plantcell/create: give either 'fluid' (count) or 'spacing', not both");
  if (opt.angles && !atom->avec->angles_allow)
    error->all(FLERR, "plantcell/create: this atom style has no angles (use 'angles no')");
  if (atom->nbondtypes < 1)
    error->all(FLERR, "plantcell/create: no bond types: add 'bond/types 1' to create_box");
  if (opt.angles && atom->nangletypes < 1)
    error->all(FLERR,
               "plantcell/create: no angle types: add 'angle/types 1' to create_box "
               "(or 'angles no')");
  if (opt.lamella_type == opt.bond_type)
    error->all(FLERR,
               "plantcell/create: lamella = {} is the wall's bond type: the links need a bond "
               "type of their own (create_box ... bond/types 2)",
               opt.lamella_type);
  if (opt.lamella_range > 0.0 && opt.lamella_type < 0)
    error->all(FLERR, "plantcell/create: lamella_range needs lamella (the links' bond type)");
  if (opt.fluid_type == opt.wall_type)
    error->all(FLERR, "plantcell/create: fluid_type and wall_type must differ (both {})",
               opt.fluid_type);
  if (opt.jitter > 0.0 && !atom->rmass_flag)
    error->all(FLERR,
               "plantcell/create: jitter gives every cell its own particle masses: needs "
               "per-atom masses (fix property/atom rmass)");
  if (opt.periodic && opt.center_given)
    error->all(FLERR,
               "plantcell/create: a periodic tissue starts at the box corner; drop 'center'");
}

/* ----------------------------------------------------------------------
   the cell template: the seed's single cell, or the unit cell derived from it
------------------------------------------------------------------------- */

PlantCellCreate::CellTemplate PlantCellCreate::cell_template(const Options &opt)
{
  // resolution f: every particle spacing x f
  const double f = opt.resolution;
  const int nwall =
      (int) std::lround((opt.nwall < 0 ? (opt.unit_cells ? UNIT_WALL : SINGLE_WALL) : opt.nwall) / f);
  const int nfluid_given = opt.nfluid < 0 ? -1 : (int) std::lround(opt.nfluid / (f * f));
  const double spacing = opt.spacing > 0.0 ? f * opt.spacing : opt.spacing;
  if (opt.shape == CellShape::HEXAGON && nwall % 6)
    error->all(FLERR,
               "plantcell/create: a hexagonal cell needs a multiple of 6 wall particles "
               "(wall = {})",
               nwall);
  // neither a fluid count nor a spacing given: the seed's count
  const bool seed_count = opt.nfluid < 0 && opt.spacing < 0.0;
  CellTemplate cell;
  if (!opt.unit_cells) {
    cell = make_template(opt.shape, nwall, opt.diameter,
                         seed_count ? (int) std::lround(SINGLE_FLUID / (f * f)) : nfluid_given,
                         spacing, 0.0, opt.margin);
  } else {
    // the unit cell has the total polygon area AND the total fluid area (hence fluid mass) of
    // CELLS_PER_UNIT single cells: its fluid region is the single cell's scaled by sqrt(7)
    const CellTemplate single =
        make_template(opt.shape, SINGLE_WALL, opt.diameter, SINGLE_FLUID, -1.0, 0.0, opt.margin);
    const double scale = std::sqrt((double) CELLS_PER_UNIT);
    const double fluid_edge_single =
        single.wall.apothem() - (single.fluid_inset - 0.5 * single.fluid_spacing);
    const WallPolygon unit_wall{opt.shape, nwall, scale * opt.diameter};
    const double strip =
        unit_wall.apothem() - scale * fluid_edge_single;    // wall line to fluid edge
    cell = make_template(opt.shape, nwall, scale * opt.diameter,
                         seed_count ? (int) std::lround(UNIT_FLUID / (f * f)) : nfluid_given,
                         spacing, strip, 0.5);
  }
  // slab masses: the fluid fills its region at the given density; a wall particle carries the
  // mass of a wall-spacing x fluid-spacing patch (comparable to a fluid particle's, so that it
  // takes its share in the SPH sums of the fluid next to it)
  const double fluid_area = cell.wall.inset_area(cell.fluid_inset - 0.5 * cell.fluid_spacing);
  cell.fluid_mass = opt.density * fluid_area * opt.thickness / (int) cell.fluid_xy.size();
  cell.wall_mass = opt.wall_density * cell.wall.spacing() * cell.fluid_spacing * opt.thickness;
  return cell;
}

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

/* ----------------------------------------------------------------------
   the scene: cell template, spacing between cells, centres in the box, size of each cell
------------------------------------------------------------------------- */

PlantCellCreate::Scene PlantCellCreate::layout_scene(const Options &opt)
{
  Scene scene;
  scene.cell = cell_template(opt);
  scene.gap = opt.gap < 0.0 ? scene.cell.wall.spacing() : opt.gap;
  const double max_scale = 1.0 + opt.jitter;
  scene.max_radius = scene.cell.wall.circumradius() * max_scale;
  const double contact_radius = scene.cell.wall.contact_radius() * max_scale;
  scene.pitch = opt.pitch < 0.0 ? 2.0 * contact_radius + scene.gap : opt.pitch;
  if ((opt.scene == SceneKind::CLUSTER || opt.scene == SceneKind::TISSUE) &&
      scene.pitch < 2.0 * contact_radius)
    error->all(FLERR, "plantcell/create: pitch {} is less than a cell's width {}: cells overlap",
               scene.pitch, 2.0 * contact_radius);

  scene.centres = cell_centres(opt, scene.pitch);
  if (opt.periodic)
    place_periodic_tissue(opt, scene);
  else
    place_centred(opt, scene);
  for (int c = 0; c < scene.ncells(); c++)
    scene.scale.push_back(jitter_scale(opt.jitter, opt.jitter_seed, c));
  return scene;
}

/* ----------------------------------------------------------------------
   centres of the scene's cells in cell ID order, about the scene's own origin
------------------------------------------------------------------------- */

std::vector<Vec2> PlantCellCreate::cell_centres(const Options &opt, double pitch)
{
  std::vector<Vec2> centres;
  if (opt.scene == SceneKind::CLUSTER) {
    const int ncells = hex_cluster_cells(opt.rings);
    for (int c = 0; c < ncells; c++) centres.push_back(cluster_centre(c, pitch));
  } else {
    // a tissue; single and unitcell are its 1 x 1 case
    for (int c = 0; c < opt.nx * opt.ny; c++)
      centres.push_back(hex_packing_centre(c, opt.nx, pitch));
  }
  return centres;
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::place_periodic_tissue(const Options &opt, Scene &scene)
{
  const double *lo = domain->boxlo, *len = domain->prd;
  if (!domain->xperiodic || !domain->yperiodic)
    error->all(FLERR, "plantcell/create tissue periodic needs a box periodic in x and y");
  if (opt.ny % 2)
    error->all(FLERR, "plantcell/create tissue periodic needs an even number of rows (Ny = {})",
               opt.ny);
  const Vec2 period = hex_packing_period(opt.nx, opt.ny, scene.pitch);
  if (std::fabs(len[0] - period.x) > 1e-6 * period.x ||
      std::fabs(len[1] - period.y) > 1e-6 * period.y)
    error->all(FLERR,
               "plantcell/create tissue periodic: the box must be {:.10g} x {:.10g} "
               "(Nx pitch x Ny pitch sqrt(3)/2 with pitch {:.10g}) but is {:.10g} x {:.10g}",
               period.x, period.y, scene.pitch, len[0], len[1]);
  // the first cell half a pitch and half a row in from the box corner
  for (auto &p : scene.centres) {
    p.x += lo[0] + 0.5 * scene.pitch;
    p.y += lo[1] + 0.25 * std::sqrt(3.0) * scene.pitch;
  }
}

/* ----------------------------------------------------------------------
   centre the scene's bounding box on `center`; it must not leave a non-periodic box nor overlap
   its own periodic image
------------------------------------------------------------------------- */

void PlantCellCreate::place_centred(const Options &opt, Scene &scene)
{
  const double *lo = domain->boxlo, *hi = domain->boxhi, *len = domain->prd;
  const int periodicity[2] = {domain->xperiodic, domain->yperiodic};
  double bmin[2] = {1e300, 1e300}, bmax[2] = {-1e300, -1e300};
  for (const auto &p : scene.centres) {
    bmin[0] = std::min(bmin[0], p.x), bmax[0] = std::max(bmax[0], p.x);
    bmin[1] = std::min(bmin[1], p.y), bmax[1] = std::max(bmax[1], p.y);
  }
  const double shift[2] = {opt.center.x - 0.5 * (bmin[0] + bmax[0]),
                           opt.center.y - 0.5 * (bmin[1] + bmax[1])};
  for (auto &p : scene.centres) p.x += shift[0], p.y += shift[1];
  for (int d = 0; d < 2; d++) {
    const double smin = bmin[d] + shift[d] - scene.max_radius,
                 smax = bmax[d] + shift[d] + scene.max_radius;
    if (periodicity[d]) {
      if (smax - smin + scene.gap > len[d])
        error->all(FLERR,
                   "plantcell/create: the scene ({:.6g} wide in {}) does not fit the "
                   "periodic box length {:.6g} (with gap {:.6g})",
                   smax - smin, "xy"[d], len[d], scene.gap);
    } else if (smin < lo[d] || smax > hi[d])
      error->all(FLERR,
                 "plantcell/create: the scene spans {:.6g} to {:.6g} in {} but the box is "
                 "{:.6g} to {:.6g}",
                 smin, smax, "xy"[d], lo[d], hi[d]);
  }
}

/* ----------------------------------------------------------------------
   a ring's bonds and angles per wall atom: each one on a single atom with newton_bond on (as
   read_data stores them), on both / all three of its atoms with newton_bond off
------------------------------------------------------------------------- */

int PlantCellCreate::ring_bonds_per_atom() const
{
  return force->newton_bond ? 1 : 2;
}

int PlantCellCreate::ring_angles_per_atom(const Options &opt) const
{
  return opt.angles ? (force->newton_bond ? 1 : 3) : 0;
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::reserve_topology(const Options &opt, int lamella_per_atom)
{
  const int bonds_needed = ring_bonds_per_atom() + lamella_per_atom;
  const int angles_needed = ring_angles_per_atom(opt);
  if (atom->natoms == 0) {
    // nothing to keep yet: size the topology arrays as read_data does
    if (atom->bond_per_atom < bonds_needed || atom->angle_per_atom < angles_needed) {
      atom->bond_per_atom = std::max(atom->bond_per_atom, bonds_needed);
      if (opt.angles) atom->angle_per_atom = std::max(atom->angle_per_atom, angles_needed);
      atom->deallocate_topology();
      atom->avec->grow(atom->nmax);
    }
  } else if (atom->bond_per_atom < bonds_needed || atom->angle_per_atom < angles_needed)
    error->all(FLERR,
               "plantcell/create: adding cells to existing atoms needs {} bond(s) and {} "
               "angle(s) per atom: use create_box ... extra/bond/per/atom {} "
               "extra/angle/per/atom {}",
               bonds_needed, angles_needed, bonds_needed, angles_needed);
}

/* ----------------------------------------------------------------------
   the scene's atom and molecule IDs continue after the largest ones already in the box
------------------------------------------------------------------------- */

void PlantCellCreate::assign_ids(Scene &scene)
{
  tagint maxtag = 0, maxmol = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    maxtag = std::max(maxtag, atom->tag[i]);
    maxmol = std::max(maxmol, atom->molecule[i]);
  }
  MPI_Allreduce(&maxtag, &scene.tag_offset, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  MPI_Allreduce(&maxmol, &scene.mol_offset, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if ((double) scene.tag_offset + (double) scene.ncells() * scene.natoms_cell() >=
      (double) MAXTAGINT)
    error->all(FLERR, "plantcell/create: too many atoms for the atom ID type (-DLAMMPS_BIGBIG)");
}

/* ----------------------------------------------------------------------
   the atoms of this rank's block of cells, with the wall rings' bonds and angles
------------------------------------------------------------------------- */

std::pair<int, int> PlantCellCreate::cell_block(const Scene &scene) const
{
  const long ncells = scene.ncells();
  return {(int) (ncells * comm->me / comm->nprocs), (int) (ncells * (comm->me + 1) / comm->nprocs)};
}

/* ----------------------------------------------------------------------
   the middle lamella: links between the facing wall particles of neighbouring cells
   (plantcell_lamella.h), from the geometry alone, so that both cells' ranks find the same links.
   With newton_bond on a link is stored on the atom of the cell with the lower index, with
   newton_bond off on both atoms.
------------------------------------------------------------------------- */

PlantCellCreate::Lamella PlantCellCreate::find_lamella(const Options &opt, const Scene &scene)
{
  Lamella lamella;
  if (opt.lamella_type < 0) return lamella;
  lamella.range = opt.lamella_range > 0.0 ? opt.lamella_range : scene.gap + scene.cell.wall.spacing();
  const auto block = cell_block(scene);
  lamella.links.resize(block.second - block.first);
  const Vec2 period = {opt.periodic && domain->xperiodic ? domain->prd[0] : 0.0,
                       opt.periodic && domain->yperiodic ? domain->prd[1] : 0.0};
  const double reach = 2.0 * scene.max_radius + lamella.range;
  if (period.x > 0.0 && (period.x <= 2.0 * reach || period.y <= 2.0 * reach))
    error->all(FLERR,
               "plantcell/create: the periodic box {:.6g} x {:.6g} is too small for lamella "
               "links of reach {:.6g} (at least 2 x that in x and y)",
               period.x, period.y, reach);
  const int nwall = scene.nwall();
  std::vector<int> stored(nwall * lamella.links.size(), 0);
  bigint local_total = 0;
  std::vector<Vec2> wa(nwall), wb(nwall);
  for (const CellNeighbours &pair : neighbour_cells(scene.centres, reach, period)) {
    const bool has_first = pair.first >= block.first && pair.first < block.second;
    const bool has_second = pair.second >= block.first && pair.second < block.second;
    if (!has_first && !has_second) continue;
    for (int k = 0; k < nwall; k++) {
      wa[k] = scene.position(pair.first, scene.cell.wall_xy[k]);
      const Vec2 b = scene.position(pair.second, scene.cell.wall_xy[k]);
      wb[k] = {b.x + pair.shift.x, b.y + pair.shift.y};
    }
    const auto links = lamella_links(wa, wb, lamella.range);
    if (has_first) local_total += (bigint) links.size();
    auto store = [&](int c, int k, tagint partner) {
      lamella.links[c - block.first].emplace_back(k, partner);
      stored[(c - block.first) * nwall + k]++;
    };
    for (const LamellaLink &link : links) {
      if (has_first) store(pair.first, link.a, scene.first_tag(pair.second) + link.b);
      if (has_second && !force->newton_bond)
        store(pair.second, link.b, scene.first_tag(pair.first) + link.a);
    }
  }
  const int most = stored.empty() ? 0 : *std::max_element(stored.begin(), stored.end());
  MPI_Allreduce(&most, &lamella.per_atom, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&local_total, &lamella.total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return lamella;
}

/* ----------------------------------------------------------------------
   the atoms of this rank's block of cells, with the wall rings' bonds and angles
------------------------------------------------------------------------- */

void PlantCellCreate::create_cells(const Options &opt, const Scene &scene, const Lamella &lamella)
{
  atom->nghost = 0;
  atom->avec->clear_bonus();
  const int nwall = scene.nwall(), natoms_cell = scene.natoms_cell();
  const auto block = cell_block(scene);
  const int c_begin = block.first, c_end = block.second;
  // grow the per-atom arrays once, not DELTA atoms at a time (O(N) for thousands of cells)
  const bigint nlocal_final = atom->nlocal + (bigint) (c_end - c_begin) * natoms_cell;
  if (nlocal_final > MAXSMALLINT)
    PlantCellCompat::error_one(
        lmp, FLERR, fmt::format("plantcell/create: too many atoms on one rank ({})", nlocal_final));
  if (nlocal_final > atom->nmax) atom->avec->grow((int) nlocal_final);

  const double zmid = 0.5 * (domain->boxlo[2] + domain->boxhi[2]);
  for (int c = c_begin; c < c_end; c++) {
    const tagint first = scene.first_tag(c);
    const double scale = scene.scale[c];
    for (int k = 0; k < natoms_cell; k++) {
      const bool wall = k < nwall;
      const Vec2 r =
          scene.position(c, wall ? scene.cell.wall_xy[k] : scene.cell.fluid_xy[k - nwall]);
      double x[3] = {r.x, r.y, zmid};
      imageint image = ((imageint) IMGMAX << IMG2BITS) | ((imageint) IMGMAX << IMGBITS) | IMGMAX;
      domain->remap(x, image);
      atom->avec->create_atom(wall ? opt.wall_type : opt.fluid_type, x);
      const int i = atom->nlocal - 1;
      atom->tag[i] = first + k;
      atom->molecule[i] = scene.molecule(c);
      atom->image[i] = image;
      if (atom->rho_flag) atom->rho[i] = wall ? opt.wall_density : opt.density;
      if (atom->cv_flag) atom->cv[i] = 1.0;
      if (atom->rmass_flag)
        atom->rmass[i] = scale * scale * (wall ? scene.cell.wall_mass : scene.cell.fluid_mass);
      if (wall) add_ring_topology(opt, i, first, k, nwall);
    }
    if (lamella.links.empty()) continue;
    for (const auto &link : lamella.links[c - c_begin]) {
      const int i = atom->nlocal - natoms_cell + link.first;
      const int m = atom->num_bond[i]++;
      atom->bond_type[i][m] = opt.lamella_type;
      atom->bond_atom[i][m] = link.second;
    }
  }
}

/* ----------------------------------------------------------------------
   bonds and angles of wall particle k (local index i) of the ring whose first atom ID is first
------------------------------------------------------------------------- */

void PlantCellCreate::add_ring_topology(const Options &opt, int i, tagint first, int k, int nwall)
{
  // ring neighbours in ring order: k-1 and k+1 (cyclic); bond (k, k+1) lives on atom k, with
  // newton_bond off also on atom k+1, so that atom k holds (k, k-1) too
  const tagint self = first + k;
  const tagint prev = first + (k + nwall - 1) % nwall, next = first + (k + 1) % nwall;
  const tagint partners[2] = {next, prev};
  atom->num_bond[i] = 0;
  for (int b = 0; b < ring_bonds_per_atom(); b++) {
    const int m = atom->num_bond[i]++;
    atom->bond_type[i][m] = opt.bond_type;
    atom->bond_atom[i][m] = partners[b];
  }
  if (!opt.angles) return;
  // angle (k-1, k, k+1) lives on its centre atom; with newton_bond off also on both ends
  const tagint prev2 = first + (k + nwall - 2) % nwall, next2 = first + (k + 2) % nwall;
  const tagint angles[3][3] = {{prev, self, next}, {self, next, next2}, {prev2, prev, self}};
  atom->num_angle[i] = 0;
  for (int a = 0; a < ring_angles_per_atom(opt); a++) {
    const int m = atom->num_angle[i]++;
    atom->angle_type[i][m] = opt.angle_type;
    atom->angle_atom1[i][m] = angles[a][0];
    atom->angle_atom2[i][m] = angles[a][1];
    atom->angle_atom3[i][m] = angles[a][2];
  }
}

/* ----------------------------------------------------------------------
   bookkeeping as create_atoms does, then migrate the atoms to their owners
------------------------------------------------------------------------- */

void PlantCellCreate::register_atoms(const Options &opt, const Scene &scene, const Lamella &lamella,
                                     int nlocal_previous)
{
  atom->data_fix_compute_variable(nlocal_previous, atom->nlocal);
  const bigint natoms_previous = atom->natoms;
  bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint created = atom->natoms - natoms_previous;
  if (created != scene.natoms())
    error->all(FLERR, "plantcell/create: created {} atoms instead of {}", created, scene.natoms());
  atom->nbonds += scene.nring_bonds() + lamella.total;
  if (opt.angles) atom->nangles += scene.nring_bonds();
  atom->tag_check();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  domain->reset_box();
  Irregular irregular(lmp);
  irregular.migrate_atoms(1);
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::set_type_masses(const Options &opt, const CellTemplate &cell)
{
  for (const auto &tm : {std::make_pair(opt.fluid_type, cell.fluid_mass),
                         std::make_pair(opt.wall_type, cell.wall_mass)}) {
    if (atom->mass_setflag[tm.first] &&
        std::fabs(atom->mass[tm.first] - tm.second) > 1e-12 * tm.second && !atom->rmass_flag)
      error->all(FLERR, "plantcell/create: type {} already has mass {} but this scene needs {}",
                 tm.first, atom->mass[tm.first], tm.second);
    atom->set_mass(FLERR, tm.first, tm.second);
  }
}

/* ---------------------------------------------------------------------- */

void PlantCellCreate::print_summary(const Options &opt, const Scene &scene, const Lamella &lamella,
                                    double seconds)
{
  if (comm->me != 0) return;
  if (opt.lamella_type > 0)
    utils::logmesg(lmp,
                   "plantcell/create: {} middle-lamella links (bond type {}) between wall "
                   "particles at most {:.6g} apart\n",
                   lamella.total, opt.lamella_type, lamella.range);
  const CellTemplate &cell = scene.cell;
  utils::logmesg(lmp,
                 "plantcell/create: {} cell(s) ({}), {} atoms, {} bonds, {} angles\n"
                 "  per cell: {} wall + {} fluid particles, equivalent diameter {:.6g}\n"
                 "  wall spacing {:.6g}, fluid spacing {:.6g}, wall-to-fluid margin {:.6g}, "
                 "gap {:.6g}, pitch {:.6g}\n"
                 "  particle mass: fluid {:.6g}, wall {:.6g} (density {:.6g}, wall density {:.6g}, "
                 "thickness {:.6g}); cell fluid mass {:.6g}\n"
                 "  atom IDs {}-{}, cell (molecule) IDs {}-{}\n"
                 "  plantcell/create CPU = {:.3f} seconds\n",
                 scene.ncells(), opt.unit_cells ? "unit cells" : "cells", scene.natoms(),
                 scene.nring_bonds() + lamella.total, opt.angles ? scene.nring_bonds() : 0,
                 scene.nwall(),
                 scene.nfluid(), cell.wall.diameter, cell.wall.spacing(), cell.fluid_spacing,
                 cell.fluid_inset, scene.gap, scene.pitch, cell.fluid_mass, cell.wall_mass,
                 opt.density, opt.wall_density, opt.thickness, cell.fluid_mass * scene.nfluid(),
                 scene.tag_offset + 1, scene.tag_offset + scene.natoms(), scene.mol_offset + 1,
                 scene.mol_offset + scene.ncells(), seconds);
}
