/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(plantcell/sph,PairPlantCellSPH);
// clang-format on
#else

#ifndef LMP_PAIR_PLANTCELL_SPH_H
#define LMP_PAIR_PLANTCELL_SPH_H

#include "pair.h"
#include "plantcell_eos.h"
#include "plantcell_kernel.h"
#include "plantcell_model.h"
#include "plantcell_pairs.h"
#include "plantcell_wall_contact.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairPlantCellSPH : public Pair, public PlantCell::FluidModel {
 public:
  PairPlantCellSPH(class LAMMPS *);
  ~PairPlantCellSPH() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void setup() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // PlantCell::FluidModel
  double given_thickness() const override { return thickness; }
  double slab_thickness() const override { return current_thickness; }
  void set_slab_thickness(double t) override;
  double smoothing_length() const override { return h; }
  PlantCell::KernelKind kernel_kind() const override { return kernel; }
  double background_pressure() const override { return p_background; }
  PlantCell::Role role(int type) const override
  {
    return type >= 1 && type < (int) types.size() ? (PlantCell::Role) types[type].role
                                                  : PlantCell::NO_ROLE;
  }
  const double *pressure() const override { return atom_pressure; }
  double reference_density(int type) const override { return types[type].rho0; }
  double density_at_turgor(int type, double p_gauge) const override;
  const PlantCell::PairRules &pair_rules() const override { return rules; }
  const NeighList *neighbor_list() const override { return external_list ? external_list : list; }
  void density_rate(double *rate, double lag) override;
  void set_gradient_factors(const std::vector<double> &per_molecule) override;

 private:
  struct TypeProps {
    int role = PlantCell::NO_ROLE;
    double rho0 = 0.0, bulk_modulus = 0.0;
  };
  struct PairCoeffs {
    double viscosity = 0.0;    // dynamic viscosity mu of the Morris term
    double alpha = 0.0;        // Monaghan artificial viscosity
    PlantCell::ContactLaw boundary, contact, adhesion;
  };

  // settings
  double h;                   // smoothing length; kernel support (cutoff) 2h
  PlantCell::KernelKind kernel;
  double thickness;           // slab thickness T as given (2-D)
  double current_thickness;   // T now (a drying law may change it)
  PlantCell::EOSKind eos_kind;
  double gamma, p_background;
  int dt_check;
  // fluid-wall SPH pairs: 0 both particles' own pressures; 1 the wall particle takes the
  // pressure and density of its fluid partner (mirror)
  int wall_mirror;
  // blow-up guard: every step each local atom's density must lie in [lo, hi] rho0 of its type,
  // its speed below guard_speed (<= 0: the largest sound speed at rho0) and its force be finite
  int guard;
  double guard_lo, guard_hi, guard_speed;

  // coefficients, index type (1..ntypes) or pair_index(i, j)
  std::vector<TypeProps> types;
  std::vector<PairCoeffs> coeffs;

  // derived at init, per pair_index(i, j)
  std::vector<PlantCell::EOS> eos;               // per type
  std::vector<unsigned char> terms_same, terms_other;
  std::vector<PlantCell::ContactLaw> law_same, law_other;
  std::vector<double> visc2;                      // 2 mu
  std::vector<double> alpha_c;                    // alpha * mean sound speed of the type pair
  // weights of i's and j's side of an SPH pair: w_i P_i/rho_i^2 + w_j P_j/rho_j^2 in the
  // pressure term, w_i m_j (resp. w_j m_i) in i's (j's) continuity sum; 1 1, a mirrored
  // fluid-wall pair 2 0 (fluid i) or 0 2; two per pair_index(i, j)
  std::vector<double> side_weights;
  bool any_artvisc, any_law;
  PlantCell::PairRules rules;    // views of the tables above, for the pair loops
  double inv_thickness;
  std::vector<double> gradient_factors;    // per molecule ID, set by fix plantcell/drying
  bool info_printed;
  double printed_dt;
  std::vector<double> rho_lo, rho_hi;    // per type: the guard's density bounds
  double guard_speed_sq;

  // per-atom, local + ghost
  int nmax;
  double *atom_pressure, *p_over_rho2, *inv_rho;    // per local and ghost atom, each step

  class NeighList *external_list;    // fix plantcell/fn's half list, or nullptr: LAMMPS's

  int ntypes_p1;    // atom->ntypes + 1 at allocation: row length of the per-type-pair arrays
  int pair_index(int i, int j) const { return i * ntypes_p1 + j; }
  void allocate();
  void apply_keywords(int i, int j, int narg, char **arg, bool diagonal, double length_scale);
  void read_parameter_file(const std::string &file, const std::vector<std::string> &names);
  void update_pressure();
  [[noreturn]] void guard_failure(int i, const std::string &quantity) const;
  void check_forces() const;
  void tally_elastic_energy(const class NeighList *l);
  void check_timestep();
  std::vector<double> pack_parameters() const;
  void unpack_parameters(const std::vector<double> &buf);

  template <class K> void dispatch(const PlantCell::BoundKernel<K> &w, const class NeighList *l);
  template <class K, bool ARTVISC, bool LAWS, bool EVFLAG>
  void eval(const PlantCell::BoundKernel<K> &w, const class NeighList *l);
  // the factor of the kernel gradients of the SPH sums of cell m: 1/T (2-D slab) times the cell's
  // gradient normalisation (SPH acts within a cell only, so one factor per pair: i's)
  double sph_scale(tagint m) const
  {
    return m < (tagint) gradient_factors.size() ? inv_thickness * gradient_factors[m]
                                                : inv_thickness;
  }
  template <class K>
  void continuity_sum(const PlantCell::BoundKernel<K> &w, const class NeighList *l, double *rate,
                      double lag) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
