/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   fix plantcell/drying: steps the normalised moisture x = X/X0 through a schedule of quasi-static
   stages inside one run, in three parts:
   - stage control (PlantCell::StageControl): each stage's change of x enters in `ramp`
     increments, one per check; the stage ends when the kinetic energy has fallen below ke_tol
     times its stage peak and the mean cell area of the compute plantcell/cell changed less than
     area_tol between checks, or at its step cap (a warning); after the last stage the fix ends
     the run (as fix halt does);
   - law application: the laws of plantcell_drying.h as functions of x alone. The group's
     masses follow m/m0 = s + (1 - s) x; every atom's rho is rescaled by the ratio of its SPH
     summation density after/before the mass change (rho stays what the continuity equation
     would have carried with the new masses); the wall rest length and stiffness factors go to
     PlantCell::WallModel; with the isotropic thickness law the slab thickness of the fluid model
     follows T/T0 = (A/A0)^(1/2) at every check (rho ~ 1/T rescaled with it);
   - reporting (PlantCell::StageReport): a row of stage metrics per stage to the file, the log
     and the global array.
   Every wall ring carries the pair style's background pressure on its outside (a force
   P T |x_{k+1} - x_{k-1}|/2 on wall particle k along the inward polygon normal): the ambient
   pressure that keeps the fluid's absolute pressure positive (no tensile clumping when the
   turgor falls to zero) while the wall carries only the gauge turgor, which the rows report.
   With virial_correction (default with wall rings) the fix sets, at every check, the pair
   style's kernel-gradient factor of every cell to kappa = A / sum_i V_i G_i
   (plantcell_gradient.h), so that the SPH fluid transmits its whole pressure to the wall.
   With cell_rate v_name every cell (molecule ID) dries at its own rate r_c, taken once from an
   atom-style variable: the cell follows its own moisture x_c = 1 - r_c (1 - x).
   The default laws are calibrated on the seven-cell scene (doc page: Calibration).
------------------------------------------------------------------------- */

#include "fix_plantcell_drying.h"

#include "atom.h"
#include "bond.h"
#include "bond_hybrid.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "plantcell_compat.h"
#include "plantcell_gradient.h"
#include "plantcell_kernel.h"
#include "plantcell_model.h"
#include "plantcell_rhosum.h"
#include "plantcell_rings.h"
#include "plantcell_virials.h"
#include "timer.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace PlantCell;

namespace {
std::string joined(const std::vector<double> &values)
{
  std::string s;
  for (double v : values) s += (s.empty() ? "" : " ") + fmt::format("{}", v);
  return s;
}
// calibrated on the seven-cell scene against the published seven-cell drying table (doc page
// fix plantcell/drying, Calibration)
constexpr double DEFAULT_SOLIDS = 0.48, DEFAULT_CONTRACTION = 0.16;
// version of the restart record (1: no per-cell rates; 2: the thickness and the kernel kept by
// the fix; 3: the fluid model owns them, rows carry their column count; 4: the fresh per-cell
// metrics of the tissue columns; 5: the fresh fluid area; 6: the wall time of the current stage in
// earlier runs, appended, so that a format-5 record still reads)
constexpr int RESTART_FORMAT = 6, RESTART_FORMAT_NO_WALL_TIME = 5;
// smallest distance of two group atoms of one cell, over the spacing, below which the stage end
// warns of paired fluid: sound stages of the examples stay at 0.76 or more, paired ones fall to 0
constexpr double PAIRED_SPACING = 0.5;
enum CommStage { COMM_MASS, COMM_RHO };

// the keywords' settings before the stage control exists
struct Settings {
  std::vector<double> schedule{1.0, 0.8, 0.6, 0.4, 0.2};
  double ke_tol = 1e-3, area_tol = 1e-5, force_tol = HUGE_VAL;
  bigint max_steps = 50000;
  int ramp = 20;
};
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group plantcell/drying cell CELL_ID [schedule x1 x2 ...] [solids S]
       [thickness plane|isotropic] [contraction C] [stiffening K] [every N]
       [ke_tol F] [area_tol F] [force_tol F] [max_steps N] [ramp M] [virial_correction yes|no]
       [cell_rate v_NAME] [file NAME]
------------------------------------------------------------------------- */

FixPlantCellDrying::FixPlantCellDrying(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), solids(DEFAULT_SOLIDS), thickness_law(ThicknessLaw::PLANE_STRAIN),
    contraction(DEFAULT_CONTRACTION), stiffening(0.0), virial_correction(0), virial_given(false), control({1.0}, 1, 1, 1e-3, 1e-5), x_applied(1.0),
    stage_start(-1), have_reference(false), ref_area(0.0), ref_diameter(0.0), ref_perimeter(0.0),
    ref_roundness(0.0), ref_tissue_area(0.0), ref_fluid_area(0.0), fresh_mass(0.0), thickness_ratio(1.0), cell(nullptr), fluid(nullptr),
    list(nullptr), ambient(0.0), stopped_run(false), rates_evaluated(false),
    stage_wall_start(0.0), stage_wall_before(0.0), comm_stage(COMM_MASS)
{
  if (narg < 5 || strcmp(arg[3], "cell") != 0)
    error->all(FLERR,
               "Illegal fix plantcell/drying command: expected 'fix ID group "
               "plantcell/drying cell CELL_ID keyword value ...'");
  cell_id = arg[4];
  std::string file;
  Settings set;
  nevery = 100;
  int iarg = 5;
  auto value = [&](const char *what) {
    if (iarg + 2 > narg) error->all(FLERR, "Fix plantcell/drying: missing value of {}", what);
    return arg[iarg + 1];
  };
  auto yes_no = [&](const char *what) {
    const std::string flag = value(what);
    if (flag != "yes" && flag != "no")
      error->all(FLERR, "Fix plantcell/drying: {} '{}' must be yes or no", what, flag);
    return flag == "yes";
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "schedule") {
      set.schedule.clear();
      iarg++;
      while (iarg < narg && utils::is_double(arg[iarg]))
        set.schedule.push_back(utils::numeric(FLERR, arg[iarg++], false, lmp));
      const int bad = invalid_schedule_entry(set.schedule);
      if (set.schedule.empty())
        error->all(FLERR, "Fix plantcell/drying: schedule needs at least one moisture x = X/X0");
      if (bad >= 0)
        error->all(FLERR,
                   "Fix plantcell/drying: schedule entry {} (x = {}) must lie in (0, 1] "
                   "and below the entry before it: the schedule is a strictly decreasing list "
                   "of X/X0",
                   bad + 1, set.schedule[bad]);
      continue;
    } else if (key == "solids") {
      solids = utils::numeric(FLERR, value("solids"), false, lmp);
      if (solids < 0.0 || solids >= 1.0)
        error->all(FLERR, "Fix plantcell/drying: solids fraction {} must be in [0, 1)", solids);
    } else if (key == "thickness") {
      const std::string law = value("thickness");
      if (law == "plane")
        thickness_law = ThicknessLaw::PLANE_STRAIN;
      else if (law == "isotropic")
        thickness_law = ThicknessLaw::ISOTROPIC;
      else
        error->all(FLERR, "Fix plantcell/drying: thickness law '{}' must be plane or isotropic",
                   law);
    } else if (key == "contraction") {
      contraction = utils::numeric(FLERR, value("contraction"), false, lmp);
      if (contraction < 0.0 || contraction >= 1.0)
        error->all(FLERR, "Fix plantcell/drying: wall contraction {} must be in [0, 1)",
                   contraction);
    } else if (key == "stiffening") {
      stiffening = utils::numeric(FLERR, value("stiffening"), false, lmp);
      if (stiffening < 0.0)
        error->all(FLERR, "Fix plantcell/drying: wall stiffening {} must be >= 0", stiffening);
    } else if (key == "every") {
      nevery = utils::inumeric(FLERR, value("every"), false, lmp);
      if (nevery <= 0) error->all(FLERR, "Fix plantcell/drying: every {} must be > 0", nevery);
    } else if (key == "ke_tol") {
      set.ke_tol = utils::numeric(FLERR, value("ke_tol"), false, lmp);
      if (!(set.ke_tol > 0.0 && set.ke_tol <= 1.0))
        error->all(FLERR,
                   "Fix plantcell/drying: ke_tol {} must be in (0, 1] (1: no kinetic-energy test)",
                   set.ke_tol);
    } else if (key == "area_tol") {
      set.area_tol = utils::numeric(FLERR, value("area_tol"), false, lmp);
      if (set.area_tol <= 0.0)
        error->all(FLERR, "Fix plantcell/drying: area_tol {} must be > 0", set.area_tol);
    } else if (key == "force_tol") {
      set.force_tol = utils::numeric(FLERR, value("force_tol"), false, lmp);
      if (!(set.force_tol > 0.0) || !std::isfinite(set.force_tol))
        error->all(FLERR, "Fix plantcell/drying: force_tol {} must be > 0", set.force_tol);
    } else if (key == "max_steps") {
      set.max_steps = utils::bnumeric(FLERR, value("max_steps"), false, lmp);
      if (set.max_steps <= 0)
        error->all(FLERR, "Fix plantcell/drying: max_steps {} must be > 0", set.max_steps);
    } else if (key == "ramp") {
      set.ramp = utils::inumeric(FLERR, value("ramp"), false, lmp);
      if (set.ramp <= 0) error->all(FLERR, "Fix plantcell/drying: ramp {} must be > 0", set.ramp);
    } else if (key == "virial_correction") {
      virial_given = true;
      virial_correction = yes_no("virial_correction") ? 1 : 0;
    } else if (key == "cell_rate") {
      const std::string name = value("cell_rate");
      if (name.rfind("v_", 0) != 0 || name.size() < 3)
        error->all(FLERR,
                   "Fix plantcell/drying: cell_rate '{}' must name an atom-style variable as "
                   "v_name",
                   name);
      rate_variable = name.substr(2);
    } else if (key == "file") {
      file = value("file");
    } else if (key == "stage_pause") {
      stage_pause = yes_no("stage_pause");
    } else
      error->all(FLERR, "Fix plantcell/drying: unknown keyword '{}'", key);
    iarg += 2;
  }
  // the wall rest length must stay positive at the driest stage
  if (rest_length_factor(set.schedule.back(), contraction) <= 0.0)
    error->all(FLERR, "Fix plantcell/drying: contraction {} leaves no wall at x = {}", contraction,
               set.schedule.back());
  if (set.max_steps <= (bigint) set.ramp * nevery)
    error->all(FLERR,
               "Fix plantcell/drying: max_steps {} leaves no relaxation after the ramp of "
               "{} increments every {} steps",
               set.max_steps, set.ramp, nevery);
  control =
      StageControl(set.schedule, set.ramp, set.max_steps, set.ke_tol, set.area_tol, set.force_tol);

