/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.

   compute plantcell/cell: per-cell (per-molecule) metrics of the wall polygon and the cell
   fluid, and their averages. Nothing is gathered: every rank adds the terms of what it owns
   (wall edges, wall bonds, fluid particles) into per-cell sums that are reduced over MPI.
     pass 1: counts, masses, pressure and density sums, wall-bond length/force sums, a reference
             point per cell (mean of the wall vertices) and the cell's range of wall atom IDs;
     pass 2: the polygon's shoelace sums (plantcell_polygon.h) over the edges (k, k+1), each
             evaluated by the owner of atom k with the closest image of k+1, in coordinates
             unwrapped by the owner's image flags and taken relative to the reference point;
     pass 3: leaks (fluid particles outside their own wall polygon) and neighbour statistics
             (interactions of each fluid particle: particles of its cell within 2h), with an
             occasional full neighbour list of radius 2h.
   Ring order = wall atom IDs: the wall particles of a cell carry consecutive IDs in ring order
   (as plantcell/create makes them), the last one joined to the first. An error says when the
   bonds of a cell do not follow that order (a broken ring).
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
#include "plantcell_compat.h"
#include "plantcell_kernel.h"
#include "plantcell_model.h"
#include "plantcell_polygon.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace PlantCell;

namespace {

// pass-1 sums per cell
enum {
  S_NWALL,
  S_X,
  S_Y,
  S_NFLUID,
  S_FMASS,
  S_PRESSURE,
  S_RHO,
  S_NBOND,
  S_BLEN,
  S_STRETCH,
  S_FORCE,
  S_NSTEP,
  S_NSUMS
};
// pass-1 minima per cell: lowest wall ID, minus the highest wall ID
enum { R_TMIN, R_MTMAX, R_NRING };

}    // namespace

/* ---------------------------------------------------------------------- */

ComputePlantCellCell::ComputePlantCellCell(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), h_keyword(0.0), h(0.0), fluid(nullptr), list(nullptr), ncells(0),
    table(nullptr)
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
  std::string fluid_types = "1", wall_types = "2";
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      error->all(FLERR, "Compute plantcell/cell: missing value after '{}'", arg[iarg]);
    if (strcmp(arg[iarg], "fluid_type") == 0)
      fluid_types = arg[iarg + 1];
    else if (strcmp(arg[iarg], "wall_type") == 0)
      wall_types = arg[iarg + 1];
    else if (strcmp(arg[iarg], "h") == 0) {
      h_keyword = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (h_keyword <= 0.0)
        error->all(FLERR, "Compute plantcell/cell smoothing length h = {} must be > 0",
                   arg[iarg + 1]);
    } else
      error->all(FLERR, "Compute plantcell/cell: unknown keyword '{}'", arg[iarg]);
    iarg += 2;
  }
  for (auto spec :
       {std::make_pair(&fluid_types, &is_fluid), std::make_pair(&wall_types, &is_wall)}) {
    int lo, hi;
    utils::bounds(FLERR, *spec.first, 1, ntypes, lo, hi, error);
    if (lo < 1 || hi > ntypes)
      error->all(FLERR, "Compute plantcell/cell: atom types '{}' not in 1-{}", *spec.first, ntypes);
    for (int t = lo; t <= hi; t++) (*spec.second)[t] = 1;
  }
  for (int t = 1; t <= ntypes; t++)
    if (is_fluid[t] && is_wall[t])
      error->all(FLERR, "Compute plantcell/cell: atom type {} is both fluid and wall", t);

  array_flag = 1;
  size_array_cols = NCOLUMNS;
  size_array_rows_variable = 1;
  extarray = 0;
  vector_flag = 1;
  size_vector = NVECTOR;
  extvector = 0;
  vector = new double[NVECTOR];
  size_array_rows = count_cells();
  grow(size_array_rows);
}

/* ---------------------------------------------------------------------- */

