/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   fix plantcell/fn: fixed-neighborhood SPH (FN-SPH). Each particle's neighbors within a
   radius (default 1.5 x the pair cutoff = 3h) are found once by a cell-grid search and stored
   per particle by atom ID; they migrate with their atoms and are written to restart files.
   After every re-neighboring the stored IDs are translated to local indices into a half list of
   the pairs within (cutoff + skin) that the pair style uses instead of a LAMMPS neighbor list,
   so no binning or search happens between rebuilds of the neighborhoods.
------------------------------------------------------------------------- */

#include "fix_plantcell_fn.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "plantcell_compat.h"
#include "update.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixPlantCellFN::FixPlantCellFN(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), policy(AUTO), radius_factor(1.5), radius(0.0), support(0.0),
    active_cutoff(0.0), check_every(0), built(0), rebuild_requested(0), maxpartner(1),
    npartner(nullptr), partner(nullptr), x_build(nullptr), active(nullptr), partner_builds(0),
    active_builds(0), missed_pairs(0), stats_max(0), stats_min(0), stats_none(0), stats_average(0.0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg) error->all(FLERR, "Fix plantcell/fn: missing value after '{}'", arg[iarg]);
    if (strcmp(arg[iarg], "radius") == 0) {
      radius_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (radius_factor < 1.0)
        error->all(FLERR, "Fix plantcell/fn radius = {} must be >= 1 (units of the pair cutoff 2h)",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "rebuild") == 0) {
      if (strcmp(arg[iarg + 1], "never") == 0)
        policy = NEVER;
      else if (strcmp(arg[iarg + 1], "run") == 0)
        policy = RUN;
      else if (strcmp(arg[iarg + 1], "auto") == 0)
        policy = AUTO;
      else
        error->all(FLERR, "Fix plantcell/fn rebuild = '{}': expected never, run or auto",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "check") == 0) {
      check_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (check_every < 0)
        error->all(FLERR, "Fix plantcell/fn check = {} must be >= 0", arg[iarg + 1]);
    } else
      error->all(FLERR, "Fix plantcell/fn: unknown keyword '{}'", arg[iarg]);
    iarg += 2;
  }
  if (igroup != 0) error->all(FLERR, "Fix plantcell/fn must be defined for group all");
  if (!atom->tag_enable) error->all(FLERR, "Fix plantcell/fn needs atom IDs");

  restart_global = 1;
  restart_peratom = 1;
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = 0;
  nevery = check_every;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) npartner[i] = 0;
  maxexchange = 4 + maxpartner;
  maxexchange_dynamic = 1;

  active = new NeighList(lmp);
  active->occasional = 0;
}

/* ---------------------------------------------------------------------- */

FixPlantCellFN::~FixPlantCellFN()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(partner);
  memory->destroy(x_build);
  delete active;
}

/* ---------------------------------------------------------------------- */