  scalar_flag = 1;    // stages not yet finished (0: the schedule is done)
  extscalar = 0;
  vector_flag = 1;
  size_vector = StageCol::COUNT;
  array_flag = 1;
  size_array_rows = (int) set.schedule.size();
  size_array_cols = StageCol::COUNT;
  global_freq = 1;
  extvector = extarray = 0;
  restart_global = 1;
  comm_forward = 1;
  dynamic_group_allow = 0;

  if (!file.empty() && comm->me == 0 && !report.open(file, id))
    PlantCellCompat::error_one(lmp, FLERR,
                               fmt::format("Fix plantcell/drying: cannot open file {}", file));
}

/* ---------------------------------------------------------------------- */

int FixPlantCellDrying::setmask()
{
  // PRE_FORCE only for setup_pre_force: the factors of the setup forces (pre_force is empty)
  return END_OF_STEP | POST_FORCE | PRE_FORCE;
}

/* ----------------------------------------------------------------------
   the gradient factors before the setup forces, from the current state (after read_restart the
   pair style starts without them; an uninterrupted run measured the same state at its last
   check)
------------------------------------------------------------------------- */

void FixPlantCellDrying::setup_pre_force(int)
{
  if (control.done() || !virial_correction) return;
  cell->measure_rings();
  update_gradient_factors(true);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::init()
{
  const int icompute = modify->find_compute(cell_id);
  if (icompute < 0) error->all(FLERR, "Fix plantcell/drying: compute {} does not exist", cell_id);
  cell = dynamic_cast<CellMetrics *>(modify->compute[icompute]);
  if (!cell)
    error->all(FLERR, "Fix plantcell/drying: compute {} is style {}, not plantcell/cell", cell_id,
               modify->compute[icompute]->style);

  fluid = find_fluid_model(lmp);
  if (!fluid)
    error->all(FLERR,
               "Fix plantcell/drying requires pair_style plantcell/sph (also as a hybrid "
               "sub-style)");
  // with wall rings (bonds and cell IDs) the pair's background is the pressure outside the
  // rings, and the virial correction is on by default, so that the wall carries the gauge turgor
  const bool have_rings = atom->molecular != Atom::ATOMIC && atom->molecule_flag;
  ambient = have_rings ? fluid->background_pressure() : 0.0;
  if (!virial_given) virial_correction = have_rings ? 1 : 0;

  walls.clear();
  if (auto hybrid = dynamic_cast<BondHybrid *>(force->bond)) {
    for (int k = 0; k < hybrid->nstyles; k++)
      if (auto w = dynamic_cast<WallModel *>(hybrid->styles[k])) walls.push_back(w);
  } else if (auto w = dynamic_cast<WallModel *>(force->bond))
    walls.push_back(w);
  if (walls.empty() && (contraction > 0.0 || stiffening > 0.0))
    error->all(FLERR,
               "Fix plantcell/drying: wall contraction {} or stiffening {} needs "
               "bond_style plantcell/wall",
               contraction, stiffening);

  // per-type masses dry every atom of the type: the group must hold all of them
  if (!atom->rmass_flag) {
    const int ntypes = atom->ntypes;
    std::vector<bigint> local(2 * (ntypes + 1), 0), total(2 * (ntypes + 1), 0);
    for (int i = 0; i < atom->nlocal; i++) {
      local[atom->type[i]]++;
      if (atom->mask[i] & groupbit) local[ntypes + 1 + atom->type[i]]++;
    }
    MPI_Allreduce(local.data(), total.data(), 2 * (ntypes + 1), MPI_LMP_BIGINT, MPI_SUM, world);
    for (int t = 1; t <= ntypes; t++) {
      const bigint in_group = total[ntypes + 1 + t];
      if (in_group > 0 && in_group < total[t])
        error->all(FLERR,
                   "Fix plantcell/drying: atom type {} has {} of its {} atoms outside "
                   "group {}; per-type masses would dry them too: put the whole type in the "
                   "group or use per-atom masses (fix property/atom rmass)",
                   t, total[t] - in_group, total[t], group->names[igroup]);
    }
  }

  if (!rate_variable.empty()) {
    const int ivar = input->variable->find(rate_variable.c_str());
    if (ivar < 0)
      error->all(FLERR, "Fix plantcell/drying: variable {} of cell_rate does not exist",
                 rate_variable);
    if (!input->variable->atomstyle(ivar))
      error->all(FLERR, "Fix plantcell/drying: variable {} of cell_rate is not atom-style",
                 rate_variable);
    if (!atom->molecule_flag)
      error->all(FLERR, "Fix plantcell/drying: cell_rate needs molecule IDs (the cells)");
    if (!atom->rmass_flag)
      error->all(FLERR,
                 "Fix plantcell/drying: cell_rate needs per-atom masses (fix property/atom "
                 "rmass or an atom style with rmass): per-type masses cannot follow per-cell "
                 "rates");
  }
  // a restart mid-schedule continues the masses of the rates it was run with
  if (x_applied < 1.0 && rate_variable.empty() != cell_rates.empty())
    error->all(FLERR,
               "Fix plantcell/drying: the restart file continues a drying {} cell_rate at "
               "x = {}; the fix must be defined {} it too",
               cell_rates.empty() ? "without" : "with", x_applied,
               cell_rates.empty() ? "without" : "with");
  if (rate_variable.empty()) cell_rates.clear();

  if (virial_correction && !have_rings)
    error->all(FLERR,
               "Fix plantcell/drying: virial_correction needs the wall rings' bonds and "
               "molecule IDs (cells)");

  bool damped = false;
  for (int ifix = 0; ifix < modify->nfix; ifix++)
    if (strcmp(modify->fix[ifix]->style, "viscous") == 0) damped = true;
  const IntegratorModel *integrator = find_integrator_model(lmp);
  if (integrator && integrator->relaxes()) damped = true;
  if (!damped && comm->me == 0)
    error->warning(FLERR,
                   "Fix plantcell/drying: no fix viscous and no fix plantcell/integrate relax "
                   "fire: the stages relax by the fluid "
                   "viscosity alone and may end at the step cap");

  const double h = fluid->smoothing_length();
  const double list_cutoff = KERNEL_SUPPORT * h + neighbor->skin;
  PlantCellCompat::request_list(neighbor, this, instance_me,
                                PlantCellCompat::ListKind::FULL_OCCASIONAL, list_cutoff);

  // the styles carry the state of x_applied (also when they were re-defined after read_restart)
  fluid->set_slab_thickness(fluid->given_thickness() * thickness_ratio);
  apply_wall_laws();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::setup(int)
{
  stage_wall_start = MPI_Wtime();
  if (!control.done()) setup_schedule();
  // the setup forces carry the ambient load as every step's do, also in a run after the schedule
  if (ambient > 0.0) {
    cell->measure_rings();
    post_force(0);
  }
}

/* ----------------------------------------------------------------------
   the first setup takes the input state as fresh (x = 1); each setup enters the current stage
   if its laws are not applied yet
------------------------------------------------------------------------- */

void FixPlantCellDrying::setup_schedule()
{
  if (!rate_variable.empty() && !rates_evaluated) evaluate_cell_rates();
  if (fresh_mass == 0.0) {
    fresh_mass = group_mass();
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "Fix plantcell/drying: {} stages, x = {}; fresh group mass {:.10g}, "
                     "slab thickness {}\n",
                     control.schedule().size(), joined(control.schedule()), fresh_mass,
                     fluid->given_thickness());
  }
  // the masses must fill the cells at the slab thickness of the fluid model: a scene built for
  // another thickness would give every pressure and wall force wrong
  const double fill = measure()[CellCol::FLUID_FILL];
  if (fill > 0.0 && !(fill > 0.5 && fill < 1.5))
    error->all(FLERR,
               "Fix plantcell/drying: the fluid particles' volume sum m/(rho T) is {:.4g} "
               "times the cell area x slab thickness T = {} (expected about 1): the masses "
               "were made for another slab thickness than pair_style plantcell/sph's",
               fill, fluid->slab_thickness());
  // without a fresh stage (x = 1) in the schedule the input state is the reference
  if (!have_reference && control.schedule()[0] < 1.0) take_reference(measure());
  if (stage_start < 0) {
    stage_start = update->ntimestep;
    control.start_stage();
    begin_stage();
  }
}

/* ----------------------------------------------------------------------
   largest molecule ID of all atoms (collective; 0 without molecule IDs)
------------------------------------------------------------------------- */

tagint FixPlantCellDrying::max_molecule() const
{
  tagint local = 0, largest = 0;
  if (atom->molecule_flag)
    for (int i = 0; i < atom->nlocal; i++) local = MAX(local, atom->molecule[i]);
  MPI_Allreduce(&local, &largest, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  return largest;
}

/* ----------------------------------------------------------------------
   the per-cell rates from the atom-style variable on the group's atoms: one positive value per
   cell (its atoms must agree; min and max reduced over the ranks, so the result is exact and
   independent of the atom order), 1 for cells without group atoms; every cell must keep some
   water through the whole schedule. After read_restart mid-schedule the variable must give the
   rates the state was dried with.
------------------------------------------------------------------------- */

void FixPlantCellDrying::evaluate_cell_rates()
{
  const std::vector<double> &schedule = control.schedule();
  const int nlocal = atom->nlocal;
  std::vector<double> value(nlocal + 1, 0.0);
  modify->clearstep_compute();
  input->variable->compute_atom(input->variable->find(rate_variable.c_str()), igroup, value.data(),
                                1, 0);
  modify->addstep_compute(update->ntimestep + 1);

  const tagint ncells = max_molecule() + 1;
  std::vector<double> lo_local(ncells, HUGE_VAL), hi_local(ncells, -HUGE_VAL), lo(ncells),
      hi(ncells);
  const tagint *mol = atom->molecule;
  for (int i = 0; i < nlocal; i++)
    if (atom->mask[i] & groupbit) {
      lo_local[mol[i]] = MIN(lo_local[mol[i]], value[i]);
      hi_local[mol[i]] = MAX(hi_local[mol[i]], value[i]);
    }
  MPI_Allreduce(lo_local.data(), lo.data(), (int) ncells, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi_local.data(), hi.data(), (int) ncells, MPI_DOUBLE, MPI_MAX, world);

  std::vector<double> rates(ncells, 1.0);
  double slowest = HUGE_VAL, fastest = -HUGE_VAL;
  for (tagint m = 0; m < ncells; m++) {
    if (lo[m] > hi[m]) continue;    // no atom of the group: the schedule's pace
    if (lo[m] != hi[m])
      error->all(FLERR,
                 "Fix plantcell/drying {}: cell_rate v_{} differs within cell {} (molecule ID): "
                 "{} and {}; give every atom of a cell the same rate",
                 id, rate_variable, m, lo[m], hi[m]);
    const double rate = lo[m];
    if (!(rate > 0.0))
      error->all(FLERR, "Fix plantcell/drying {}: cell_rate {} of cell {} must be > 0", id, rate,
                 m);
    const int k = first_stage_beyond_dry(schedule, rate);
    if (k >= 0)
      error->all(FLERR,
                 "Fix plantcell/drying {}: cell {} at cell_rate {} has no water left at stage {} "
                 "(x = {}): its moisture 1 - rate (1 - x) = {} must be > 0",
                 id, m, rate, k + 1, schedule[k], cell_moisture(schedule[k], rate));
    rates[m] = rate;
    slowest = MIN(slowest, rate);
    fastest = MAX(fastest, rate);
  }
  if (x_applied < 1.0)
    for (tagint m = 0; m < ncells; m++) {
      const double stored = m < (tagint) cell_rates.size() ? cell_rates[m] : 1.0;
      if (rates[m] != stored)
        error->all(FLERR,
                   "Fix plantcell/drying {}: cell {} has cell_rate {} but the restart file "
                   "continues it at rate {}",
                   id, m, rates[m], stored);
    }
  cell_rates = rates;
  rates_evaluated = true;
  if (comm->me == 0 && slowest <= fastest)
    utils::logmesg(
        lmp,
        "Fix plantcell/drying: cell rates (v_{}) {:.6g} to {:.6g}: driest cell at x = {:.6g}\n",
        rate_variable, slowest, fastest, cell_moisture(schedule.back(), fastest));
}

/* ----------------------------------------------------------------------
   the moisture of cell (molecule ID) m at the schedule's moisture x
------------------------------------------------------------------------- */

double FixPlantCellDrying::moisture_of_cell(double x, tagint m) const
{
  return cell_rates.empty() ? x : cell_moisture(x, cell_rates[m]);
}

/* ----------------------------------------------------------------------
   the pair's gradient factor of every cell: kappa = A / sum_i V_i G_i (the ring areas of the
   compute's last measurement)
------------------------------------------------------------------------- */

void FixPlantCellDrying::update_gradient_factors(bool report_range)
{
  const std::vector<double> &area = cell->signed_areas();
  std::vector<double> volumes(area.size(), 0.0), factors(area.size(), 1.0);
  cell_virial_volumes(lmp, *fluid, volumes);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (size_t m = 0; m < factors.size(); m++) {
    const double a = std::fabs(area[m]);
    // quantised to 2^-30: the areas and volumes are reduced over the ranks in a rank-dependent
    // order, and their last-bit differences, fed back through the forces, would make the stage
    // rows depend on the number of ranks
    factors[m] = std::ldexp(std::round(std::ldexp(virial_normalisation(a, volumes[m]), 30)), -30);
    if (a > 0.0) {
      lo = MIN(lo, factors[m]);
      hi = MAX(hi, factors[m]);
    }
  }
  fluid->set_gradient_factors(factors);
  if (report_range && comm->me == 0 && lo <= hi)
    utils::logmesg(lmp,
                   "Fix plantcell/drying: virial correction: kernel gradients of each cell x "
                   "A / sum V G = {:.6f} to {:.6f}\n",
                   lo, hi);
}

/* ----------------------------------------------------------------------
   the ambient pressure on the outside of every wall ring: each wall particle carries the load of
   half of its two edges, P T (x_next - x_prev)/2 turned to the inward normal
------------------------------------------------------------------------- */

void FixPlantCellDrying::post_force(int)
{
  if (ambient <= 0.0) return;
  const double load = 0.5 * ambient * fluid->slab_thickness();
  const double *const *x = atom->x;
  double **f = atom->f;
  const tagint *mol = atom->molecule;
  const std::vector<double> &area = cell->signed_areas();
  for (const RingTopology::Link &link : cell->rings().links()) {
    const int i = link.atom;
    const tagint m = mol[i];
    const double sense =
        m < (tagint) area.size() ? (area[m] > 0.0 ? 1.0 : (area[m] < 0.0 ? -1.0 : 0.0)) : 0.0;
    const double dx = x[link.next][0] - x[link.prev][0], dy = x[link.next][1] - x[link.prev][1];
    // counter-clockwise ring: (dy, -dx) points outwards
    f[i][0] -= sense * load * dy;
    f[i][1] += sense * load * dx;
  }
}

/* ----------------------------------------------------------------------
   a stage begins: fixed neighborhoods found again where their policy asks for it at every
   stage (fix plantcell/fn rebuild run), then the stage's first increment
------------------------------------------------------------------------- */

void FixPlantCellDrying::begin_stage()
{
  for (int ifix = 0; ifix < modify->nfix; ifix++)
    if (auto fn = dynamic_cast<NeighborProvider *>(modify->fix[ifix])) fn->stage_started();
  ramp_on();
}

/* ----------------------------------------------------------------------
   the next increment of x towards the stage's x (StageControl)
------------------------------------------------------------------------- */

void FixPlantCellDrying::ramp_on()
{
  double x;
  if (control.next_increment(x)) apply_stage(x);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::end_of_step()
{
  if (control.done()) return;
  const double *m = measure();
  // the cells change shape: the fluid follows its wall
  if (virial_correction) update_gradient_factors(false);
  const double area = m[CellCol::AREA];
  if (thickness_law == ThicknessLaw::ISOTROPIC && have_reference && x_applied < 1.0)
    set_thickness(fluid->given_thickness() * PlantCell::thickness_ratio(thickness_law, area / ref_area));
  if (control.ramping()) {
    ramp_on();
    return;
  }
  const double ke = kinetic_energy();
  if (!std::isfinite(ke))
    error->all(FLERR, "Fix plantcell/drying: stage {} (x = {}): the kinetic energy is {}",
               control.stage() + 1, control.schedule()[control.stage()], ke);
  const StageControl::Outcome outcome =
      control.check(update->ntimestep - stage_start, ke, area, force_residual(m));
  if (outcome != StageControl::RELAXING) finish_stage(outcome == StageControl::CONVERGED);
}

/* ----------------------------------------------------------------------
   the compute's cluster values at this step; a non-finite metric stops the run
------------------------------------------------------------------------- */

const double *FixPlantCellDrying::measure()
{
  cell->evaluate();
  const double *m = cell->reduced();
  check_finite(m, "check");
  return m;
}

void FixPlantCellDrying::check_finite(const double *m, const char *where)
{
  for (int k = 0; k < CellCol::COUNT; k++) {
    if (std::isfinite(m[k])) continue;
    // the first cell whose row holds it
    int bad_cell = 0;
    for (int c = 0; c < cell->cell_count() && !bad_cell; c++)
      if (!std::isfinite(cell->cell_row(c)[k])) bad_cell = c + 1;
    error->all(FLERR,
               "Fix plantcell/drying: stage {} (x = {}) {} at step {}: {} of cell {} is {}; the "
               "run has left the model's range (check the inputs' magnitudes and the time-step "
               "limits)",
               control.stage() + 1, control.schedule()[MIN(control.stage(), (int) control.schedule().size() - 1)],
               where, update->ntimestep, CELL_COLUMNS[k].info.name, bad_cell, m[k]);
  }
}

/* ----------------------------------------------------------------------
   record the stage; enter the next one or end the run
------------------------------------------------------------------------- */

void FixPlantCellDrying::finish_stage(bool converged)
{
  StageReport::Row row;
  fill_row(converged, row);
  report.add(row);

  const int stage = control.stage();
  const double x = control.schedule()[stage];
  if (comm->me == 0) {
    utils::logmesg(lmp, report.progress(row, (int) control.schedule().size()));
    if (!converged)
      error->warning(FLERR,
                     "Fix plantcell/drying: stage {} (x = {}) hit the step cap {} before "
                     "converging (kinetic energy {:.3g} of its stage peak {:.3g})",
                     stage + 1, x, row[StageCol::STEPS], kinetic_energy(),
                     control.peak_kinetic_energy());
  } else if (!converged)
    kinetic_energy();    // collective
  // SPH particles of a cell closer than half a spacing have paired (tensile instability): the
  // rows then describe a broken particle arrangement, not the fluid the model means
  const bool has_fluid = group->count(igroup) > 1;    // collective
  if (comm->me == 0 && has_fluid && row[StageCol::MIN_DISTANCE] < PAIRED_SPACING)
    error->warning(FLERR,
                   "Fix plantcell/drying: stage {} (x = {}) ends with two group atoms of one cell "
                   "{:.3f} spacings apart: the fluid has paired (tensile instability), its rows "
                   "are not those of a sound SPH fluid",
                   stage + 1, x, row[StageCol::MIN_DISTANCE]);

  control.next_stage();
  stage_start = update->ntimestep;
  stage_wall_start = MPI_Wtime();
  stage_wall_before = 0.0;
  if (!control.done()) begin_stage();
  if (control.done() || stage_pause) {
    // end the run as fix halt does; post_run() restores the user's time limit
    timer->force_timeout();
    stopped_run = true;
    if (comm->me == 0)
      utils::logmesg(lmp, control.done() ? "Fix plantcell/drying: schedule done, run ends\n"
                                         : "Fix plantcell/drying: stage_pause: run ends\n");
  }
}

/* ----------------------------------------------------------------------
   the row of the stage just finished
------------------------------------------------------------------------- */

void FixPlantCellDrying::fill_row(bool converged, StageReport::Row &row)
{
  const double *m = measure();
  if (!have_reference) take_reference(m);
  const bigint steps = update->ntimestep - stage_start;
  const double thickness = fluid->slab_thickness();
  // mean spacing of the group's particles now: cell area per particle
  const double ngroup = (double) group->count(igroup);
  const double spacing = ngroup > 0 ? std::sqrt(m[CellCol::AREA] * m[CellCol::RING] / ngroup) : 0.0;
  const double dmin = min_pair_distance();

  using S = StageCol;
  row[S::STAGE] = control.stage() + 1;
  row[S::MOISTURE] = control.schedule()[control.stage()];
  row[S::AREA_RATIO] = m[CellCol::AREA] / ref_area;
  row[S::DIAMETER_RATIO] = m[CellCol::DIAMETER] / ref_diameter;
  row[S::PERIMETER_RATIO] = m[CellCol::PERIMETER] / ref_perimeter;
  row[S::ROUNDNESS_RATIO] = m[CellCol::ROUNDNESS] / ref_roundness;
  row[S::ELONGATION] = m[CellCol::ELONGATION];
  row[S::COMPACTNESS] = m[CellCol::COMPACTNESS];
  // the wall carries the gauge turgor: the fluid pressure less the ambient pressure outside
  const double turgor = m[CellCol::PRESSURE] - ambient;
  const double force_theory = turgor * 0.5 * m[CellCol::DIAMETER] * thickness;
  row[S::TURGOR] = turgor;
  row[S::DENSITY] = m[CellCol::DENSITY];
  row[S::CONSISTENCY] = ambient == 0.0
      ? m[CellCol::CONSISTENCY]
      : (force_theory != 0.0 ? (m[CellCol::BOND_FORCE] - force_theory) / force_theory : 0.0);
  row[S::LEAKS] = m[CellCol::LEAKS];
  row[S::MIN_DISTANCE] = spacing > 0.0 ? dmin / spacing : 0.0;
  row[S::NEIGH_MAX] = m[CellCol::NEIGH_MAX];
  row[S::MASS_RATIO] = group_mass() / fresh_mass;
  row[S::THICKNESS] = thickness;
  row[S::STEPS] = (double) steps;
  row[S::CONVERGED] = converged ? 1.0 : 0.0;
  row[S::WALL_TIME] = stage_wall_before + MPI_Wtime() - stage_wall_start;
  // the share of the wall tension that the neighboring cells' forces carry: the static
  // balance of a cell in a cluster is consistency = neighbor_load, of a lone cell 0
  // (+ 0.0: no -0 in the rows when the load is 0 and the turgor negative)
  row[S::NEIGHBOR_LOAD] = force_theory != 0.0 ? neighbor_tension() / force_theory + 0.0 : 0.0;
  row[S::RESIDUAL] = force_residual(m);
  row[S::BROKEN] = 0.0;
  for (const WallModel *w : walls) row[S::BROKEN] += w->broken_links();
  fill_tissue_columns(row, row[S::AREA_RATIO]);
  double fluid_area, margin;
  fluid_margin(fluid_area, margin);
  row[S::FLUID_AREA_RATIO] = ref_fluid_area > 0.0 ? fluid_area / ref_fluid_area : 0.0;
  row[S::MARGIN] = margin;
  for (int c = 0; c < S::COUNT; c++)
    if (!std::isfinite(row[c]))
      error->all(FLERR,
                 "Fix plantcell/drying: stage {} (x = {}): its row's {} is {}; the run has left "
                 "the model's range (check the inputs' magnitudes and the time-step limits)",
                 control.stage() + 1, row[S::MOISTURE], STAGE_COLUMNS[c].name, row[c]);
}

/* ----------------------------------------------------------------------
   the fresh state: the cluster means, each cell's metrics and the tissue layout
------------------------------------------------------------------------- */

void FixPlantCellDrying::take_reference(const double *m)
{
  ref_area = m[CellCol::AREA];
  ref_diameter = m[CellCol::DIAMETER];
  ref_perimeter = m[CellCol::PERIMETER];
  ref_roundness = m[CellCol::ROUNDNESS];
  double margin;
  fluid_margin(ref_fluid_area, margin);
  const int ncells = cell->cell_count();
  const int columns[5] = {CellCol::AREA, CellCol::ROUNDNESS, CellCol::CENTROID_X,
                          CellCol::CENTROID_Y, CellCol::DIAMETER};
  ref_cells.assign(5 * (size_t) ncells, 0.0);
  for (int c = 0; c < ncells; c++)
    for (int k = 0; k < 5; k++) ref_cells[5 * c + k] = cell->cell_row(c)[columns[k]];
  set_layout();
  have_reference = true;
}

/* ----------------------------------------------------------------------
   the mean fluid area of the cells with a wall ring (the fluid fill times the polygon area) and
   their mean fluid-free margin, (A - fluid area) / P: the band between the wall polygon and the
   fluid, about half a fluid spacing wide (the resolution error of A lives in it)
------------------------------------------------------------------------- */

void FixPlantCellDrying::fluid_margin(double &fluid_area, double &margin) const
{
  fluid_area = margin = 0.0;
  int rings = 0;
  for (int c = 0; c < cell->cell_count(); c++) {
    const double *m = cell->cell_row(c);
    // (no fill without a fluid model: then both stay 0)
    if (m[CellCol::RING] == 0.0 || !(m[CellCol::PERIMETER] > 0.0) || !(m[CellCol::FLUID_FILL] > 0.0))
      continue;
    const double area = m[CellCol::AREA], fluid = m[CellCol::FLUID_FILL] * area;
    fluid_area += fluid;
    margin += (area - fluid) / m[CellCol::PERIMETER];
    rings++;
  }
  if (rings > 0) fluid_area /= rings, margin /= rings;
}

/* ----------------------------------------------------------------------
   the tissue layout (plantcell_tissue.h) of the cells with a wall ring, from their fresh
   centroids and diameters, and the fresh outline area
------------------------------------------------------------------------- */

void FixPlantCellDrying::set_layout()
{
  std::vector<Vec2> centroids;
  std::vector<double> diameters, areas;
  for (size_t c = 0; 5 * c < ref_cells.size(); c++) {
    centroids.push_back({ref_cells[5 * c + 2], ref_cells[5 * c + 3]});
    diameters.push_back(ref_cells[5 * c + 4]);
    areas.push_back(ref_cells[5 * c]);
  }
  // a periodic tissue has no free outline (a free patch in a larger periodic box keeps its own)
  PeriodicBox box;
  box.periodic[0] = domain->xperiodic != 0, box.periodic[1] = domain->yperiodic != 0;
  box.length[0] = domain->xprd, box.length[1] = domain->yprd;
  layout = tissue_layout(centroids, diameters, box);
  ref_tissue_area = tissue_measure(layout, centroids, areas).outline_area;
}

/* ----------------------------------------------------------------------
   the tissue columns of a row: bulk area and porosity, spreads of the cells' own ratios (cells
   with a fresh wall ring)
------------------------------------------------------------------------- */

void FixPlantCellDrying::fill_tissue_columns(StageReport::Row &row, double area_ratio)
{
  using S = StageCol;
  const int ncells = std::min(cell->cell_count(), (int) (ref_cells.size() / 5));
  std::vector<Vec2> centroids(ncells);
  std::vector<double> areas(ncells), area_ratios, roundness_ratios;
  std::vector<double> by_part[2][2];    // [inner?][area, roundness]
  for (int c = 0; c < ncells; c++) {
    const double *m = cell->cell_row(c);
    centroids[c] = {m[CellCol::CENTROID_X], m[CellCol::CENTROID_Y]};
    areas[c] = m[CellCol::AREA];
    if (!(ref_cells[5 * c] > 0.0 && ref_cells[5 * c + 1] > 0.0 && m[CellCol::NWALL] >= 3.0))
      continue;
    const double a = m[CellCol::AREA] / ref_cells[5 * c];
    const double r = m[CellCol::ROUNDNESS] / ref_cells[5 * c + 1];
    area_ratios.push_back(a);
    roundness_ratios.push_back(r);
    by_part[(int) layout.inner[c]][0].push_back(a);
    by_part[(int) layout.inner[c]][1].push_back(r);
  }
  const TissueMeasure tissue = tissue_measure(layout, centroids, areas);
  row[S::TISSUE_AREA_RATIO] =
      layout.has_outline() && ref_tissue_area > 0.0 ? tissue.outline_area / ref_tissue_area : area_ratio;
  row[S::POROSITY] = tissue.porosity();
  const Spread a = spread(area_ratios), r = spread(roundness_ratios);
  row[S::AREA_SD] = a.sd, row[S::AREA_MIN] = a.min, row[S::AREA_MAX] = a.max;
  row[S::ROUNDNESS_SD] = r.sd, row[S::ROUNDNESS_MIN] = r.min, row[S::ROUNDNESS_MAX] = r.max;
  row[S::AREA_INNER] = spread(by_part[1][0]).mean;
  row[S::AREA_BOUNDARY] = spread(by_part[0][0]).mean;
  row[S::ROUNDNESS_INNER] = spread(by_part[1][1]).mean;
  row[S::ROUNDNESS_BOUNDARY] = spread(by_part[0][1]).mean;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::post_run()
{
  // a stage that goes on in the next run (checkpoints, a run N) keeps the time it took so far;
  // between runs nothing more is counted (a write_restart there adds only the time since)
  stage_wall_before += MPI_Wtime() - stage_wall_start;
  stage_wall_start = MPI_Wtime();
  if (stopped_run) timer->reset_timeout();
  stopped_run = false;
}

/* ----------------------------------------------------------------------
   masses, density and wall laws from x_applied to x (each cell from its own moisture with
   cell_rate)
------------------------------------------------------------------------- */

void FixPlantCellDrying::apply_stage(double x)
{
  auto mass_factor = [&](tagint m) {
    return mass_ratio(moisture_of_cell(x, m), solids) /
        mass_ratio(moisture_of_cell(x_applied, m), solids);
  };
  summation_densities(before);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  if (atom->rmass_flag) {
    const tagint *mol = cell_rates.empty() ? nullptr : atom->molecule;
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) atom->rmass[i] *= mass_factor(mol ? mol[i] : 0);
    comm_stage = COMM_MASS;
    PlantCellCompat::forward_comm(comm, this);
  } else {
    // init() made sure every atom of these types is in the group
    std::vector<int> local(atom->ntypes + 1, 0), any(atom->ntypes + 1, 0);
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) local[atom->type[i]] = 1;
    MPI_Allreduce(local.data(), any.data(), atom->ntypes + 1, MPI_INT, MPI_MAX, world);
    const double factor = mass_factor(0);    // no cell_rate (init)
    for (int t = 1; t <= atom->ntypes; t++)
      if (any[t]) atom->mass[t] *= factor;
  }
  std::vector<double> after;
  summation_densities(after);
  double *rho = atom->rho;
  for (int i = 0; i < nlocal; i++)
    if (before[i] > 0.0) rho[i] *= after[i] / before[i];
  comm_stage = COMM_RHO;
  PlantCellCompat::forward_comm(comm, this);

  x_applied = x;
  apply_wall_laws();
}

/* ----------------------------------------------------------------------
   the wall factors of x_applied (the wall stiffness follows the slab thickness of the fluid
   model by itself)
------------------------------------------------------------------------- */

void FixPlantCellDrying::apply_wall_laws()
{
  std::vector<double> cell_rest, cell_stiffness;    // per molecule ID, with cell_rate
  for (size_t m = 0; m < cell_rates.size(); m++) {
    const double x_cell = moisture_of_cell(x_applied, (tagint) m);
    cell_rest.push_back(rest_length_factor(x_cell, contraction));
    cell_stiffness.push_back(stiffness_factor(x_cell, stiffening));
  }
  for (WallModel *w : walls) {
    if (cell_rates.empty()) {
      w->set_rest_length_factor(rest_length_factor(x_applied, contraction));
      w->set_stiffness_factor(stiffness_factor(x_applied, stiffening));
    } else {
      w->set_rest_length_factors(cell_rest);
      w->set_stiffness_factors(cell_stiffness);
    }
    if (stiffening > 0.0) {
      const double dt_limit = w->timestep_limit();
      if (update->dt > dt_limit)
        error->all(FLERR,
                   "Fix plantcell/drying: at x = {} the wall stiffening {} lowers the "
                   "stable time step of the wall springs to {:.4g} below dt = {}; reduce the "
                   "timestep",
                   x_applied, stiffening, dt_limit, update->dt);
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::set_thickness(double t)
{
  const double now = fluid->slab_thickness();
  if (t == now) return;
  const double factor = now / t;
  double *rho = atom->rho;
  for (int i = 0; i < atom->nlocal; i++) rho[i] *= factor;
  comm_stage = COMM_RHO;
  PlantCellCompat::forward_comm(comm, this);
  fluid->set_slab_thickness(t);
  thickness_ratio = t / fluid->given_thickness();
}

/* ----------------------------------------------------------------------
   areal summation density of every local atom over the neighbors of its own cell (molecule)
------------------------------------------------------------------------- */

void FixPlantCellDrying::summation_densities(std::vector<double> &out)
{
  PlantCellCompat::build_occasional(neighbor, list);
  out.assign(atom->nlocal, 0.0);
  const double *const *x = atom->x;
  const int *type = atom->type;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *mass = atom->mass;
  const tagint *mol = atom->molecule;
  auto mass_of = [&](int k) {
    return rmass ? rmass[k] : mass[type[k]];
  };
  with_kernel(fluid->kernel_kind(), fluid->smoothing_length(), domain->dimension,
              [&](const auto &w) {
                for (int ii = 0; ii < list->inum; ii++) {
                  const int i = list->ilist[ii];
                  const tagint moli = mol ? mol[i] : 0;
                  auto same_cell = [&](int j) {
                    return !mol || mol[j] == moli;
                  };
                  out[i] = summation_density(w, i, list->firstneigh[i], list->numneigh[i],
                                             NEIGHMASK, x, mass_of, same_cell);
                }
              });
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::group_mass()
{
  double local = 0.0, total = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      local += atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

/* ----------------------------------------------------------------------
   the force residual: the largest in-plane force on an atom over the force that a pressure of
   the fluid's magnitude (the mean absolute fluid pressure, at least the ambient one) exerts on
   one particle spacing s of the slab, p T s. At a mechanical equilibrium it vanishes; in a
   moving fluid it is of order 1 (the pressure of neighbors does not cancel). With fix viscous
   the damping force is part of f (creep against it looks balanced): the kinetic-energy test
   catches that motion.
------------------------------------------------------------------------- */

double FixPlantCellDrying::force_residual(const double *m)
{
  double local = 0.0, largest;
  const double *const *f = atom->f;
  for (int i = 0; i < atom->nlocal; i++) local = MAX(local, f[i][0] * f[i][0] + f[i][1] * f[i][1]);
  MPI_Allreduce(&local, &largest, 1, MPI_DOUBLE, MPI_MAX, world);
  const double ngroup = (double) group->count(igroup);
  const double spacing =
      ngroup > 0 ? std::sqrt(std::fabs(m[CellCol::AREA]) * m[CellCol::RING] / ngroup) : 0.0;
  const double pressure = MAX(std::fabs(m[CellCol::PRESSURE]), ambient);
  const double scale = pressure * fluid->slab_thickness() * spacing;
  return scale > 0.0 ? std::sqrt(largest) / scale : HUGE_VAL;
}

/* ----------------------------------------------------------------------
   kinetic energy of all atoms (walls included: they ring too)
------------------------------------------------------------------------- */

double FixPlantCellDrying::kinetic_energy()
{
  double local = 0.0, total = 0.0;
  const double *const *v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
    local += m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  }
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return 0.5 * force->mvv2e * total;
}

/* ----------------------------------------------------------------------
   smallest distance between two group atoms of the same cell (tensile clumping shows here)
------------------------------------------------------------------------- */

double FixPlantCellDrying::min_pair_distance()
{
  PlantCellCompat::build_occasional(neighbor, list);
  const double *const *x = atom->x;
  const int *mask = atom->mask;
  const tagint *mol = atom->molecule;
  double local = 1e300, global;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit) || (mol && mol[j] != mol[i])) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      local = MIN(local, dx * dx + dy * dy + dz * dz);
    }
  }
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MIN, world);
  return global < 1e300 ? std::sqrt(global) : 0.0;
}

/* ----------------------------------------------------------------------
   the wall tension (force) that the other cells' forces add, averaged over the cells like the
   compute's columns: the virial of those forces about the cell's centroid over its perimeter
------------------------------------------------------------------------- */

double FixPlantCellDrying::neighbor_tension()
{
  if (!atom->molecule_flag) return 0.0;
  const int ncells = cell->cell_count();
  std::vector<double> centroid_xy(2 * (ncells + 1), 0.0), virials(ncells + 1, 0.0);
  for (int c = 0; c < ncells; c++) {
    centroid_xy[2 * (c + 1)] = cell->cell_row(c)[CellCol::CENTROID_X];
    centroid_xy[2 * (c + 1) + 1] = cell->cell_row(c)[CellCol::CENTROID_Y];
  }
  cell_neighbor_virials(lmp, *fluid, centroid_xy, virials);
  double sum = 0.0;
  int nvalid = 0;
  for (int c = 0; c < ncells; c++) {
    const double *row = cell->cell_row(c);
    if (row[CellCol::NWALL] >= 3.0 && row[CellCol::PERIMETER] > 0.0) {
      sum += virials[c + 1] / row[CellCol::PERIMETER];
      nvalid++;
    }
  }
  return nvalid ? sum / nvalid : 0.0;
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::compute_scalar()
{
  return (double) control.schedule().size() - report.count();
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::compute_vector(int n)
{
  return report.last(n);
}

double FixPlantCellDrying::compute_array(int i, int j)
{
  return report.value(i, j);
}

/* ---------------------------------------------------------------------- */

int FixPlantCellDrying::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  const double *q = comm_stage == COMM_MASS ? atom->rmass : atom->rho;
  for (int k = 0; k < n; k++) buf[k] = q[list_[k]];
  return n;
}

void FixPlantCellDrying::unpack_forward_comm(int n, int first, double *buf)
{
  double *q = comm_stage == COMM_MASS ? atom->rmass : atom->rho;
  for (int k = 0; k < n; k++) q[first + k] = buf[k];
}

/* ----------------------------------------------------------------------
   restart: the schedule (must match), the stage state, the references, the thickness ratio,
   the finished rows, the per-cell rates (checked against the variable at the first setup)
------------------------------------------------------------------------- */

void FixPlantCellDrying::write_restart(FILE *file)
{
  const std::vector<double> &schedule = control.schedule();
  std::vector<double> buf = {(double) RESTART_FORMAT, (double) schedule.size()};
  buf.insert(buf.end(), schedule.begin(), schedule.end());
  const StageControl::State s = control.state();
  buf.insert(buf.end(),
             {(double) s.stage, x_applied, (double) s.ramp_step, (double) stage_start,
              (double) have_reference, ref_area, ref_diameter, ref_perimeter, ref_roundness,
              ref_fluid_area, fresh_mass, thickness_ratio, s.convergence.ke_peak,
              s.convergence.previous_metric, (double) s.convergence.have_metric});
  report.pack(buf);
  buf.push_back((double) ref_cells.size());
  buf.insert(buf.end(), ref_cells.begin(), ref_cells.end());
  buf.push_back((double) cell_rates.size());
  buf.insert(buf.end(), cell_rates.begin(), cell_rates.end());
  // the current stage's wall time so far: earlier runs and this one up to the restart file
  buf.push_back(stage_wall_before + MPI_Wtime() - stage_wall_start);
  if (comm->me == 0) {
    const int size = (int) (buf.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, file);
    fwrite(buf.data(), sizeof(double), buf.size(), file);
  }
}

void FixPlantCellDrying::restart(char *raw)
{
  const double *buf = (const double *) raw;
  size_t k = 0;
  const int format = (int) buf[k++];
  if (format != RESTART_FORMAT && format != RESTART_FORMAT_NO_WALL_TIME)
    error->all(FLERR, "Fix plantcell/drying: restart record format {} is not {} or {}", buf[0],
               RESTART_FORMAT_NO_WALL_TIME, RESTART_FORMAT);
  const size_t n = (size_t) buf[k++];
  const std::vector<double> stored(buf + k, buf + k + n);
  k += n;
  if (stored != control.schedule())
    error->all(FLERR,
               "Fix plantcell/drying: the restart file continues the schedule x = {}, "
               "not x = {}",
               joined(stored), joined(control.schedule()));
  StageControl::State s;
  s.stage = (int) buf[k++];
  x_applied = buf[k++];
  s.ramp_step = (int) buf[k++];
  stage_start = (bigint) buf[k++];
  have_reference = buf[k++] != 0.0;
  ref_area = buf[k++];
  ref_diameter = buf[k++];
  ref_perimeter = buf[k++];
  ref_roundness = buf[k++];
  ref_fluid_area = buf[k++];
  fresh_mass = buf[k++];
  thickness_ratio = buf[k++];
  s.convergence.ke_peak = buf[k++];
  s.convergence.previous_metric = buf[k++];
  s.convergence.have_metric = buf[k++] != 0.0;
  control.restore(s);
  if (!report.unpack(buf, k))
    error->all(FLERR, "Fix plantcell/drying: the restart file's stage rows do not have {} columns",
               (int) StageCol::COUNT);
  const size_t nref = (size_t) buf[k++];
  ref_cells.assign(buf + k, buf + k + nref);
  k += nref;
  set_layout();
  const size_t ncells = (size_t) buf[k++];
  cell_rates.assign(buf + k, buf + k + ncells);
  k += ncells;
  stage_wall_before = format == RESTART_FORMAT ? buf[k++] : 0.0;
}
