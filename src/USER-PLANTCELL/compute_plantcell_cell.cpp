/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   compute plantcell/cell: per-cell (per-molecule) metrics of the wall polygon and the cell
   fluid (columns: plantcell_columns.h), their cluster values, and each atom's cell row.
   Nothing is gathered: every rank adds the terms of what it owns (wall edges, wall bonds, fluid
   particles) into per-cell sums that are reduced over MPI, in four passes:
     contents:   counts, masses, pressure, density and volume sums, wall-bond length and force
                 sums, a reference point per cell (mean of the wall vertices);
     polygons:   the shoelace sums (plantcell_polygon.h) over the ring edges (k, next(k)) of
                 the wall rings (plantcell_rings.h), each by the owner of k with the closest
                 image of next(k), in coordinates unwrapped by the owner's image flags and taken
                 relative to the reference point;
     neighbors:  leaks (fluid particles outside their own wall polygon) and the interactions of
                 each fluid particle (particles of its cell within 2h), with an occasional full
                 neighbor list of radius 2h;
     rows:       the per-cell table, then its cluster reduction (the global vector).
   The fluid/wall types and h follow pair_style plantcell/sph, which owns them.
------------------------------------------------------------------------- */

#include "compute_plantcell_cell.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "plantcell_columns.h"
#include "plantcell_compat.h"
#include "plantcell_kernel.h"
#include "plantcell_polygon.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace PlantCell;

namespace {

// contents sums per cell
enum {
  S_NWALL,
  S_X,
  S_Y,
  S_NFLUID,
  S_FMASS,
  S_PRESSURE,
  S_RHO,
  S_VOLUME,
  S_NBOND,
  S_BLEN,
  S_STRETCH,
  S_FORCE,
  S_NSUMS
};
// neighbor sums and extremes per cell
enum { N_SUM, N_NONE, N_COUNTED, N_LEAKS, N_NSUMS };
enum { E_MAX, E_MINUS_MIN, E_NEXTREMES };

}    // namespace

/* ----------------------------------------------------------------------
   compute ID group plantcell/cell [fluid_type T] [wall_type T] [h H]
------------------------------------------------------------------------- */

ComputePlantCellCell::ComputePlantCellCell(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), fluid_types_given(0), wall_types_given(0), h_keyword(0.0), h(0.0),
    fluid(nullptr), list(nullptr), ncells(0), evaluated_at(-1), table(nullptr), nmax_atom(0),
    atom_table(nullptr)
{
  if (!atom->molecule_flag)
    error->all(FLERR,
               "Compute plantcell/cell needs molecule IDs (cell IDs): use atom_style "
               "hybrid angle sph or hybrid bond sph");
  if (domain->dimension != 2)
    error->all(FLERR, "Compute plantcell/cell: the wall polygon needs dimension 2 (found {})",
               domain->dimension);
  const int ntypes = atom->ntypes;
  is_fluid.assign(ntypes + 1, 0);
  is_wall.assign(ntypes + 1, 0);
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      error->all(FLERR, "Compute plantcell/cell: missing value after '{}'", arg[iarg]);
    if (strcmp(arg[iarg], "fluid_type") == 0) {
      select_types("fluid_type", arg[iarg + 1], is_fluid);
      fluid_types_given = 1;
    } else if (strcmp(arg[iarg], "wall_type") == 0) {
      select_types("wall_type", arg[iarg + 1], is_wall);
      wall_types_given = 1;
    } else if (strcmp(arg[iarg], "h") == 0) {
      h_keyword = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (h_keyword <= 0.0)
        error->all(FLERR, "Compute plantcell/cell smoothing length h = {} must be > 0",
                   arg[iarg + 1]);
    } else
      error->all(FLERR, "Compute plantcell/cell: unknown keyword '{}'", arg[iarg]);
    iarg += 2;
  }

  array_flag = 1;
  size_array_cols = CellCol::COUNT;
  size_array_rows_variable = 1;
  extarray = 0;
  vector_flag = 1;
  size_vector = CellCol::COUNT;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = CellCol::COUNT;
  vector = new double[CellCol::COUNT];
  for (int k = 0; k < CellCol::COUNT; k++) vector[k] = 0.0;
  size_array_rows = count_cells();
  grow(size_array_rows);
}