int FixPlantCellFN::setmask()
{
  int mask = POST_NEIGHBOR | MIN_POST_NEIGHBOR;
  if (check_every > 0) mask |= END_OF_STEP;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::init()
{
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Fix plantcell/fn needs an atom map: use atom_modify map array");
  if (!force->pair) error->all(FLERR, "Fix plantcell/fn needs a pair style");
  if (!force->pair_match("plantcell/sph", 0) && comm->me == 0)
    error->warning(FLERR,
                   "Fix plantcell/fn: no pair style plantcell/sph uses the fixed "
                   "neighborhoods; pair style {} keeps its own list",
                   force->pair_style);
  support = force->pair->cutforce;
  radius = radius_factor * support;
  active_cutoff = std::min(radius, support + neighbor->skin);

  // a build finds the partners among owned and ghost atoms: the ghosts must reach `radius`.
  // Later a partner that is no ghost is farther away than the ghost cutoff, hence than the
  // active cutoff (<= pair cutoff + skin <= ghost cutoff): build_active() skips it, so the ghost
  // cutoff need not grow with the displacement between builds. comm->init() runs after fixes
  // are initialised.
  if (comm->cutghostuser < radius) {
    comm->cutghostuser = radius;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix plantcell/fn: ghost cutoff set to the stored radius {:.6g} (pair "
                     "cutoff {:.6g}, skin {:.6g})\n",
                     radius, support, neighbor->skin);
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::setup_post_neighbor()
{
  if (!built || policy == RUN || rebuild_due()) build_partners();
  build_active();
  check_missed(false);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::post_neighbor()
{
  if (rebuild_due()) build_partners();
  build_active();
}

/* ----------------------------------------------------------------------
   rebuild when asked to, or (auto) when two atoms may have approached from beyond the stored
   radius to within the active cutoff: each moved at most half the difference
------------------------------------------------------------------------- */

bool FixPlantCellFN::rebuild_due()
{
  if (rebuild_requested) return true;
  return policy == AUTO && max_displacement() > 0.5 * (radius - active_cutoff);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::end_of_step()
{
  check_missed(true);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::post_run()
{
  check_missed(true);
}

/* ----------------------------------------------------------------------
   bin owned + ghost atoms into the cell grid
------------------------------------------------------------------------- */

void FixPlantCellFN::bin_owned_and_ghosts(double cut)
{
  const int nall = atom->nlocal + atom->nghost;
  grid_points.resize(nall);
  for (int i = 0; i < nall; i++) grid_points[i] = atom->x[i];
  grid.build(grid_points.data(), nall, cut, domain->dimension);
}

/* ----------------------------------------------------------------------
   find every local atom's partners within `radius` (owned and ghost atoms)
------------------------------------------------------------------------- */

void FixPlantCellFN::build_partners()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  bin_owned_and_ghosts(radius);
  const double radius_sq = radius * radius;

  std::vector<tagint> found;
  std::vector<std::vector<tagint>> partners_of(nlocal);
  int most = 0;
  for (int i = 0; i < nlocal; i++) {
    found.clear();
    grid.for_each_within(x[i], radius_sq, [&](int j, double) {
      if (tag[j] != tag[i]) found.push_back(tag[j]);
    });
    // a periodic image of the same partner within the radius is one partner
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    partners_of[i] = found;
    most = std::max(most, (int) found.size());
  }
  int most_all;
  MPI_Allreduce(&most, &most_all, 1, MPI_INT, MPI_MAX, world);
  if (most_all > maxpartner) {
    maxpartner = most_all;
    memory->destroy(partner);
    memory->create(partner, atom->nmax, maxpartner, "plantcell/fn:partner");
  }
  for (int i = 0; i < nlocal; i++) {
    npartner[i] = (int) partners_of[i].size();
    std::copy(partners_of[i].begin(), partners_of[i].end(), partner[i]);
    domain->unmap(x[i], atom->image[i], x_build[i]);
  }
  maxexchange = 4 + maxpartner;
  built = 1;
  rebuild_requested = 0;
  partner_builds++;
}

/* ----------------------------------------------------------------------
   largest displacement of any atom since the last build of the partners
------------------------------------------------------------------------- */

double FixPlantCellFN::max_displacement()
{
  double most = 0.0, unwrapped[3];
  for (int i = 0; i < atom->nlocal; i++) {
    domain->unmap(atom->x[i], atom->image[i], unwrapped);
    const double dx = unwrapped[0] - x_build[i][0];
    const double dy = unwrapped[1] - x_build[i][1];
    const double dz = unwrapped[2] - x_build[i][2];
    most = std::max(most, dx * dx + dy * dy + dz * dz);
  }
  double most_all;
  MPI_Allreduce(&most, &most_all, 1, MPI_DOUBLE, MPI_MAX, world);
  return sqrt(most_all);
}

/* ----------------------------------------------------------------------
   LAMMPS's special-neighbor code of pair (i, jtag): -1 excluded, 0 plain, 1-3 special bits
------------------------------------------------------------------------- */

int FixPlantCellFN::special_code(int i, tagint jtag) const
{
  if (!atom->molecular) return 0;
  const int *nspecial = atom->nspecial[i];
  const tagint *special = atom->special[i];
  for (int k = 0; k < nspecial[2]; k++) {
    if (special[k] != jtag) continue;
    const int which = k < nspecial[0] ? 1 : (k < nspecial[1] ? 2 : 3);
    const int flag = neighbor->special_flag[which];
    return flag == 0 ? -1 : (flag == 1 ? 0 : which);
  }
  return 0;
}

/* ----------------------------------------------------------------------
   translate partner IDs to local indices: the half list of pairs within the active cutoff.
   A pair is listed once: by the smaller atom ID when both are owned, and with newton_pair on
   also when the partner is a ghost (its owner skips it); with newton_pair off a pair with a
   ghost is listed on both ranks, as LAMMPS's half lists do.
------------------------------------------------------------------------- */

void FixPlantCellFN::build_active()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  const int newton_pair = force->newton_pair;
  const double cutsq = active_cutoff * active_cutoff;

  if (active->maxatom < atom->nmax) {
    memory->destroy(active->ilist);
    memory->destroy(active->numneigh);
    memory->sfree(active->firstneigh);
    active->maxatom = atom->nmax;
    memory->create(active->ilist, active->maxatom, "plantcell/fn:ilist");
    memory->create(active->numneigh, active->maxatom, "plantcell/fn:numneigh");
    active->firstneigh =
        (int **) memory->smalloc(active->maxatom * sizeof(int *), "plantcell/fn:firstneigh");
  }

  // the mapped copy of a partner is its closest image when it lies within half a periodic
  // length in every periodic direction (minimum image): then the search over its images is
  // skipped (one sametag access per pair saved); a triclinic box always searches
  auto half_period = [&](int periodic, double length) {
    return domain->triclinic ? 0.0 : (periodic ? 0.5 * length : HUGE_VAL);
  };
  const double half[3] = {half_period(domain->xperiodic, domain->xprd),
                          half_period(domain->yperiodic, domain->yprd),
                          half_period(domain->zperiodic, domain->zprd)};
  active_neighbors.clear();
  for (int i = 0; i < nlocal; i++) {
    active->ilist[i] = i;
    active->numneigh[i] = 0;
    // partners are sorted by ID: with newton_pair on, the ones below tag[i] are listed by
    // their own atoms (or owners), so they are not even looked up
    const int first = newton_pair
        ? (int) (std::upper_bound(partner[i], partner[i] + npartner[i], tag[i]) - partner[i])
        : 0;
    for (int k = first; k < npartner[i]; k++) {
      int j = atom->map(partner[i][k]);
      if (j < 0) continue;    // beyond the ghost cutoff: not within the active cutoff
      double dx = x[i][0] - x[j][0];
      double dy = x[i][1] - x[j][1];
      double dz = x[i][2] - x[j][2];
      if (!(fabs(dx) < half[0] && fabs(dy) < half[1] && fabs(dz) < half[2])) {
        j = domain->closest_image(i, j);
        dx = x[i][0] - x[j][0];
        dy = x[i][1] - x[j][1];
        dz = x[i][2] - x[j][2];
      }
      const bool owned = j < nlocal;
      if (owned || newton_pair) {
        if (tag[i] > tag[j]) continue;
      }
      if (dx * dx + dy * dy + dz * dz >= cutsq) continue;
      const int code = special_code(i, tag[j]);
      if (code < 0) continue;
      active_neighbors.push_back(j ^ (code << SBBITS));
      active->numneigh[i]++;
    }
  }
  int offset = 0;
  for (int i = 0; i < nlocal; i++) {
    active->firstneigh[i] = active_neighbors.data() + offset;
    offset += active->numneigh[i];
  }
  active->inum = nlocal;
  active->gnum = 0;
  active_builds++;
}

/* ----------------------------------------------------------------------
   pairs within the kernel support that the stored neighborhoods miss, found by an independent
   grid search; also the interaction statistics of the unit-cell paper's interaction counts (neighbors within 2h)
------------------------------------------------------------------------- */

void FixPlantCellFN::check_missed(bool warn)
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  bin_owned_and_ghosts(support);
  const double support_sq = support * support;

  bigint missed = 0, total = 0;
  int most = 0, fewest = nlocal ? INT_MAX : 0, none = 0;
  for (int i = 0; i < nlocal; i++) {
    int count = 0;
    const tagint *first = partner[i], *last = partner[i] + npartner[i];
    grid.for_each_within(x[i], support_sq, [&](int j, double) {
      if (tag[j] == tag[i] || special_code(i, tag[j]) < 0) return;
      count++;
      if (!std::binary_search(first, last, tag[j])) missed++;
    });
    total += count;
    most = std::max(most, count);
    fewest = std::min(fewest, count);
    if (count == 0) none++;
  }
  bigint sums[3] = {missed, total, (bigint) none}, sums_all[3];
  MPI_Allreduce(sums, sums_all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  int extremes[2] = {most, -fewest}, extremes_all[2];
  MPI_Allreduce(extremes, extremes_all, 2, MPI_INT, MPI_MAX, world);
  missed_pairs = sums_all[0] / 2;    // every missed pair is seen from both of its atoms
  stats_max = extremes_all[0];
  stats_min = -extremes_all[1];
  stats_none = (int) sums_all[2];
  stats_average = atom->natoms ? (double) sums_all[1] / (double) atom->natoms : 0.0;
  if (warn && missed_pairs > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix plantcell/fn: {} pairs within the pair cutoff {:.6g} are not in the fixed "
                   "neighborhoods at step {} (rebuild {}): their forces are missing",
                   missed_pairs, support, update->ntimestep,
                   policy == NEVER ? "never" : (policy == RUN ? "run" : "auto"));
}

/* ----------------------------------------------------------------------
   1 partner builds, 2 active-list builds, 3 missed pairs (last check), 4-6 max/min/average
   neighbors within the pair cutoff per particle, 7 particles with none, 8 most partners stored
------------------------------------------------------------------------- */

double FixPlantCellFN::compute_vector(int n)
{
  switch (n) {
    case 0:
      return (double) partner_builds;
    case 1:
      return (double) active_builds;
    case 2:
      return (double) missed_pairs;
    case 3:
      return stats_max;
    case 4:
      return stats_min;
    case 5:
      return stats_average;
    case 6:
      return stats_none;
    default:
      return maxpartner;
  }
}

/* ---------------------------------------------------------------------- */

double FixPlantCellFN::memory_usage()
{
  const double nmax = atom->nmax;
  return nmax * (sizeof(int) + maxpartner * sizeof(tagint) + 3 * sizeof(double)) +
      active_neighbors.capacity() * sizeof(int) + nmax * (2 * sizeof(int) + sizeof(int *));
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::grow_arrays(int nmax)
{
  memory->grow(npartner, nmax, "plantcell/fn:npartner");
  memory->grow(partner, nmax, maxpartner, "plantcell/fn:partner");
  memory->grow(x_build, nmax, 3, "plantcell/fn:x_build");
}

void FixPlantCellFN::copy_arrays(int i, int j, int)
{
  npartner[j] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) partner[j][k] = partner[i][k];
  for (int d = 0; d < 3; d++) x_build[j][d] = x_build[i][d];
}

void FixPlantCellFN::set_arrays(int i)
{
  npartner[i] = 0;
  x_build[i][0] = x_build[i][1] = x_build[i][2] = 0.0;
}

int FixPlantCellFN::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) buf[m++] = ubuf(partner[i][k]).d;
  for (int d = 0; d < 3; d++) buf[m++] = x_build[i][d];
  return m;
}

int FixPlantCellFN::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  npartner[nlocal] = (int) buf[m++];
  for (int k = 0; k < npartner[nlocal]; k++) partner[nlocal][k] = (tagint) ubuf(buf[m++]).i;
  for (int d = 0; d < 3; d++) x_build[nlocal][d] = buf[m++];
  return m;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellFN::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[3] = {(double) built, (double) maxpartner, (double) partner_builds};
    int size = 3 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

void FixPlantCellFN::restart(char *buf)
{
  auto *list = (double *) buf;
  built = (int) list[0];
  maxpartner = std::max(maxpartner, (int) list[1]);
  partner_builds = (bigint) list[2];
  // the second index of partner cannot change later: size it now for the stored partners
  memory->destroy(partner);
  memory->create(partner, atom->nmax, maxpartner, "plantcell/fn:partner");
  maxexchange = 4 + maxpartner;
}

int FixPlantCellFN::pack_restart(int i, double *buf)
{
  int m = 1;
  buf[m++] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) buf[m++] = ubuf(partner[i][k]).d;
  for (int d = 0; d < 3; d++) buf[m++] = x_build[i][d];
  buf[0] = m;
  return m;
}

void FixPlantCellFN::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  npartner[nlocal] = (int) extra[nlocal][m++];
  for (int k = 0; k < npartner[nlocal]; k++)
    partner[nlocal][k] = (tagint) ubuf(extra[nlocal][m++]).i;
  for (int d = 0; d < 3; d++) x_build[nlocal][d] = extra[nlocal][m++];
}

int FixPlantCellFN::size_restart(int i)
{
  return 2 + npartner[i] + 3;
}

int FixPlantCellFN::maxsize_restart()
{
  return 2 + maxpartner + 3;
}
