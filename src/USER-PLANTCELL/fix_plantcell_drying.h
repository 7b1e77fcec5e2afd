/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/drying,FixPlantCellDrying);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_DRYING_H
#define LMP_FIX_PLANTCELL_DRYING_H

#include "fix.h"
#include "plantcell_columns.h"
#include "plantcell_drying.h"
#include "plantcell_stage_report.h"

#include "plantcell_tissue.h"

#include <string>
#include <vector>

namespace PlantCell {
class CellMetrics;
class FluidModel;
class WallModel;
}    // namespace PlantCell

namespace LAMMPS_NS {

class FixPlantCellDrying : public Fix {
 public:
  FixPlantCellDrying(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void pre_force(int) override {}
  void post_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

 private:
  // settings
  std::string cell_id;
  double solids;                        // solids fraction s of the fresh protoplasm (wet basis)
  PlantCell::ThicknessLaw thickness_law;
  double contraction, stiffening;       // wall laws (plantcell_drying.h)
  int virial_correction;                // 1: the pair's per-cell gradient normalisation
  bool virial_given;                    // given as a keyword, else on with wall rings (init)
  std::string rate_variable;            // atom-style variable of the per-cell rates ("": none)
  bool stage_pause = false;             // end the run at every stage end (checkpoints)

  // state (restart)
  PlantCell::StageControl control;
  double x_applied;           // moisture whose laws the atoms and styles carry
  bigint stage_start;         // time step at which the stage began
  bool have_reference;        // reference (fresh) metrics measured
  double ref_area, ref_diameter, ref_perimeter, ref_roundness;
  // fresh per-cell area, roundness, centroid x and y and diameter (cell c at 5c), the tissue
  // layout from them and its outline area
  std::vector<double> ref_cells;
  PlantCell::TissueLayout layout;
  double ref_tissue_area;
  double ref_fluid_area;    // fresh mean fluid area of a cell
  double fresh_mass;          // fresh total mass of the group
  double thickness_ratio;     // T/T0 (the thickness law; T0 = the pair style's thickness)
  PlantCell::StageReport report;
  // per molecule ID: drying rate of the cell (x_c = 1 - rate (1 - x)); empty without cell_rate
  std::vector<double> cell_rates;

  // run
  PlantCell::CellMetrics *cell;
  PlantCell::FluidModel *fluid;
  std::vector<PlantCell::WallModel *> walls;
  class NeighList *list;
  double ambient;             // pressure outside the wall rings: the pair's background
  bool stopped_run;
  bool rates_evaluated;       // the variable evaluated by this fix instance
  double stage_wall_start;     // MPI_Wtime() at the start of the current stage or run
  double stage_wall_before;    // wall time of the current stage in earlier runs (s)
  std::vector<double> before;    // summation densities before a mass change, per local atom
  int comm_stage;                // what pack_forward_comm sends

  // stage control
  void setup_schedule();    // setup() while stages remain
  void begin_stage();
  void ramp_on();
  void finish_stage(bool converged);
  // law application
  void apply_stage(double x);
  void apply_wall_laws();
  void set_thickness(double t);
  void update_gradient_factors(bool report);
  void evaluate_cell_rates();
  double moisture_of_cell(double x, tagint molecule) const;
  // measurement and reporting
  const double *measure();
  void take_reference(const double *metrics);
  void set_layout();
  void fill_tissue_columns(PlantCell::StageReport::Row &row, double area_ratio);
  void check_finite(const double *metrics, const char *where);
  void fill_row(bool converged, PlantCell::StageReport::Row &row);
  double neighbor_tension();
  void summation_densities(std::vector<double> &out);
  double group_mass();
  double kinetic_energy();
  double force_residual(const double *);
  double min_pair_distance();
  void fluid_margin(double &fluid_area, double &margin) const;
  tagint max_molecule() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