/* ---------------------------------------------------------------------- */

ComputePlantCellCell::~ComputePlantCellCell()
{
  memory->destroy(table);
  memory->destroy(atom_table);
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::select_types(const char *what, const std::string &spec,
                                        std::vector<int> &flags)
{
  const int ntypes = atom->ntypes;
  int lo, hi;
  utils::bounds(FLERR, spec, 1, ntypes, lo, hi, error);
  if (lo < 1 || hi > ntypes)
    error->all(FLERR, "Compute plantcell/cell: atom types '{}' not in 1-{}", spec, ntypes);
  std::fill(flags.begin(), flags.end(), 0);
  for (int t = lo; t <= hi; t++) flags[t] = 1;
  (void) what;
}

/* ----------------------------------------------------------------------
   the fluid model owns the type roles and h: without keywords the compute takes them from it;
   given ones must agree with it
------------------------------------------------------------------------- */

void ComputePlantCellCell::init()
{
  fluid = find_fluid_model(lmp);
  const int ntypes = atom->ntypes;
  if (fluid) {
    for (int t = 1; t <= ntypes; t++) {
      const Role role = fluid->role(t);
      if (!fluid_types_given) is_fluid[t] = role == FLUID;
      if (!wall_types_given) is_wall[t] = role == WALL;
      if ((is_fluid[t] && role != FLUID) || (is_wall[t] && role != WALL))
        error->all(FLERR,
                   "Compute plantcell/cell: atom type {} is given as a {} type but "
                   "pair_style plantcell/sph (pair_coeff) makes it a {} type",
                   t, is_fluid[t] ? "fluid" : "wall",
                   role == FLUID ? "fluid" : (role == WALL ? "wall" : "role-less"));
    }
    if (h_keyword > 0.0)
      check_owned(lmp, "Compute plantcell/cell", "h", h_keyword, fluid->smoothing_length());
    h = fluid->smoothing_length();
  } else {
    if (!fluid_types_given) is_fluid.assign(ntypes + 1, 0), is_fluid[1] = 1;
    if (!wall_types_given && ntypes >= 2) is_wall.assign(ntypes + 1, 0), is_wall[2] = 1;
    h = h_keyword;
    if (h <= 0.0)
      error->all(FLERR,
                 "Compute plantcell/cell needs the smoothing length h (neighbors within 2h): "
                 "use pair_style plantcell/sph or the keyword h");
    if (comm->me == 0)
      error->warning(FLERR,
                     "Compute plantcell/cell: no plantcell/sph pair style: the pressure, "
                     "wall-force theory and consistency columns are 0");
  }
  for (int t = 1; t <= ntypes; t++)
    if (is_fluid[t] && is_wall[t])
      error->all(FLERR, "Compute plantcell/cell: atom type {} is both fluid and wall", t);

  const double list_cutoff = KERNEL_SUPPORT * h + neighbor->skin;
  double ghost_cutoff = comm->cutghostuser;
  if (force->pair) ghost_cutoff = MAX(ghost_cutoff, force->pair->cutforce + neighbor->skin);
  if (list_cutoff > ghost_cutoff)
    error->all(FLERR,
               "Compute plantcell/cell: kernel support 2h = {} plus skin {} exceeds the ghost "
               "cutoff {}; increase it with comm_modify cutoff",
               KERNEL_SUPPORT * h, neighbor->skin, ghost_cutoff);
  PlantCellCompat::request_list(neighbor, this, instance_me,
                                PlantCellCompat::ListKind::FULL_OCCASIONAL, list_cutoff);
  evaluated_at = -1;
  ring_topology.invalidate();
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

int ComputePlantCellCell::count_cells()
{
  tagint maxmol = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) maxmol = MAX(maxmol, atom->molecule[i]);
  tagint all;
  MPI_Allreduce(&maxmol, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (all > MAXSMALLINT) error->all(FLERR, "Compute plantcell/cell: too many cells ({})", all);
  return (int) all;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::grow(int n)
{
  ncells = n;
  memory->destroy(table);
  memory->create(table, MAX(n, 1), CellCol::COUNT, "plantcell/cell:table");
  array = table;
  sums.assign((size_t) n * S_NSUMS, 0.0);
  shape_sums.assign((size_t) n * POLY_NTERMS, 0.0);
  reach2.assign((size_t) n, 0.0);
  neighbor_sums.assign((size_t) n * N_NSUMS, 0.0);
  neighbor_extremes.assign((size_t) n * E_NEXTREMES, 0.0);
  orientation.assign((size_t) n, 0);
  signed_area.assign((size_t) n + 1, 0.0);
}

/* ---------------------------------------------------------------------- */

const RingTopology &ComputePlantCellCell::rings()
{
  ring_topology.update(lmp, is_wall, "Compute plantcell/cell");
  return ring_topology;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::compute_array()
{
  evaluate();
}

void ComputePlantCellCell::compute_vector()
{
  evaluate();
}

/* ----------------------------------------------------------------------
   all passes, once per time step
------------------------------------------------------------------------- */

void ComputePlantCellCell::evaluate()
{
  if (evaluated_at == update->ntimestep && update->whichflag != 0) return;
  const int n = count_cells();
  if (n != ncells) grow(n);
  size_array_rows = ncells;
  rings();
  sum_cell_contents(false);
  sum_polygons();
  count_neighbors_and_leaks();
  fill_rows();
  reduce_rows();
  // the array and the vector are current (a variable between runs may use them)
  evaluated_at = invoked_array = invoked_vector = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::measure_rings()
{
  const int n = count_cells();
  if (n != ncells) grow(n);
  rings();
  sum_cell_contents(true);
  sum_polygons();
}

/* ----------------------------------------------------------------------
   counts and sums of what this rank owns (the wall vertices alone: the polygons' reference
   points)
------------------------------------------------------------------------- */

void ComputePlantCellCell::sum_cell_contents(bool walls_only)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag, *molecule = atom->molecule;
  double **x = atom->x;
  const imageint *image = atom->image;
  const double *rmass = atom->rmass, *mass = atom->mass, *rho = atom->rho;
  const double *pressure = fluid ? fluid->pressure() : nullptr;
  Bond *bond = force->bond;

  std::fill(sums.begin(), sums.end(), 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || molecule[i] < 1) continue;
    double *s = &sums[(size_t) S_NSUMS * (molecule[i] - 1)];
    if (is_fluid[type[i]]) {
      if (walls_only) continue;
      const double m = rmass ? rmass[i] : mass[type[i]];
      s[S_NFLUID] += 1.0;
      s[S_FMASS] += m;
      if (pressure) s[S_PRESSURE] += pressure[i];
      if (rho) {
        s[S_RHO] += rho[i];
        s[S_VOLUME] += m / rho[i];
      }
    } else if (is_wall[type[i]]) {
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      s[S_NWALL] += 1.0;
      s[S_X] += xu[0];
      s[S_Y] += xu[1];
      if (walls_only) continue;
      // the cell's own wall bonds, each once (stored twice when newton_bond is off)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        const int btype = atom->bond_type[i][m];
        const tagint partner = atom->bond_atom[i][m];
        if (btype <= 0 || (!force->newton_bond && partner < tag[i])) continue;
        int j = atom->map(partner);
        if (j < 0)
          PlantCellCompat::error_one(
              lmp, FLERR,
              fmt::format("Compute plantcell/cell: bond atom {} of atom {} missing", partner,
                          tag[i]));
        j = domain->closest_image(i, j);
        if (molecule[j] != molecule[i] || !is_wall[type[j]]) continue;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rsq = dx * dx + dy * dy + dz * dz, r_ij = sqrt(rsq);
        s[S_NBOND] += 1.0;
        s[S_BLEN] += r_ij;
        if (bond) {
          const double r0 = bond->equilibrium_distance(btype);
          if (r0 > 0.0) s[S_STRETCH] += r_ij / r0;
          double fbond = 0.0;
          bond->single(btype, rsq, i, j, fbond);
          s[S_FORCE] += -fbond * r_ij;    // tension > 0
        }
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);
}

/* ----------------------------------------------------------------------
   polygon sums over the ring edges k -> next(k) owned here
------------------------------------------------------------------------- */

void ComputePlantCellCell::sum_polygons()
{
  const int *mask = atom->mask;
  const tagint *molecule = atom->molecule;
  double **x = atom->x;
  const imageint *image = atom->image;
  std::fill(shape_sums.begin(), shape_sums.end(), 0.0);
  std::fill(reach2.begin(), reach2.end(), 0.0);    // minus the squared distance of the farthest vertex
  for (const RingTopology::Link &link : ring_topology.links()) {
    const int i = link.atom, j = link.next;
    if (!(mask[i] & groupbit)) continue;
    const int c = (int) (molecule[i] - 1);
    const double *s = &sums[(size_t) S_NSUMS * c];
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    const double ax = xu[0] - s[S_X] / s[S_NWALL], ay = xu[1] - s[S_Y] / s[S_NWALL];
    const double bx = ax + (x[j][0] - x[i][0]), by = ay + (x[j][1] - x[i][1]);
    add_edge_terms(ax, ay, bx, by, &shape_sums[(size_t) POLY_NTERMS * c]);
    reach2[c] = MIN(reach2[c], -(ax * ax + ay * ay));
  }
  MPI_Allreduce(MPI_IN_PLACE, shape_sums.data(), (int) shape_sums.size(), MPI_DOUBLE, MPI_SUM,
                world);
  MPI_Allreduce(MPI_IN_PLACE, reach2.data(), ncells, MPI_DOUBLE, MPI_MIN, world);
  signed_area[0] = 0.0;
  for (int c = 0; c < ncells; c++) {
    const bool ring = sums[(size_t) S_NSUMS * c + S_NWALL] >= 3.0;
    const double area_signed = ring ? 0.5 * shape_sums[(size_t) POLY_NTERMS * c + POLY_AREA2] : 0.0;
    orientation[c] = area_signed > 0.0 ? 1 : (area_signed < 0.0 ? -1 : 0);
    signed_area[c + 1] = area_signed;
  }
}

/* ----------------------------------------------------------------------
   leaks and the fluid particles' neighbor counts within 2h (same cell, in the group)
------------------------------------------------------------------------- */

void ComputePlantCellCell::count_neighbors_and_leaks()
{
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag, *molecule = atom->molecule;
  double **x = atom->x;
  const imageint *image = atom->image;
  PlantCellCompat::build_occasional(neighbor, list);
  const double support_sq = KERNEL_SUPPORT * KERNEL_SUPPORT * h * h;
  const double list_cutoff_sq =
      (KERNEL_SUPPORT * h + neighbor->skin) * (KERNEL_SUPPORT * h + neighbor->skin);
  std::fill(neighbor_sums.begin(), neighbor_sums.end(), 0.0);
  for (int c = 0; c < ncells; c++) {
    neighbor_extremes[E_NEXTREMES * c + E_MAX] = 0.0;
    neighbor_extremes[E_NEXTREMES * c + E_MINUS_MIN] = -(double) MAXSMALLINT;
  }
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit) || molecule[i] < 1) continue;
    const int c = (int) (molecule[i] - 1);
    const bool fluid_i = is_fluid[type[i]] && orientation[c] != 0;
    const Vec2 p{x[i][0], x[i][1]};
    NearestEdgeSide nearest;
    int count = 0;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] != molecule[i] || !(mask[j] & groupbit)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      if (dx * dx + dy * dy + dz * dz >= support_sq) continue;
      count++;
      if (!fluid_i || !is_wall[type[j]]) continue;
      // the two wall edges at vertex j, directed in ring order; a ring neighbor of a ghost j
      // may lie beyond the ghost region, and then its closest image is a far one: skip that edge
      // (in the Voronoi region of vertex j either edge gives the right side)
      const tagint prev = ring_topology.prev_id(tag[j], molecule[j]),
                   next = ring_topology.next_id(tag[j], molecule[j]);
      const Vec2 v{x[j][0], x[j][1]};
      for (const tagint t : {prev, next}) {
        int k = atom->map(t);
        if (k < 0) continue;
        k = domain->closest_image(j, k);
        const Vec2 w{x[k][0], x[k][1]};
        if ((w.x - v.x) * (w.x - v.x) + (w.y - v.y) * (w.y - v.y) > list_cutoff_sq) continue;
        if (t == prev)
          nearest.add_edge(w, v, p);
        else
          nearest.add_edge(v, w, p);
      }
    }
    if (!is_fluid[type[i]]) continue;
    double *ns = &neighbor_sums[(size_t) N_NSUMS * c];
    double *ne = &neighbor_extremes[(size_t) E_NEXTREMES * c];
    ne[E_MAX] = MAX(ne[E_MAX], (double) count);
    ne[E_MINUS_MIN] = MAX(ne[E_MINUS_MIN], -(double) count);
    ns[N_SUM] += count;
    ns[N_COUNTED] += 1.0;
    if (count == 0) ns[N_NONE] += 1.0;
    if (!fluid_i) continue;
    bool inside;
    if (nearest.found())
      inside = nearest.inside(orientation[c]);
    else {
      // no wall of its cell within 2h: outside only if beyond the ring's farthest vertex
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      const double *s = &sums[(size_t) S_NSUMS * c];
      const double dx = xu[0] - s[S_X] / s[S_NWALL], dy = xu[1] - s[S_Y] / s[S_NWALL];
      inside = dx * dx + dy * dy <= -reach2[c];
    }
    if (!inside) ns[N_LEAKS] += 1.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, neighbor_sums.data(), (int) neighbor_sums.size(), MPI_DOUBLE,
                MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, neighbor_extremes.data(), (int) neighbor_extremes.size(),
                MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   the per-cell table from the reduced sums
------------------------------------------------------------------------- */

void ComputePlantCellCell::fill_rows()
{
  const double thickness = fluid ? fluid->slab_thickness() : 0.0;
  for (int c = 0; c < ncells; c++) {
    const double *s = &sums[(size_t) S_NSUMS * c];
    const double *ns = &neighbor_sums[(size_t) N_NSUMS * c];
    const double *ne = &neighbor_extremes[(size_t) E_NEXTREMES * c];
    double *row = table[c];
    for (int k = 0; k < CellCol::COUNT; k++) row[k] = 0.0;
    row[CellCol::NWALL] = s[S_NWALL];
    row[CellCol::NFLUID] = s[S_NFLUID];
    row[CellCol::FLUID_MASS] = s[S_FMASS];
    if (s[S_NFLUID] > 0.0) {
      row[CellCol::PRESSURE] = s[S_PRESSURE] / s[S_NFLUID];
      row[CellCol::DENSITY] = s[S_RHO] / s[S_NFLUID];
    }
    if (s[S_NBOND] > 0.0) {
      row[CellCol::BOND_LENGTH] = s[S_BLEN] / s[S_NBOND];
      row[CellCol::STRETCH] = s[S_STRETCH] / s[S_NBOND];
      row[CellCol::BOND_FORCE] = s[S_FORCE] / s[S_NBOND];
    }
    row[CellCol::LEAKS] = ns[N_LEAKS];
    if (ns[N_COUNTED] > 0.0) {
      row[CellCol::NEIGH_MAX] = ne[E_MAX];
      row[CellCol::NEIGH_MIN] = -ne[E_MINUS_MIN];
      row[CellCol::NEIGH_AVE] = ns[N_SUM] / ns[N_COUNTED];
      row[CellCol::NEIGH_NONE] = ns[N_NONE];
    }
    if (s[S_NWALL] < 3.0) continue;
    const PolygonShape shape = polygon_shape(&shape_sums[(size_t) POLY_NTERMS * c]);
    row[CellCol::RING] = 1.0;
    row[CellCol::AREA] = shape.area;
    row[CellCol::PERIMETER] = shape.perimeter;
    row[CellCol::DIAMETER] = shape.equivalent_diameter;
    row[CellCol::ROUNDNESS] = shape.roundness;
    row[CellCol::ELONGATION] = shape.elongation;
    row[CellCol::COMPACTNESS] = shape.compactness;
    row[CellCol::MAJOR_AXIS] = shape.major;
    row[CellCol::MINOR_AXIS] = shape.minor;
    row[CellCol::CENTROID_X] = shape.cx + s[S_X] / s[S_NWALL];
    row[CellCol::CENTROID_Y] = shape.cy + s[S_Y] / s[S_NWALL];
    // Laplace: the wall tension of a pressurised cylinder of radius r and height T is P r T
    row[CellCol::FORCE_THEORY] = row[CellCol::PRESSURE] * 0.5 * shape.equivalent_diameter * thickness;
    if (row[CellCol::FORCE_THEORY] != 0.0)
      row[CellCol::CONSISTENCY] =
          (row[CellCol::BOND_FORCE] - row[CellCol::FORCE_THEORY]) / row[CellCol::FORCE_THEORY];
    if (thickness > 0.0 && shape.area > 0.0)
      row[CellCol::FLUID_FILL] = s[S_VOLUME] / (shape.area * thickness);
  }
}

/* ----------------------------------------------------------------------
   the cluster value of every column (plantcell_columns.h: Reduction)
------------------------------------------------------------------------- */

void ComputePlantCellCell::reduce_rows()
{
  double rings_total = 0.0, fluid_total = 0.0;
  for (int c = 0; c < ncells; c++) {
    rings_total += table[c][CellCol::RING];
    fluid_total += table[c][CellCol::NFLUID];
  }
  for (int k = 0; k < CellCol::COUNT; k++) {
    double value = 0.0;
    bool any = false;
    for (int c = 0; c < ncells; c++) {
      const double *row = table[c];
      switch (CELL_COLUMNS[k].reduction) {
        case Reduction::MEAN_RING:
          if (row[CellCol::RING] > 0.0) value += row[k];
          break;
        case Reduction::SUM:
          value += row[k];
          break;
        case Reduction::MAX_FLUID:
          if (row[CellCol::NFLUID] > 0.0) value = any ? MAX(value, row[k]) : row[k], any = true;
          break;
        case Reduction::MIN_FLUID:
          if (row[CellCol::NFLUID] > 0.0) value = any ? MIN(value, row[k]) : row[k], any = true;
          break;
        case Reduction::MEAN_FLUID:
          value += row[k] * row[CellCol::NFLUID];
          break;
      }
    }
    if (CELL_COLUMNS[k].reduction == Reduction::MEAN_RING)
      value = rings_total > 0.0 ? value / rings_total : 0.0;
    else if (CELL_COLUMNS[k].reduction == Reduction::MEAN_FLUID)
      value = fluid_total > 0.0 ? value / fluid_total : 0.0;
    vector[k] = value;
  }
}

/* ----------------------------------------------------------------------
   every atom of the group carries the row of its cell (0 for atoms outside cells)
------------------------------------------------------------------------- */

void ComputePlantCellCell::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  evaluate();
  if (atom->nmax > nmax_atom) {
    memory->destroy(atom_table);
    nmax_atom = atom->nmax;
    memory->create(atom_table, nmax_atom, CellCol::COUNT, "plantcell/cell:atom_table");
    array_atom = atom_table;
  }
  const tagint *molecule = atom->molecule;
  for (int i = 0; i < atom->nlocal; i++) {
    const bool in_cell = (atom->mask[i] & groupbit) && molecule[i] >= 1 && molecule[i] <= ncells;
    for (int k = 0; k < CellCol::COUNT; k++)
      atom_table[i][k] = in_cell ? table[molecule[i] - 1][k] : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputePlantCellCell::memory_usage()
{
  return (double) ncells * (CellCol::COUNT + S_NSUMS + POLY_NTERMS + N_NSUMS + E_NEXTREMES + 3) *
      sizeof(double) +
      (double) nmax_atom * CellCol::COUNT * sizeof(double);
}
