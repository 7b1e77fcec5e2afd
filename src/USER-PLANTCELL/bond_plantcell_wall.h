/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(plantcell/wall,BondPlantCellWall);
// clang-format on
#else

#ifndef LMP_BOND_PLANTCELL_WALL_H
#define LMP_BOND_PLANTCELL_WALL_H

#include "bond.h"
#include "plantcell_model.h"

#include <vector>

namespace PlantCell {
class ReferenceStore;
}

namespace LAMMPS_NS {

class BondPlantCellWall : public Bond, public PlantCell::WallModel {
 public:
  BondPlantCellWall(class LAMMPS *);
  ~BondPlantCellWall() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;

  // PlantCell::WallModel
  void set_rest_length_factor(double factor) override;
  void set_rest_length_factors(const std::vector<double> &per_molecule) override;
  double rest_length_factor(tagint molecule) const override
  {
    return cell_rest_factor.empty() ? rest_factor : cell_rest_factor[molecule];
  }
  void set_stiffness_factor(double factor) override;
  void set_stiffness_factors(const std::vector<double> &per_molecule) override;
  double stiffness_factor(tagint molecule) const override
  {
    return cell_stiff_factor.empty() ? stiff_factor : cell_stiff_factor[molecule];
  }
  double timestep_limit() override;
  double broken_links() const override { return (double) broken_total; }

 private:
  // per bond type; the stiffness is k_direct + modulus_area / l_ref (one of the two is zero)
  double *k_direct;        // k_s given directly (force/distance), 0 with `modulus`
  double *modulus;         // E_w (pressure), 0 with `k_s`
  double *thickness;       // wall thickness t (distance)
  double *depth;           // out-of-plane thickness T as given (distance), 0: the fluid model's
  PlantCell::FluidModel *fluid;    // owner of T, or nullptr
  double depth_used;               // the model's T that the stiffnesses were computed with
  double *modulus_area;    // E_w t T (force)
  double *rest;            // rest length given (distance); 0: from the initial geometry
  double *prestretch;      // lambda: rest length = initial length / lambda
  double *gamma;           // dashpot coefficient (force time/distance)
  int *lamella;            // 1: a middle-lamella link between cells (the drying factors do not
                           // act on it), 0: a wall segment
  double *break_strain;    // lamella: the link breaks at (r - l0)/l0 > this; 0: never

  double rest_factor, stiff_factor;    // drying: l0 = rest_factor l_ref, k = stiff_factor k_ref
  // per-cell drying factors by molecule ID, instead of the global ones while not empty
  std::vector<double> cell_rest_factor, cell_stiff_factor;
  bool damped;                         // some type has gamma > 0
  bool any_lamella, breakable;         // some type is a lamella / has a break strain
  bigint broken_total;                 // lamella links broken so far (all ranks)
  bigint broken_step;                  // broken on this rank in this step, not yet counted
  bool reference_ready;                // every local bond has its initial length stored
  double *max_length;                  // longest initial length per type (all ranks)
  PlantCell::ReferenceStore *store;    // initial length of every bond, per atom

  void allocate();
  void refresh_stiffness(bool check);
  void ensure_reference();
  // reference rest length and stiffness of a bond of `type` stored at local atom `owner`
  void reference(int type, int owner, tagint partner, double &l_ref, double &k_ref) const;
  void check_cell_factors(const char *what, const std::vector<double> &per_molecule);
  // drying factors of a bond of `type` whose first atom is in cell `molecule`
  double rest_factor_of(int type, tagint molecule) const
  {
    return lamella[type] ? 1.0 : rest_length_factor(molecule);
  }
  double stiffness_factor_of(int type, tagint molecule) const
  {
    return lamella[type] ? 1.0 : stiffness_factor(molecule);
  }
  void break_link(int n, int i1, int i2);
  template <bool DAMPED, bool PER_CELL, bool LAMELLA> void eval(int eflag, int vflag);
};

}    // namespace LAMMPS_NS

#endif
#endif