ComputePlantCellCell::~ComputePlantCellCell()
{
  memory->destroy(table);
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::init()
{
  // the fluid model: the pair style itself or a unique plantcell/sph sub-style of pair hybrid
  fluid = dynamic_cast<FluidModel *>(force->pair);
  if (!fluid && force->pair)
    fluid = dynamic_cast<FluidModel *>(force->pair_match("plantcell/sph", 1));
  h = h_keyword > 0.0 ? h_keyword : (fluid ? fluid->smoothing_length() : 0.0);
  if (h <= 0.0)
    error->all(FLERR,
               "Compute plantcell/cell needs the smoothing length h (neighbours within 2h): "
               "use pair_style plantcell/sph or the keyword h");
  if (!fluid && comm->me == 0)
    error->warning(FLERR,
                   "Compute plantcell/cell: no plantcell/sph pair style: the pressure, "
                   "wall-force theory and consistency columns are 0");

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
  memory->create(table, MAX(n, 1), NCOLUMNS, "plantcell/cell:table");
  array = table;
  sums.assign((size_t) n * S_NSUMS, 0.0);
  ring.assign((size_t) n * R_NRING, 0.0);
  shape_sums.assign((size_t) n * POLY_NTERMS, 0.0);
  reach2.assign((size_t) n, 0.0);
  leaks.assign((size_t) n, 0.0);
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::compute_array()
{
  invoked_array = update->ntimestep;
  const int n = count_cells();
  if (n != ncells) grow(n);
  size_array_rows = ncells;

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag, *molecule = atom->molecule;
  double **x = atom->x;
  const imageint *image = atom->image;
  const double *rmass = atom->rmass, *mass = atom->mass, *rho = atom->rho;
  const double *pressure = fluid ? fluid->pressure() : nullptr;
  const double thickness = fluid ? fluid->slab_thickness() : 0.0;
  Bond *bond = force->bond;
  // the per-cell index of a local atom in the group, or -1
  auto cell_of = [&](int i) {
    return (mask[i] & groupbit) && molecule[i] >= 1 ? (int) (molecule[i] - 1) : -1;
  };

  // ---- pass 1: counts and sums of what this rank owns

  std::fill(sums.begin(), sums.end(), 0.0);
  for (int c = 0; c < ncells; c++) {
    ring[R_NRING * c + R_TMIN] = (double) MAXTAGINT;
    ring[R_NRING * c + R_MTMAX] = 0.0;
  }
  for (int i = 0; i < nlocal; i++) {
    const int c = cell_of(i);
    if (c < 0) continue;
    double *s = &sums[(size_t) S_NSUMS * c];
    if (is_fluid[type[i]]) {
      s[S_NFLUID] += 1.0;
      s[S_FMASS] += rmass ? rmass[i] : mass[type[i]];
      if (pressure) s[S_PRESSURE] += pressure[i];
      if (rho) s[S_RHO] += rho[i];
    } else if (is_wall[type[i]]) {
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      s[S_NWALL] += 1.0;
      s[S_X] += xu[0];
      s[S_Y] += xu[1];
      double *r = &ring[(size_t) R_NRING * c];
      r[R_TMIN] = MIN(r[R_TMIN], (double) tag[i]);
      r[R_MTMAX] = MIN(r[R_MTMAX], -(double) tag[i]);
      // wall bonds within the cell, each once (stored twice when newton_bond is off)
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
        if (partner - tag[i] == 1 || tag[i] - partner == 1) s[S_NSTEP] += 1.0;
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
  MPI_Allreduce(MPI_IN_PLACE, ring.data(), (int) ring.size(), MPI_DOUBLE, MPI_MIN, world);

  // a ring numbered in ring order has nwall - 1 bonds between consecutive IDs (+ the closing one)
  for (int c = 0; c < ncells; c++) {
    const double *s = &sums[(size_t) S_NSUMS * c];
    if (s[S_NBOND] > 0.0 && (s[S_NBOND] != s[S_NWALL] || s[S_NSTEP] < s[S_NWALL] - 1.0))
      error->all(FLERR,
                 "Compute plantcell/cell: the wall bonds of cell {} do not form one closed ring "
                 "in atom-ID order ({} wall particles, {} bonds, {} of them between consecutive "
                 "IDs); its polygon would be wrong: give each cell's wall particles consecutive "
                 "IDs in ring order joined by one bond each (as plantcell/create does)",
                 c + 1, s[S_NWALL], s[S_NBOND], s[S_NSTEP]);
  }

  // ---- pass 2: polygon sums over the edges k -> k+1 owned here

  std::fill(shape_sums.begin(), shape_sums.end(), 0.0);
  std::fill(reach2.begin(), reach2.end(),
            0.0);    // minus the squared distance of the farthest vertex
  for (int i = 0; i < nlocal; i++) {
    const int c = cell_of(i);
    if (c < 0 || !is_wall[type[i]]) continue;
    const double *s = &sums[(size_t) S_NSUMS * c];
    const double *r = &ring[(size_t) R_NRING * c];
    const tagint tmin = (tagint) r[R_TMIN], tmax = (tagint) -r[R_MTMAX];
    const tagint next = tag[i] < tmax ? tag[i] + 1 : tmin;
    int j = atom->map(next);
    if (j < 0)
      PlantCellCompat::error_one(
          lmp, FLERR,
          fmt::format("Compute plantcell/cell: wall atom {} (ring neighbour of {}) missing: "
                      "increase the ghost cutoff",
                      next, tag[i]));
    j = domain->closest_image(i, j);
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    const double ax = xu[0] - s[S_X] / s[S_NWALL], ay = xu[1] - s[S_Y] / s[S_NWALL];
    const double bx = ax + (x[j][0] - x[i][0]), by = ay + (x[j][1] - x[i][1]);
    double *p = &shape_sums[(size_t) POLY_NTERMS * c];
    add_edge_terms(ax, ay, bx, by, p);
    reach2[c] = MIN(reach2[c], -(ax * ax + ay * ay));
  }
  MPI_Allreduce(MPI_IN_PLACE, shape_sums.data(), (int) shape_sums.size(), MPI_DOUBLE, MPI_SUM,
                world);
  MPI_Allreduce(MPI_IN_PLACE, reach2.data(), ncells, MPI_DOUBLE, MPI_MIN, world);

  std::vector<int> orientation(ncells, 0);
  for (int c = 0; c < ncells; c++) {
    const double *s = &sums[(size_t) S_NSUMS * c];
    double *row = table[c];
    for (int k = 0; k < NCOLUMNS; k++) row[k] = 0.0;
    row[NWALL] = s[S_NWALL];
    row[NFLUID] = s[S_NFLUID];
    row[FLUID_MASS] = s[S_FMASS];
    if (s[S_NFLUID] > 0.0) {
      row[PRESSURE] = s[S_PRESSURE] / s[S_NFLUID];
      row[DENSITY] = s[S_RHO] / s[S_NFLUID];
    }
    if (s[S_NBOND] > 0.0) {
      row[BOND_LENGTH] = s[S_BLEN] / s[S_NBOND];
      row[STRETCH] = s[S_STRETCH] / s[S_NBOND];
      row[BOND_FORCE] = s[S_FORCE] / s[S_NBOND];
    }
    if (s[S_NWALL] < 3.0) continue;
    const PolygonShape shape = polygon_shape(&shape_sums[(size_t) POLY_NTERMS * c]);
    orientation[c] = shape.orientation;
    row[AREA] = shape.area;
    row[PERIMETER] = shape.perimeter;
    row[DIAMETER] = shape.equivalent_diameter;
    row[ROUNDNESS] = shape.roundness;
    row[ELONGATION] = shape.elongation;
    row[COMPACTNESS] = shape.compactness;
    row[MAJOR_AXIS] = shape.major;
    row[MINOR_AXIS] = shape.minor;
    row[CENTROID_X] = shape.cx + s[S_X] / s[S_NWALL];
    row[CENTROID_Y] = shape.cy + s[S_Y] / s[S_NWALL];
    // Laplace: the wall tension of a pressurised cylinder of radius r and height T is P r T
    row[FORCE_THEORY] = row[PRESSURE] * 0.5 * shape.equivalent_diameter * thickness;
    if (row[FORCE_THEORY] != 0.0)
      row[CONSISTENCY] = (row[BOND_FORCE] - row[FORCE_THEORY]) / row[FORCE_THEORY];
  }

  // ---- pass 3: leaks and the fluid particles' neighbour counts within 2h (same cell, in the group)

  neighbor->build_one(list);
  const double support_sq = KERNEL_SUPPORT * KERNEL_SUPPORT * h * h;
  const double list_cutoff_sq =
      (KERNEL_SUPPORT * h + neighbor->skin) * (KERNEL_SUPPORT * h + neighbor->skin);
  std::fill(leaks.begin(), leaks.end(), 0.0);
  double nmax = 0.0, nmin = (double) MAXSMALLINT, nsum = 0.0, nnone = 0.0, ncounted = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int c = cell_of(i);
    if (c < 0) continue;
    const bool fluid_i = is_fluid[type[i]] && orientation[c] != 0;
    const double *r = &ring[(size_t) R_NRING * c];
    const tagint tmin = (tagint) r[R_TMIN], tmax = (tagint) -r[R_MTMAX];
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
      // the two wall edges at vertex j, directed in ring order; a ring neighbour of a ghost j
      // may lie beyond the ghost region, and then its closest image is a far one: skip that edge
      // (in the Voronoi region of vertex j either edge gives the right side)
      const tagint prev = tag[j] > tmin ? tag[j] - 1 : tmax,
                   next = tag[j] < tmax ? tag[j] + 1 : tmin;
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
    nmax = MAX(nmax, (double) count);
    nmin = MIN(nmin, (double) count);
    nsum += count;
    ncounted += 1.0;
    if (count == 0) nnone += 1.0;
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
    if (!inside) leaks[c] += 1.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, leaks.data(), ncells, MPI_DOUBLE, MPI_SUM, world);
  double stats_max[2] = {nmax, -nmin}, stats_sum[3] = {nsum, nnone, ncounted};
  MPI_Allreduce(MPI_IN_PLACE, stats_max, 2, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(MPI_IN_PLACE, stats_sum, 3, MPI_DOUBLE, MPI_SUM, world);

  // ---- global vector: cell averages (cells with a wall ring) and the totals

  int nvalid = 0;
  for (int k = 0; k < NVECTOR; k++) vector[k] = 0.0;
  double leaks_total = 0.0;
  for (int c = 0; c < ncells; c++) {
    table[c][LEAKS] = leaks[c];
    leaks_total += leaks[c];
    if (table[c][NWALL] < 3.0) continue;
    nvalid++;
    for (int k = 0; k < NCOLUMNS; k++) vector[k] += table[c][k];
  }
  if (nvalid)
    for (int k = 0; k < NCOLUMNS; k++) vector[k] /= nvalid;
  vector[NCELLS] = nvalid;
  vector[LEAKS_TOTAL] = leaks_total;
  if (stats_sum[2] > 0.0) {
    vector[NEIGH_MAX] = stats_max[0];
    vector[NEIGH_MIN] = -stats_max[1];
    vector[NEIGH_AVE] = stats_sum[0] / stats_sum[2];
    vector[NEIGH_NONE] = stats_sum[1];
  }
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_array != update->ntimestep) compute_array();
}

/* ---------------------------------------------------------------------- */

double ComputePlantCellCell::memory_usage()
{
  return (double) ncells * (NCOLUMNS + S_NSUMS + R_NRING + POLY_NTERMS + 2) * sizeof(double);
}
