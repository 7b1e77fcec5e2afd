/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL: the narrow interfaces through which the package's styles talk to each other.

   compute plantcell/cell and fix plantcell/drying (and the pair style, for the time-step check)
   find the pair, bond and angle styles by these
   interfaces (dynamic_cast on force->pair / force->bond / force->angle, or on a hybrid sub-style),
   never by their concrete classes. Calls happen at setup or once per evaluation, never per pair.
   The interfaces have protected non-virtual destructors: the styles are deleted by LAMMPS through
   their LAMMPS base classes (whose destructors are noexcept(false) in current LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_MODEL_H
#define LMP_PLANTCELL_MODEL_H

#include "lmptype.h"
#include "plantcell_kernel.h"

#include <vector>

namespace LAMMPS_NS {
class NeighList;
}

namespace PlantCell {

// pair_style plantcell/sph: the cell fluid and its coupling to the walls
class FluidModel {
 protected:
  ~FluidModel() = default;    // not deleted through the interface

 public:
  // out-of-plane slab thickness T of the 2-D model (distance units); masses are slab masses
  virtual double slab_thickness() const = 0;
  virtual void set_slab_thickness(double thickness) = 0;
  // smoothing length h; every kernel has support 2h
  virtual double smoothing_length() const = 0;
  // the SPH kernel and the EOS background pressure (pressure units) of the run
  virtual KernelKind kernel_kind() const = 0;
  virtual double background_pressure() const = 0;
  // per-atom pressure (pressure units) of the last force evaluation, indexed like atom->x
  virtual const double *pressure() const = 0;
  // reference density rho0 of an atom type (mass/volume)
  virtual double reference_density(int type) const = 0;
  // the virial volume sum_i V_i G_i of every cell's SPH pairs (plantcell_gradient.h), indexed
  // by molecule ID (0 without IDs; the caller sizes the vector), over all ranks (collective)
  virtual void virial_volumes(std::vector<double> &per_molecule) = 0;
  // the virial sum_i (x_i - c_m) . F_i of the forces that atoms of OTHER cells exert on the atoms
  // i of the cell with molecule ID m (adhesion; energy units), c_m its centroid (centroid_xy[2m],
  // [2m + 1], unwrapped); indexed by molecule ID, sized by the caller, over all ranks (collective).
  // A static cell's virial theorem: mean wall tension x perimeter = 2 T (gauge turgor) A + this
  virtual void neighbour_virials(const std::vector<double> &centroid_xy,
                                 std::vector<double> &per_molecule) = 0;
  // multiply every kernel gradient of the SPH sums of the cell with molecule ID m by factor[m]
  // (IDs beyond the vector, or an empty vector: 1)
  virtual void set_gradient_factors(const std::vector<double> &per_molecule) = 0;
  // continuity rate of every SPH atom, drho_i/dt = (1/T) sum_j m_j (v_i - v_j) . grad_i W_ij, with
  // v = atom->vest and W at the positions x - lag * vest (lag = dt/2: the midpoint of the drift
  // x(t) -> x(t+dt) with velocity vest), into rate[0, nlocal + nghost) (zeroed first); with
  // newton_pair the ghost entries are partial sums for the caller to reverse-communicate
  virtual void density_rate(double *rate, double lag) = 0;
};

// bond_style plantcell/wall: wall stretching; the drying fix changes the rest state through this.
// A bond belongs to the cell (molecule ID) of its first atom. The setters are collective calls.
class WallModel {
 protected:
  ~WallModel() = default;    // not deleted through the interface

 public:
  // rest length of a wall bond of cell m = factor(m) * its initial rest length (wall
  // contraction): one factor for every cell, or per_molecule[m] indexed by molecule ID (covering
  // every molecule ID of the bonds) until the next global setting
  virtual void set_rest_length_factor(double factor) = 0;
  virtual void set_rest_length_factors(const std::vector<double> &per_molecule) = 0;
  virtual double rest_length_factor(LAMMPS_NS::tagint molecule) const = 0;
  // stiffness of a wall bond of cell m = factor(m) * its initial stiffness (wall stiffening),
  // global or per molecule ID as above
  virtual void set_stiffness_factor(double factor) = 0;
  virtual void set_stiffness_factors(const std::vector<double> &per_molecule) = 0;
  virtual double stiffness_factor(LAMMPS_NS::tagint molecule) const = 0;
  // largest stable explicit time step of the wall springs (each bond with its own stiffness
  // factor), over all ranks (collective call)
  virtual double timestep_limit() = 0;
};

// angle_style plantcell/bend: wall bending
class BendingModel {
 protected:
  ~BendingModel() = default;    // not deleted through the interface

 public:
  // largest stable explicit time step of the bending springs, over all ranks (collective call)
  virtual double timestep_limit() = 0;
};

// fix plantcell/fn: fixed neighbourhoods. The pair style takes this half list (local indices,
// special bits encoded as in LAMMPS lists, newton_pair respected) instead of requesting its own;
// it is rebuilt by the fix after every re-neighbouring, before forces are computed.
class NeighborProvider {
 protected:
  ~NeighborProvider() = default;    // not deleted through the interface

 public:
  virtual LAMMPS_NS::NeighList *neighbor_list() = 0;
};

}    // namespace PlantCell

#endif
