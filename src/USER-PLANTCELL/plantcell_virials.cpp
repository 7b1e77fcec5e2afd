/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_virials.h"

#include "atom.h"
#include "bond.h"
#include "domain.h"
#include "force.h"
#include "lammps.h"
#include "neighbor.h"
#include "plantcell_compat.h"
#include "plantcell_gradient.h"
#include "plantcell_model.h"
#include "plantcell_pairs.h"

#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;

namespace PlantCell {

void cell_virial_volumes(LAMMPS *lmp, const FluidModel &fluid, std::vector<double> &per_molecule)
{
  Atom *atom = lmp->atom;
  std::vector<double> local(per_molecule.size(), 0.0);
  const double *rho = atom->rho;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const tagint *mol = atom->molecule;
  const int nlocal = atom->nlocal;
  const int newton_pair = lmp->force->newton_pair;
  const double inv_thickness = lmp->domain->dimension == 2 ? 1.0 / fluid.slab_thickness() : 1.0;
  auto slab_mass = [&](int k) { return (rmass ? rmass[k] : mass[type[k]]) * inv_thickness; };
  struct Row {
    tagint molecule;
    bool counted;
    double sum;
  };
  with_kernel(fluid.kernel_kind(), fluid.smoothing_length(), lmp->domain->dimension,
              [&](const auto &w) {
                auto begin = [&](int i) {
                  const tagint m = mol ? mol[i] : 0;
                  return Row{m, m < (tagint) local.size(), 0.0};
                };
                auto pair = [&](Row &s, int i, const NeighborPair &p, const double *pw) {
                  if (!s.counted) return;
                  const int j = p.j;
                  const double r = std::sqrt(p.rsq);
                  // in a mirrored fluid-wall pair both volumes at the fluid's density (the side
                  // with the larger weight)
                  const double rho_i = pw[1] > pw[0] ? rho[j] : rho[i];
                  const double rho_j = pw[0] > pw[1] ? rho[i] : rho[j];
                  const double v = pair_virial_volume(slab_mass(i) / rho_i, slab_mass(j) / rho_j,
                                                      r, w.dwdr(r));
                  s.sum += (newton_pair || j < nlocal) ? v : 0.5 * v;
                };
                auto end = [&](int, const Row &s) {
                  if (s.counted) local[s.molecule] += s.sum;
                };
                auto sums = make_visitor(begin, pair, end);
                for_each_sph_pair(fluid.neighbor_list(), fluid.pair_rules(), PairAtoms{type, mol},
                                  AtomPositions{atom->x}, sums);
              });
  MPI_Allreduce(local.data(), per_molecule.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM,
                lmp->world);
}

void cell_neighbor_virials(LAMMPS *lmp, const FluidModel &fluid,
                           const std::vector<double> &centroid_xy,
                           std::vector<double> &per_molecule)
{
  Atom *atom = lmp->atom;
  std::vector<double> local(per_molecule.size(), 0.0);
  const tagint *mol = atom->molecule;
  if (mol) {
    const double *const *x = atom->x;
    const int nlocal = atom->nlocal;
    const int newton_pair = lmp->force->newton_pair;
    const PairRules &rules = fluid.pair_rules();
    // (x_k - c_m) . F for the force F on atom k of cell m
    auto add = [&](int k, tagint m, double fx, double fy, double fz) {
      if (m < 0 || 2 * m + 1 >= (tagint) centroid_xy.size() || m >= (tagint) local.size()) return;
      double dx = x[k][0] - centroid_xy[2 * m], dy = x[k][1] - centroid_xy[2 * m + 1], dz = 0.0;
      PlantCellCompat::minimum_image(lmp->domain, dx, dy, dz);
      local[m] += dx * fx + dy * fy + dz * fz;
    };
    struct Row {};
    auto begin = [](int) { return Row{}; };
    auto pair = [&](Row &, int i, const NeighborPair &p) {
      if (p.same || !(p.terms & LAW) || p.special) return;
      const ContactLaw &law = rules.law_other[p.index];
      const double r = std::sqrt(p.rsq);
      if (r >= law.cutoff) return;
      const double fpair = law.fpair(r);
      add(i, mol[i], fpair * p.dx, fpair * p.dy, fpair * p.dz);
      if (newton_pair || p.j < nlocal)
        add(p.j, mol[p.j], -fpair * p.dx, -fpair * p.dy, -fpair * p.dz);
    };
    auto end = [](int, const Row &) {};
    auto sums = make_visitor(begin, pair, end);
    for_each_pair(fluid.neighbor_list(), rules, PairAtoms{atom->type, mol}, AtomPositions{x}, sums);

    // the middle-lamella links: bonds between atoms of different cells (the bond list holds
    // each one once per rank, its first atom owned, with closest-image coordinates)
    Bond *bond = lmp->force->bond;
    if (bond && atom->molecular == Atom::MOLECULAR) {
      int **bondlist = lmp->neighbor->bondlist;
      const int newton_bond = lmp->force->newton_bond;
      for (int n = 0; n < lmp->neighbor->nbondlist; n++) {
        const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
        if (type <= 0 || mol[i1] == mol[i2]) continue;
        const double dx = x[i1][0] - x[i2][0], dy = x[i1][1] - x[i2][1], dz = x[i1][2] - x[i2][2];
        double fbond = 0.0;
        bond->single(type, dx * dx + dy * dy + dz * dz, i1, i2, fbond);
        add(i1, mol[i1], fbond * dx, fbond * dy, fbond * dz);
        if (newton_bond || i2 < nlocal) add(i2, mol[i2], -fbond * dx, -fbond * dy, -fbond * dz);
      }
    }
  }
  MPI_Allreduce(local.data(), per_molecule.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM,
                lmp->world);
}

}    // namespace PlantCell
