/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_rings.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"
#include "neighbor.h"
#include "plantcell_compat.h"
#include "update.h"

#include <algorithm>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace PlantCell {

void RingTopology::update(LAMMPS *lmp, const std::vector<int> &is_wall, const std::string &command)
{
  if (lmp->update->whichflag != 0 && built_for >= 0 && built_for == lmp->neighbor->ncalls) return;
  build(lmp, is_wall, command);
  built_for = lmp->neighbor->ncalls;
}

void RingTopology::build(LAMMPS *lmp, const std::vector<int> &is_wall, const std::string &command)
{
  Atom *atom = lmp->atom;
  MPI_Comm world = lmp->world;
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const tagint *tag = atom->tag, *mol = atom->molecule;
  auto ring_atom = [&](int i) { return mol && mol[i] >= 1 && is_wall[type[i]]; };

  tagint local_max = 0;
  if (mol)
    for (int i = 0; i < nlocal; i++) local_max = std::max(local_max, mol[i]);
  MPI_Allreduce(&local_max, &largest_molecule, 1, MPI_LMP_TAGINT, MPI_MAX, world);

  // the ID range and the size of every ring
  const size_t n = (size_t) largest_molecule + 1;
  std::vector<tagint> lo(n, MAXTAGINT), minus_hi(n, 0);
  std::vector<int> local_count(n, 0);
  for (int i = 0; i < nlocal; i++)
    if (ring_atom(i)) {
      lo[mol[i]] = std::min(lo[mol[i]], tag[i]);
      minus_hi[mol[i]] = std::min(minus_hi[mol[i]], -tag[i]);
      local_count[mol[i]]++;
    }
  first.resize(n);
  last.resize(n);
  count.resize(n);
  MPI_Allreduce(lo.data(), first.data(), (int) n, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(minus_hi.data(), last.data(), (int) n, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(local_count.data(), count.data(), (int) n, MPI_INT, MPI_SUM, world);
  for (size_t m = 0; m < n; m++) last[m] = -last[m];

  // every wall atom: exactly its two ID-order ring neighbors among the wall atoms of its cell
  ring_links.clear();
  tagint bad_atom = MAXTAGINT;
  int bad_partners = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!ring_atom(i)) continue;
    const tagint m = mol[i];
    const tagint prev = prev_id(tag[i], m), next = next_id(tag[i], m);
    int partners = 0;
    bool have_prev = false, have_next = false;
    for (int s = 0; s < atom->nspecial[i][0]; s++) {
      const tagint partner = atom->special[i][s];
      const int j = atom->map(partner);
      if (j < 0)
        PlantCellCompat::error_one(
            lmp, FLERR,
            fmt::format("{}: ring neighbor {} of wall atom {} (cell {}) is not available on "
                        "this rank; increase the communication cutoff",
                        command, partner, tag[i], m));
      if (mol[j] != m || !is_wall[type[j]]) continue;
      partners++;
      have_prev = have_prev || partner == prev;
      have_next = have_next || partner == next;
    }
    const bool closed = count[m] >= 3 && last[m] - first[m] + 1 == count[m];
    if (partners != 2 || !have_prev || !have_next || !closed) {
      if (tag[i] < bad_atom) {
        bad_atom = tag[i];
        bad_partners = partners;
      }
      continue;
    }
    Domain *domain = lmp->domain;
    ring_links.push_back(
        {i, domain->closest_image(i, atom->map(prev)), domain->closest_image(i, atom->map(next))});
  }
  tagint first_bad;
  MPI_Allreduce(&bad_atom, &first_bad, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first_bad != MAXTAGINT) {
    // the details of the first bad atom, known to its owner
    int local[2] = {-1, -1}, details[2];
    const int i = atom->map(first_bad);
    if (i >= 0 && i < nlocal) local[0] = (int) mol[i], local[1] = bad_partners;
    MPI_Allreduce(local, details, 2, MPI_INT, MPI_MAX, world);
    const tagint m = details[0];
    lmp->error->all(FLERR,
                    "{}: the wall atoms of cell {} do not form one closed ring in atom-ID order "
                    "(wall atom {} has {} bonded partners among them, IDs {} to {}, {} wall "
                    "atoms): give each cell's wall particles consecutive IDs in ring order, "
                    "each bonded to the next and the last to the first (as plantcell/create does)",
                    command, m, first_bad, details[1], first[m], last[m], count[m]);
  }
}

}    // namespace PlantCell
