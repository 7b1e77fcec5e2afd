/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   The narrow interfaces through which the package's styles talk to each other, and who owns
   what. The model's shared parameters have ONE owner, pair_style plantcell/sph (FluidModel):
   the slab thickness T, the kernel and its smoothing length h, the fluid/wall roles of the atom
   types and the background pressure (which is also the ambient pressure outside the wall
   rings). Every other style reads them from it; a style that also accepts one as a keyword (for
   use without the pair style) refuses a value that differs from the owner's, naming both
   commands (check_owned()).
   Styles find each other by these interfaces (dynamic_cast on force->pair, force->bond,
   force->angle, a hybrid sub-style, a fix or a compute), never by their concrete classes.
   Calls happen at setup or once per evaluation, never per pair. The interfaces have protected
   non-virtual destructors: LAMMPS deletes the styles through their LAMMPS base classes.
   Init order (LAMMPS::init): the pair style first (it takes fix plantcell/fn's list if there is
   one: the fix exists but is initialised later, and rebuilds the list after every
   re-neighboring, before forces are computed), then bond and angle styles, then fixes and
   computes.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_MODEL_H
#define LMP_PLANTCELL_MODEL_H

#include "lmptype.h"
#include "plantcell_kernel.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class NeighList;
}    // namespace LAMMPS_NS

namespace PlantCell {

struct PairRules;
class RingTopology;

// the role of an atom type in the cell model
enum Role : int { NO_ROLE = 0, FLUID = 1, WALL = 2 };

// pair_style plantcell/sph: the cell fluid, its coupling to the walls, and the model's shared
// parameters
class FluidModel {
 protected:
  ~FluidModel() = default;    // not deleted through the interface

 public:
  // out-of-plane slab thickness T of the 2-D model (distance units); masses are slab masses.
  // The given (fresh) value, and the current one (a drying law may change it)
  virtual double given_thickness() const = 0;
  virtual double slab_thickness() const = 0;
  virtual void set_slab_thickness(double thickness) = 0;
  // smoothing length h; every kernel has support 2h
  virtual double smoothing_length() const = 0;
  // the SPH kernel and the EOS background pressure (pressure units) of the run; the background
  // is the ambient pressure outside the wall rings
  virtual KernelKind kernel_kind() const = 0;
  virtual double background_pressure() const = 0;
  // role of an atom type (1..ntypes), from pair_coeff
  virtual Role role(int type) const = 0;
  // per-atom pressure (pressure units) of the last force evaluation, indexed like atom->x
  virtual const double *pressure() const = 0;
  // reference density rho0 of an atom type (mass/volume), and the density at which its pressure
  // exceeds the background by p_gauge (a turgor; pressure units) by its equation of state
  virtual double reference_density(int type) const = 0;
  virtual double density_at_turgor(int type, double p_gauge) const = 0;
  // the type-pair rules of the pair loops (plantcell_pairs.h) and the half list they run on
  // (valid after init)
  virtual const PairRules &pair_rules() const = 0;
  virtual const LAMMPS_NS::NeighList *neighbor_list() const = 0;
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
  // middle-lamella links (bonds between cells) broken so far, all ranks; the drying factors
  // above act on wall bonds only, never on lamella links
  virtual double broken_links() const = 0;
};

// angle_style plantcell/bend: wall bending
class BendingModel {
 protected:
  ~BendingModel() = default;    // not deleted through the interface

 public:
  // largest stable explicit time step of the bending springs, over all ranks (collective call)
  virtual double timestep_limit() = 0;
};

// fix plantcell/fn: fixed neighborhoods. The pair style takes this half list (local indices,
// special bits encoded as in LAMMPS lists, newton_pair respected) instead of requesting its own;
// it is rebuilt by the fix after every re-neighboring, before forces are computed.
class NeighborProvider {
 protected:
  ~NeighborProvider() = default;    // not deleted through the interface

 public:
  virtual LAMMPS_NS::NeighList *neighbor_list() = 0;
  // a drying stage has begun: the provider finds its neighborhoods again at the next
  // re-neighboring if its policy asks for that
  virtual void stage_started() = 0;
};

// compute plantcell/cell: the per-cell metrics (plantcell_columns.h: CellColumn) of the last
// evaluation and the wall rings they are measured on
class CellMetrics {
 protected:
  ~CellMetrics() = default;    // not deleted through the interface

 public:
  // evaluate at this step (collective; once per step however often it is called)
  virtual void evaluate() = 0;
  // per-cell table: row = molecule ID - 1, columns CellColumn; and its cluster reduction
  virtual int cell_count() const = 0;
  virtual const double *cell_row(int cell) const = 0;
  virtual const double *reduced() const = 0;
  // signed wall-polygon area of every cell by molecule ID (> 0: counter-clockwise ring), of the
  // last evaluate() or measure_rings()
  virtual const std::vector<double> &signed_areas() const = 0;
  // the signed areas alone, from the current positions (collective; no other column changes)
  virtual void measure_rings() = 0;
  // the wall rings of the local atoms (rebuilt after every re-neighboring)
  virtual const RingTopology &rings() = 0;
};

// fix plantcell/integrate: what the other styles need to know of the time integration. The
// inertia of an atom type relative to its mass (... wall_inertia F: heavier walls for
// quasi-static relaxation, statics unchanged, the wall springs' stable time step lifted; the
// stable-time-step estimates use the inertial mass), and whether the motion is relaxed towards
// equilibrium (relax fire)
class IntegratorModel {
 protected:
  ~IntegratorModel() = default;    // not deleted through the interface

 public:
  virtual double inertia_factor(int type) const = 0;
  virtual bool relaxes() const = 0;
};

// the integrator model of the run; nullptr if there is none (inertia = mass, no relaxation)
IntegratorModel *find_integrator_model(LAMMPS_NS::LAMMPS *lmp);

// the fluid model of the run: pair_style plantcell/sph itself or its (single) sub-style of pair
// hybrid; nullptr if there is none
FluidModel *find_fluid_model(LAMMPS_NS::LAMMPS *lmp);

// a value that `command` was given for a parameter the fluid model owns: it must equal the
// owner's (relative tolerance 1e-12) or the run stops with an error naming both commands
void check_owned(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const std::string &what,
                 double given, double owned);

}    // namespace PlantCell

#endif
