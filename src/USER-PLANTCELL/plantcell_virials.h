/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Per-cell virial sums over the pairs of pair_style plantcell/sph (plantcell_pairs.h), for the
   static balance of each cell (plantcell_gradient.h). Indexed by molecule ID; the caller sizes
   the output vector; both are collective and reduce over all ranks. With newton_pair off a pair
   with a ghost atom is on two ranks, and each adds its own atom's share.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_VIRIALS_H
#define LMP_PLANTCELL_VIRIALS_H

#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace PlantCell {

class FluidModel;

// sum over the SPH pairs of every cell of V_i V_j (-r W'), V = m/(rho T), each side at the
// density its side weight selects: the virial volume sum_i V_i G_i
void cell_virial_volumes(LAMMPS_NS::LAMMPS *lmp, const FluidModel &fluid,
                         std::vector<double> &per_molecule);

// sum over the atoms i of every cell m of (x_i - c_m) . F_i^other, the virial of the forces that
// atoms of OTHER cells exert (the LAW terms between cells and the bonds between cells: the
// middle-lamella links) about its centroid c_m =
// (centroid_xy[2m], centroid_xy[2m + 1]) (unwrapped)
void cell_neighbor_virials(LAMMPS_NS::LAMMPS *lmp, const FluidModel &fluid,
                           const std::vector<double> &centroid_xy,
                           std::vector<double> &per_molecule);

}    // namespace PlantCell

#endif
