/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/drying,FixPlantCellDrying);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_DRYING_H
#define LMP_FIX_PLANTCELL_DRYING_H

#include "fix.h"
#include "plantcell_drying.h"
#include "plantcell_kernel.h"

#include <string>
#include <vector>

namespace PlantCell {
class FluidModel;
class WallModel;
}    // namespace PlantCell

namespace LAMMPS_NS {

class FixPlantCellDrying : public Fix {
 public:
  // columns of a stage row (file, global array; the global vector is the last finished row)
  enum Column {
    STAGE, MOISTURE, AREA_RATIO, DIAMETER_RATIO, PERIMETER_RATIO, ROUNDNESS_RATIO, ELONGATION,
    COMPACTNESS, TURGOR, DENSITY, CONSISTENCY, LEAKS, MIN_DISTANCE, NEIGH_MAX, MASS_RATIO,
    THICKNESS, STEPS, CONVERGED, WALL_TIME, NEIGHBOUR_LOAD, NCOLUMNS
  };

  FixPlantCellDrying(class LAMMPS *, int, char **);
  ~FixPlantCellDrying() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void setup_pre_force(int) override;
  void pre_force(int) override {}
  void post_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

 private:
  // settings
  std::vector<double> schedule;
  std::string cell_id;
  double solids;                        // solids fraction s of the fresh protoplasm (wet basis)
  PlantCell::ThicknessLaw thickness_law;
  double contraction, stiffening;       // wall laws (plantcell_drying.h)
  PlantCell::KernelKind kernel;         // of the summation density (the pair style's kernel)
  bool kernel_given, ambient_given;     // given as keywords, else the pair style's at init
  double ke_tol, area_tol;
  bigint max_steps;                     // step cap per stage
  int ramp;                             // increments of x per stage, one per check
  double ambient;                       // pressure outside the wall rings (= pair background)
  int virial_correction;                // 1: the pair's per-cell gradient normalisation
  bool virial_given;                    // given as a keyword, else on with wall rings (init)
  bool rings_needed() const { return ambient > 0.0 || virial_correction; }
  std::string rate_variable;            // atom-style variable of the per-cell rates ("": none)
  FILE *fp;

  // state (restart)
  int stage;                  // index of the stage being relaxed; = schedule size when done
  double x_applied;           // moisture whose laws the atoms and styles carry
  int ramp_step;              // increments of the stage applied so far
  bigint stage_start;         // time step at which the stage began
  bool have_reference;        // reference (fresh) metrics measured
  double ref_area, ref_diameter, ref_perimeter, ref_roundness;
  double fresh_mass;          // fresh total mass of the group
  double fresh_thickness, thickness;    // slab thickness T0 and now
  PlantCell::StageConvergence convergence;
  std::vector<double> rows;   // finished stages, NCOLUMNS each
  // per molecule ID: drying rate of the cell (x_c = 1 - rate (1 - x)); empty without cell_rate
  std::vector<double> cell_rates;

  // run
  class Compute *cell;
  PlantCell::FluidModel *fluid;
  std::vector<PlantCell::WallModel *> walls;
  class NeighList *list;
  bool stopped_run;
  bool rates_evaluated;    // the variable evaluated by this fix instance
  double stage_wall_start;
  std::vector<double> before;    // summation densities before a mass change, per local atom
  int comm_stage;                // what pack_forward_comm sends
  std::vector<double> ring_sense;    // per molecule ID: +1 counter-clockwise ring, -1 clockwise
  std::vector<double> ring_area;     // per molecule ID: area of the wall polygon

  bool ring_neighbours(int i, int &prev, int &next) const;
  // every local wall atom with its ring neighbours (local or ghost indices), valid until the next
  // re-neighbouring: the ambient load of every step and the ring areas without ID look-ups
  struct RingLink {
    int atom, prev, next;
  };
  std::vector<RingLink> ring_links;
  void measure_rings();
  void update_gradient_factors(bool report);
  void evaluate_cell_rates();
  double moisture_of_cell(double x, tagint molecule) const;
  tagint max_molecule() const;
  void apply_stage(double x);
  void ramp_on();
  double stage_x_from() const;
  void set_thickness(double t);
  void apply_wall_laws();
  void summation_densities(std::vector<double> &out);
  double group_mass();
  double kinetic_energy();
  double min_pair_distance();
  void finish_stage(bool converged);
  void write_header();
  void write_row(const double *row);
  std::vector<double> metrics();
  double neighbour_tension();
};

}    // namespace LAMMPS_NS

#endif
#endif
