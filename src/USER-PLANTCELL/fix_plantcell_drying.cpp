/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.

   fix plantcell/drying: steps the normalised moisture x = X/X0 through a schedule of quasi-static
   stages inside one run. Entering a stage applies the laws of plantcell_drying.h as functions of
   x alone: the group's masses follow m/m0 = s + (1 - s) x; every atom's rho is rescaled by the
   ratio of its SPH summation density after/before the mass change (so nothing jumps: rho stays
   what the continuity equation would have carried with the new masses); the wall rest length
   and stiffness factors go to PlantCell::WallModel. With the isotropic thickness law the slab
   thickness follows T/T0 = (A/A0)^(1/2) at every check (rho ~ 1/T rescaled with it). The stage
   ends when the kinetic energy has fallen below ke_tol times its stage peak and the mean cell
   area of a compute plantcell/cell changed less than area_tol between checks, or at a step cap
   (warning); a row of stage metrics goes to the file, the screen and the global array. After the
   last stage the fix ends the run (as fix halt does).
   With `ambient P` every wall ring of the scene carries the pressure P on its outside (a force
   P T |x_{k+1} - x_{k-1}|/2 on wall particle k along the inward polygon normal): the counterpart of
   the pair style's background pressure, which keeps the fluid's absolute pressure positive (no
   tensile clumping when the turgor falls to zero) while the wall carries only the gauge turgor.
   The stage rows then report the gauge turgor (mean fluid pressure - P) and its consistency.
   With `virial_correction yes` the fix sets, at every check, the pair style's kernel-gradient
   factor of every cell to kappa = A / sum_i V_i G_i (plantcell_gradient.h; A the area of its
   wall polygon), so that the SPH fluid transmits its whole pressure to the wall: without it the
   wall force falls short by 1 - 1/kappa (~5 %) times (background + turgor)/turgor.
   With `cell_rate v_name` every cell (molecule ID) dries at its own rate r_c, taken once from an
   atom-style variable on the group's atoms at the first setup: the cell follows its own moisture
   x_c = 1 - r_c (1 - x) through the same laws (per-atom masses; per-cell wall factors through
   PlantCell::WallModel), x being the schedule's (ramped) moisture.
   Defaults: the laws calibrated on the seven-cell scene against the seed's Table 2 (s 0.48,
   c 0.16); for a scene with wall rings the ambient pressure is the pair style's background and
   the virial correction is on. Each stage row also holds the neighbour load: the share of the
   wall tension that other cells' forces (adhesion) carry, from their virial about each cell's
   centroid (a cell in a cluster balances at consistency = neighbour load).
------------------------------------------------------------------------- */

#include "fix_plantcell_drying.h"

#include "atom.h"
#include "bond.h"
#include "bond_hybrid.h"
#include "comm.h"
#include "compute_plantcell_cell.h"
#include "domain.h"
#include "error.h"
#include "fix_plantcell_fn.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "plantcell_compat.h"
#include "plantcell_gradient.h"
#include "plantcell_kernel.h"
#include "plantcell_model.h"
#include "plantcell_rhosum.h"
#include "timer.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>
#include <utility>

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
// calibrated on the seven-cell scene against the seed's Table 2 (doc fix_plantcell_drying)
constexpr double DEFAULT_SOLIDS = 0.48, DEFAULT_CONTRACTION = 0.16;
// version of the restart record (1: no per-cell rates, 19-column rows)
constexpr int RESTART_FORMAT = 2;
enum CommStage { COMM_MASS, COMM_RHO };
const char *const COLUMN_NAMES[FixPlantCellDrying::NCOLUMNS] = {
    "stage",       "x",         "A/A0",    "D/D0",        "P/P0",     "R/R0",          "elongation",
    "compactness", "turgor",    "density", "consistency", "leaks",    "dmin/spacing",  "neigh_max",
    "mass/m0",     "thickness", "steps",   "converged",   "walltime", "neighbour_load"};
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group plantcell/drying cell CELL_ID [schedule x1 x2 ...] [solids S]
       [thickness plane|isotropic] [contraction C] [stiffening K] [kernel NAME] [every N]
       [ke_tol F] [area_tol F] [max_steps N] [ramp M] [ambient P] [virial_correction yes|no]
       [cell_rate v_NAME] [file NAME]
------------------------------------------------------------------------- */

FixPlantCellDrying::FixPlantCellDrying(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), schedule({1.0, 0.8, 0.6, 0.4, 0.2}), solids(DEFAULT_SOLIDS),
    thickness_law(ThicknessLaw::PLANE_STRAIN), contraction(DEFAULT_CONTRACTION), stiffening(0.0),
    kernel(KernelKind::CUBIC), kernel_given(false), ambient_given(false), ke_tol(1e-3),
    area_tol(1e-5), max_steps(50000), ramp(20), ambient(0.0), virial_correction(0),
    virial_given(false), fp(nullptr), stage(0), x_applied(1.0), ramp_step(0), stage_start(-1),
    have_reference(false), ref_area(0.0), ref_diameter(0.0), ref_perimeter(0.0), ref_roundness(0.0),
    fresh_mass(0.0), fresh_thickness(0.0), thickness(0.0), convergence(1e-3, 1e-4), cell(nullptr),
    fluid(nullptr), list(nullptr), stopped_run(false), rates_evaluated(false),
    stage_wall_start(0.0), comm_stage(COMM_MASS)
{
  if (narg < 5 || strcmp(arg[3], "cell") != 0)
    error->all(FLERR,
               "Illegal fix plantcell/drying command: expected 'fix ID group "
               "plantcell/drying cell CELL_ID keyword value ...'");
  cell_id = arg[4];
  std::string file;
  nevery = 100;
  int iarg = 5;
  auto value = [&](const char *what) {
    if (iarg + 2 > narg) error->all(FLERR, "Fix plantcell/drying: missing value of {}", what);
    return arg[iarg + 1];
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "schedule") {
      schedule.clear();
      iarg++;
      while (iarg < narg && utils::is_double(arg[iarg]))
        schedule.push_back(utils::numeric(FLERR, arg[iarg++], false, lmp));
      const int bad = invalid_schedule_entry(schedule);
      if (schedule.empty())
        error->all(FLERR, "Fix plantcell/drying: schedule needs at least one moisture x = X/X0");
      if (bad >= 0)
        error->all(FLERR,
                   "Fix plantcell/drying: schedule entry {} (x = {}) must lie in (0, 1] "
                   "and below the entry before it: the schedule is a strictly decreasing list "
                   "of X/X0",
                   bad + 1, schedule[bad]);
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
    } else if (key == "kernel") {
      kernel_given = true;
      if (!kernel_from_name(value("kernel"), kernel))
        error->all(FLERR, "Fix plantcell/drying: unknown kernel '{}' (cubic, wendland or lucy)",
                   arg[iarg + 1]);
    } else if (key == "every") {
      nevery = utils::inumeric(FLERR, value("every"), false, lmp);
      if (nevery <= 0) error->all(FLERR, "Fix plantcell/drying: every {} must be > 0", nevery);
    } else if (key == "ke_tol") {
      ke_tol = utils::numeric(FLERR, value("ke_tol"), false, lmp);
      if (ke_tol <= 0.0 || ke_tol >= 1.0)
        error->all(FLERR, "Fix plantcell/drying: ke_tol {} must be in (0, 1)", ke_tol);
    } else if (key == "area_tol") {
      area_tol = utils::numeric(FLERR, value("area_tol"), false, lmp);
      if (area_tol <= 0.0)
        error->all(FLERR, "Fix plantcell/drying: area_tol {} must be > 0", area_tol);
    } else if (key == "max_steps") {
      max_steps = utils::bnumeric(FLERR, value("max_steps"), false, lmp);
      if (max_steps <= 0)
        error->all(FLERR, "Fix plantcell/drying: max_steps {} must be > 0", max_steps);
    } else if (key == "ramp") {
      ramp = utils::inumeric(FLERR, value("ramp"), false, lmp);
      if (ramp <= 0) error->all(FLERR, "Fix plantcell/drying: ramp {} must be > 0", ramp);
    } else if (key == "ambient") {
      ambient_given = true;
      ambient = utils::numeric(FLERR, value("ambient"), false, lmp);
      if (ambient < 0.0)
        error->all(FLERR, "Fix plantcell/drying: ambient pressure {} must be >= 0", ambient);
    } else if (key == "virial_correction") {
      const std::string flag = value("virial_correction");
      virial_given = true;
      if (flag == "yes")
        virial_correction = 1;
      else if (flag == "no")
        virial_correction = 0;
      else
        error->all(FLERR, "Fix plantcell/drying: virial_correction '{}' must be yes or no", flag);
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
    } else
      error->all(FLERR, "Fix plantcell/drying: unknown keyword '{}'", key);
    iarg += 2;
  }
  // the wall rest length must stay positive at the driest stage
  if (rest_length_factor(schedule.back(), contraction) <= 0.0)
    error->all(FLERR, "Fix plantcell/drying: contraction {} leaves no wall at x = {}", contraction,
               schedule.back());
  if (max_steps <= (bigint) ramp * nevery)
    error->all(FLERR,
               "Fix plantcell/drying: max_steps {} leaves no relaxation after the ramp of "
               "{} increments every {} steps",
               max_steps, ramp, nevery);
  convergence = StageConvergence(ke_tol, area_tol);

  vector_flag = 1;
  size_vector = NCOLUMNS;
  array_flag = 1;
  size_array_rows = (int) schedule.size();
  size_array_cols = NCOLUMNS;
  global_freq = 1;
  extvector = extarray = 0;
  restart_global = 1;
  comm_forward = 1;
  dynamic_group_allow = 0;

  if (!file.empty() && comm->me == 0) {
    fp = fopen(file.c_str(), "w");
    if (!fp)
      PlantCellCompat::error_one(lmp, FLERR,
                                 fmt::format("Fix plantcell/drying: cannot open file {}", file));
    write_header();
  }
}

/* ---------------------------------------------------------------------- */

FixPlantCellDrying::~FixPlantCellDrying()
{
  if (fp) fclose(fp);
}

/* ---------------------------------------------------------------------- */

int FixPlantCellDrying::setmask()
{
  // PRE_FORCE only for setup_pre_force: the factors of the setup forces (pre_force is empty).
  // The ambient load and the correction default to the pair style's, known at init: the
  // callbacks are registered always and return at once when a run needs neither
  return END_OF_STEP | POST_FORCE | POST_NEIGHBOR | PRE_FORCE;
}

/* ----------------------------------------------------------------------
   the ring links of the ambient load and the ring areas, after every re-neighbouring (atoms
   have moved between ranks and their local indices changed)
------------------------------------------------------------------------- */

void FixPlantCellDrying::setup_post_neighbor()
{
  post_neighbor();
}

void FixPlantCellDrying::post_neighbor()
{
  ring_links.clear();
  if (!rings_needed()) return;
  for (int i = 0; i < atom->nlocal; i++) {
    int prev, next;
    if (ring_neighbours(i, prev, next)) ring_links.push_back({i, prev, next});
  }
}

/* ----------------------------------------------------------------------
   the gradient factors before the setup forces, from the current state (after read_restart the
   pair style starts without them; an uninterrupted run measured the same state at its last
   check)
------------------------------------------------------------------------- */

void FixPlantCellDrying::setup_pre_force(int)
{
  if (stage >= (int) schedule.size() || !virial_correction) return;
  measure_rings();
  update_gradient_factors(true);
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::init()
{
  const int icompute = modify->find_compute(cell_id);
  if (icompute < 0) error->all(FLERR, "Fix plantcell/drying: compute {} does not exist", cell_id);
  cell = modify->compute[icompute];
  if (!dynamic_cast<ComputePlantCellCell *>(cell))
    error->all(FLERR, "Fix plantcell/drying: compute {} is style {}, not plantcell/cell", cell_id,
               cell->style);

  // the pair style itself or a unique plantcell/sph sub-style of pair hybrid
  fluid = dynamic_cast<FluidModel *>(force->pair);
  if (!fluid && force->pair)
    fluid = dynamic_cast<FluidModel *>(force->pair_match("plantcell/sph", 1));
  if (!fluid)
    error->all(FLERR,
               "Fix plantcell/drying requires pair_style plantcell/sph (also as a hybrid "
               "sub-style)");
  // defaults that follow the pair style: its kernel for the summation density; with wall rings
  // (bonds and cell IDs) the EOS background as the pressure outside the rings and the virial
  // correction, so that the wall carries the gauge turgor (the calibrated drying physics)
  const bool have_rings = atom->molecular != Atom::ATOMIC && atom->molecule_flag;
  if (!kernel_given) kernel = fluid->kernel_kind();
  if (!ambient_given) ambient = have_rings ? fluid->background_pressure() : 0.0;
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

  if (ambient > 0.0 && !atom->molecular)
    error->all(FLERR,
               "Fix plantcell/drying: ambient pressure {} needs the wall rings' bonds "
               "(a molecular atom style)",
               ambient);
  if (virial_correction && !have_rings)
    error->all(FLERR,
               "Fix plantcell/drying: virial_correction needs the wall rings' bonds and "
               "molecule IDs (cells)");

  bool damped = false;
  for (int ifix = 0; ifix < modify->nfix; ifix++)
    if (strcmp(modify->fix[ifix]->style, "viscous") == 0) damped = true;
  if (!damped && comm->me == 0)
    error->warning(FLERR,
                   "Fix plantcell/drying: no fix viscous: the stages relax by the fluid "
                   "viscosity alone and may end at the step cap");

  const double h = fluid->smoothing_length();
  const double list_cutoff = KERNEL_SUPPORT * h + neighbor->skin;
  PlantCellCompat::request_list(neighbor, this, instance_me,
                                PlantCellCompat::ListKind::FULL_OCCASIONAL, list_cutoff);

  // the styles carry the state of x_applied (also when they were re-defined after read_restart)
  if (fresh_thickness == 0.0) fresh_thickness = thickness = fluid->slab_thickness();
  fluid->set_slab_thickness(thickness);
  apply_wall_laws();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   the first setup takes the input state as fresh (x = 1); each setup enters the current stage
   if its laws are not applied yet
------------------------------------------------------------------------- */

void FixPlantCellDrying::setup(int)
{
  stage_wall_start = MPI_Wtime();
  if (stage >= (int) schedule.size()) return;
  if (!rate_variable.empty() && !rates_evaluated) evaluate_cell_rates();
  if (fresh_mass == 0.0) {
    fresh_mass = group_mass();
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "Fix plantcell/drying: {} stages, x = {}; fresh group mass {:.10g}, "
                     "slab thickness {}\n",
                     schedule.size(), joined(schedule), fresh_mass, fresh_thickness);
  }
  // without a fresh stage (x = 1) in the schedule the input state is the reference
  if (!have_reference && schedule[0] < 1.0) {
    const std::vector<double> m = metrics();
    ref_area = m[ComputePlantCellCell::AREA];
    ref_diameter = m[ComputePlantCellCell::DIAMETER];
    ref_perimeter = m[ComputePlantCellCell::PERIMETER];
    ref_roundness = m[ComputePlantCellCell::ROUNDNESS];
    have_reference = true;
  }
  if (stage_start < 0) {
    stage_start = update->ntimestep;
    convergence.start();
    ramp_on();
  }
  if (ambient > 0.0) {
    measure_rings();
    post_force(0);
  }
}

/* ----------------------------------------------------------------------
   ring neighbours (local or ghost indices, closest images) of wall particle i: its two 1-2
   partners, ordered by the ring order (consecutive IDs, the last joined to the first); false if
   i is not a ring particle
------------------------------------------------------------------------- */

bool FixPlantCellDrying::ring_neighbours(int i, int &prev, int &next) const
{
  if (atom->nspecial[i][0] != 2) return false;
  const tagint a = atom->special[i][0], b = atom->special[i][1];
  tagint lo = MIN(a, b), hi = MAX(a, b);
  const tagint tag = atom->tag[i];
  // inside the ID range of its ring: (tag - 1, tag + 1); at the ends the closing bond reverses
  if (!(lo == tag - 1 && hi == tag + 1)) std::swap(lo, hi);
  prev = atom->map(lo);
  next = atom->map(hi);
  if (prev < 0 || next < 0)
    PlantCellCompat::error_one(
        lmp, FLERR,
        fmt::format("Fix plantcell/drying: ring neighbour {} or {} of wall atom {} is not "
                    "available on this rank; increase the communication cutoff",
                    lo, hi, tag));
  prev = domain->closest_image(i, prev);
  next = domain->closest_image(i, next);
  return true;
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
   sense and area of every ring from its signed shoelace area (unwrapped coordinates)
------------------------------------------------------------------------- */

void FixPlantCellDrying::measure_rings()
{
  const tagint *mol = atom->molecule;
  const tagint maxmol = max_molecule();
  std::vector<double> local(maxmol + 1, 0.0);
  ring_sense.assign(maxmol + 1, 0.0);
  const double *const *x = atom->x;
  for (const RingLink &link : ring_links) {
    const int i = link.atom;
    double xu[3];
    domain->unmap(x[i], atom->image[i], xu);
    const double dx = x[link.next][0] - x[i][0], dy = x[link.next][1] - x[i][1];
    local[mol[i]] += xu[0] * dy - xu[1] * dx;
  }
  MPI_Allreduce(local.data(), ring_sense.data(), maxmol + 1, MPI_DOUBLE, MPI_SUM, world);
  ring_area.resize(maxmol + 1);
  for (tagint m = 0; m <= maxmol; m++) {
    double &sense = ring_sense[m];
    ring_area[m] = 0.5 * std::fabs(sense);
    sense = sense > 0.0 ? 1.0 : (sense < 0.0 ? -1.0 : 0.0);
  }
}

/* ----------------------------------------------------------------------
   the pair's gradient factor of every cell: kappa = A / sum_i V_i G_i (ring areas measured)
------------------------------------------------------------------------- */

void FixPlantCellDrying::update_gradient_factors(bool report)
{
  std::vector<double> volumes(ring_area.size(), 0.0), factors(ring_area.size(), 1.0);
  fluid->virial_volumes(volumes);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (size_t m = 0; m < factors.size(); m++) {
    // quantised to 2^-30: the areas and volumes are reduced over the ranks in a rank-dependent
    // order, and their last-bit differences, fed back through the forces, would make the stage
    // rows depend on the number of ranks (by up to 6e-6 over a capped schedule)
    factors[m] = std::ldexp(std::round(std::ldexp(virial_normalisation(ring_area[m], volumes[m]),
                                                  30)),
                            -30);
    if (ring_area[m] > 0.0) {
      lo = MIN(lo, factors[m]);
      hi = MAX(hi, factors[m]);
    }
  }
  fluid->set_gradient_factors(factors);
  if (report && comm->me == 0 && lo <= hi)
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
  const double load = 0.5 * ambient * thickness;
  const double *const *x = atom->x;
  double **f = atom->f;
  const tagint *mol = atom->molecule;
  for (const RingLink &link : ring_links) {
    const int i = link.atom;
    const double sense = ring_sense[mol[i]];
    const double dx = x[link.next][0] - x[link.prev][0], dy = x[link.next][1] - x[link.prev][1];
    // counter-clockwise ring: (dy, -dx) points outwards
    f[i][0] -= sense * load * dy;
    f[i][1] += sense * load * dx;
  }
}

/* ----------------------------------------------------------------------
   x of the stage before the current one (1 before the first)
------------------------------------------------------------------------- */

double FixPlantCellDrying::stage_x_from() const
{
  return stage > 0 ? schedule[stage - 1] : 1.0;
}

/* ----------------------------------------------------------------------
   the next increment of x towards the stage's x: a stage's change of x is applied in `ramp`
   equal increments at successive checks, so that the fluid tension each one causes (K times
   the density change) stays small; the stage's relaxation is tracked after the last one
------------------------------------------------------------------------- */

void FixPlantCellDrying::ramp_on()
{
  const double from = stage_x_from(), to = schedule[stage];
  if (ramp_step >= ramp || from == to) {
    ramp_step = ramp;
    return;
  }
  ramp_step++;
  apply_stage(ramp_step == ramp ? to : from + (to - from) * ramp_step / ramp);
  convergence.start();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::end_of_step()
{
  if (stage >= (int) schedule.size()) return;
  if (virial_correction) {
    // the cells change shape: the fluid follows its wall
    measure_rings();
    update_gradient_factors(false);
  }
  const std::vector<double> m = metrics();
  const double area = m[ComputePlantCellCell::AREA];
  if (thickness_law == ThicknessLaw::ISOTROPIC && have_reference && x_applied < 1.0)
    set_thickness(fresh_thickness * thickness_ratio(thickness_law, area / ref_area));
  if (ramp_step < ramp) {
    ramp_on();
    return;
  }
  const bool converged = convergence.update(kinetic_energy(), area);
  if (converged || update->ntimestep - stage_start >= max_steps) finish_stage(converged);
}

/* ----------------------------------------------------------------------
   record the stage; enter the next one or end the run
------------------------------------------------------------------------- */

void FixPlantCellDrying::finish_stage(bool converged)
{
  const std::vector<double> m = metrics();
  using C = ComputePlantCellCell;
  if (!have_reference) {
    ref_area = m[C::AREA];
    ref_diameter = m[C::DIAMETER];
    ref_perimeter = m[C::PERIMETER];
    ref_roundness = m[C::ROUNDNESS];
    have_reference = true;
  }
  const bigint steps = update->ntimestep - stage_start;
  // mean spacing of the group's particles now: cell area per particle
  const double ngroup = (double) group->count(igroup);
  const double spacing = ngroup > 0 ? std::sqrt(m[C::AREA] * m[C::NCELLS] / ngroup) : 0.0;
  const double dmin = min_pair_distance();

  double row[NCOLUMNS];
  row[STAGE] = stage + 1;
  row[MOISTURE] = schedule[stage];
  row[AREA_RATIO] = m[C::AREA] / ref_area;
  row[DIAMETER_RATIO] = m[C::DIAMETER] / ref_diameter;
  row[PERIMETER_RATIO] = m[C::PERIMETER] / ref_perimeter;
  row[ROUNDNESS_RATIO] = m[C::ROUNDNESS] / ref_roundness;
  row[ELONGATION] = m[C::ELONGATION];
  row[COMPACTNESS] = m[C::COMPACTNESS];
  // the wall carries the gauge turgor: the fluid pressure less the ambient pressure outside
  const double turgor = m[C::PRESSURE] - ambient;
  const double force_theory = turgor * 0.5 * m[C::DIAMETER] * thickness;
  row[TURGOR] = turgor;
  row[DENSITY] = m[C::DENSITY];
  row[CONSISTENCY] = ambient == 0.0
      ? m[C::CONSISTENCY]
      : (force_theory != 0.0 ? (m[C::BOND_FORCE] - force_theory) / force_theory : 0.0);
  row[LEAKS] = m[C::LEAKS_TOTAL];
  row[MIN_DISTANCE] = spacing > 0.0 ? dmin / spacing : 0.0;
  row[NEIGH_MAX] = m[C::NEIGH_MAX];
  row[MASS_RATIO] = group_mass() / fresh_mass;
  row[THICKNESS] = thickness;
  row[STEPS] = (double) steps;
  row[CONVERGED] = converged ? 1.0 : 0.0;
  row[WALL_TIME] = MPI_Wtime() - stage_wall_start;
  // the share of the wall tension that the neighbouring cells' adhesion carries: the static
  // balance of a cell in a cluster is consistency = neighbour_load, of a lone cell 0
  // (+ 0.0: no -0 in the rows when the load is 0 and the turgor negative)
  row[NEIGHBOUR_LOAD] = force_theory != 0.0 ? neighbour_tension() / force_theory + 0.0 : 0.0;
  rows.insert(rows.end(), row, row + NCOLUMNS);
  write_row(row);

  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "Drying stage {}/{} x = {}: {} after {} steps ({:.3g} s): A/A0 {:.5f} D/D0 "
                   "{:.5f} P/P0 {:.5f} R/R0 {:.5f} turgor {:.4g} consistency {:.4g} leaks {} "
                   "dmin/spacing {:.3f}\n",
                   stage + 1, schedule.size(), schedule[stage],
                   converged ? "converged" : "step cap", steps, row[WALL_TIME], row[AREA_RATIO],
                   row[DIAMETER_RATIO], row[PERIMETER_RATIO], row[ROUNDNESS_RATIO], row[TURGOR],
                   row[CONSISTENCY], row[LEAKS], row[MIN_DISTANCE]);
    if (!converged)
      error->warning(FLERR,
                     "Fix plantcell/drying: stage {} (x = {}) hit the step cap {} before "
                     "converging (kinetic energy {:.3g} of its stage peak {:.3g})",
                     stage + 1, schedule[stage], max_steps, kinetic_energy(), convergence.peak());
  } else if (!converged)
    kinetic_energy();    // collective

  stage++;
  stage_start = update->ntimestep;
  stage_wall_start = MPI_Wtime();
  convergence.start();
  ramp_step = 0;
  if (stage < (int) schedule.size()) {
    ramp_on();
  } else {
    // end the run as fix halt does; post_run() restores the user's time limit
    timer->force_timeout();
    stopped_run = true;
    if (comm->me == 0) utils::logmesg(lmp, "Fix plantcell/drying: schedule done, run ends\n");
  }
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::post_run()
{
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
  // the neighbourhoods change as the cells shrink
  for (int ifix = 0; ifix < modify->nfix; ifix++)
    if (auto fn = dynamic_cast<FixPlantCellFN *>(modify->fix[ifix])) fn->request_rebuild();
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::apply_wall_laws()
{
  auto rest_at = [&](double x) {
    return rest_length_factor(x, contraction);
  };
  // the wall is a slab of thickness T too: its stretching stiffness scales with T/T0
  auto stiffness_at = [&](double x) {
    return stiffness_factor(x, stiffening) * thickness / fresh_thickness;
  };
  std::vector<double> cell_rest, cell_stiffness;    // per molecule ID, with cell_rate
  for (size_t m = 0; m < cell_rates.size(); m++) {
    const double x_cell = moisture_of_cell(x_applied, (tagint) m);
    cell_rest.push_back(rest_at(x_cell));
    cell_stiffness.push_back(stiffness_at(x_cell));
  }
  for (WallModel *w : walls) {
    if (cell_rates.empty()) {
      w->set_rest_length_factor(rest_at(x_applied));
      w->set_stiffness_factor(stiffness_at(x_applied));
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
  if (t == thickness) return;
  const double factor = thickness / t;
  double *rho = atom->rho;
  for (int i = 0; i < atom->nlocal; i++) rho[i] *= factor;
  comm_stage = COMM_RHO;
  PlantCellCompat::forward_comm(comm, this);
  fluid->set_slab_thickness(t);
  thickness = t;
  apply_wall_laws();
}

/* ----------------------------------------------------------------------
   areal summation density of every local atom over the neighbours of its own cell (molecule)
------------------------------------------------------------------------- */

void FixPlantCellDrying::summation_densities(std::vector<double> &out)
{
  neighbor->build_one(list);
  out.assign(atom->nlocal, 0.0);
  const double *const *x = atom->x;
  const int *type = atom->type;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *mass = atom->mass;
  const tagint *mol = atom->molecule;
  auto mass_of = [&](int k) {
    return rmass ? rmass[k] : mass[type[k]];
  };
  with_kernel(kernel, fluid->smoothing_length(), domain->dimension, [&](const auto &w) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const tagint moli = mol ? mol[i] : 0;
      auto same_cell = [&](int j) {
        return !mol || mol[j] == moli;
      };
      out[i] = summation_density(w, i, list->firstneigh[i], list->numneigh[i], NEIGHMASK, x,
                                 mass_of, same_cell);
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
  neighbor->build_one(list);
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

/* ---------------------------------------------------------------------- */

std::vector<double> FixPlantCellDrying::metrics()
{
  if (cell->invoked_vector != update->ntimestep) cell->compute_vector();
  return std::vector<double>(cell->vector, cell->vector + cell->size_vector);
}

// the wall tension (force) that the other cells' forces add, averaged over the cells like the
// compute's columns: the virial of those forces about the cell's centroid over its perimeter
double FixPlantCellDrying::neighbour_tension()
{
  using C = ComputePlantCellCell;
  if (!fluid || !atom->molecule_flag) return 0.0;
  metrics();    // the compute's per-cell table of this step
  const int ncells = cell->size_array_rows;
  std::vector<double> centroid_xy(2 * (ncells + 1), 0.0), virials(ncells + 1, 0.0);
  for (int c = 0; c < ncells; c++) {
    centroid_xy[2 * (c + 1)] = cell->array[c][C::CENTROID_X];
    centroid_xy[2 * (c + 1) + 1] = cell->array[c][C::CENTROID_Y];
  }
  fluid->neighbour_virials(centroid_xy, virials);
  double sum = 0.0;
  int nvalid = 0;
  for (int c = 0; c < ncells; c++)
    if (cell->array[c][C::NWALL] >= 3.0 && cell->array[c][C::PERIMETER] > 0.0) {
      sum += virials[c + 1] / cell->array[c][C::PERIMETER];
      nvalid++;
    }
  return nvalid ? sum / nvalid : 0.0;
}

/* ---------------------------------------------------------------------- */

double FixPlantCellDrying::compute_vector(int n)
{
  if (rows.empty()) return 0.0;
  return rows[rows.size() - NCOLUMNS + n];
}

double FixPlantCellDrying::compute_array(int i, int j)
{
  const size_t k = (size_t) i * NCOLUMNS + j;
  return k < rows.size() ? rows[k] : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixPlantCellDrying::write_header()
{
  fmt::print(fp,
             "# fix plantcell/drying {}: one row per stage; ratios to the fresh state; "
             "turgor in pressure units; density in mass/volume; dmin/spacing = smallest group "
             "pair distance over sqrt(cell area per group particle); walltime in s\n",
             id);
  for (int c = 0; c < NCOLUMNS; c++) fmt::print(fp, "{}{}", c ? "," : "", COLUMN_NAMES[c]);
  fmt::print(fp, "\n");
  fflush(fp);
}

void FixPlantCellDrying::write_row(const double *row)
{
  if (!fp) return;
  for (int c = 0; c < NCOLUMNS; c++) fmt::print(fp, "{}{:.10g}", c ? "," : "", row[c]);
  fmt::print(fp, "\n");
  fflush(fp);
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
   restart: the schedule (must match), the stage state, the references, the finished rows, the
   per-cell rates (checked against the variable at the first setup)
------------------------------------------------------------------------- */

void FixPlantCellDrying::write_restart(FILE *file)
{
  std::vector<double> buf = {(double) RESTART_FORMAT, (double) schedule.size()};
  buf.insert(buf.end(), schedule.begin(), schedule.end());
  const StageConvergence::State s = convergence.state();
  buf.insert(buf.end(),
             {(double) stage, x_applied, (double) ramp_step, (double) stage_start,
              (double) have_reference, ref_area, ref_diameter, ref_perimeter, ref_roundness,
              fresh_mass, fresh_thickness, thickness, s.ke_peak, s.previous_metric,
              (double) s.have_metric, (double) rows.size()});
  buf.insert(buf.end(), rows.begin(), rows.end());
  buf.push_back((double) cell_rates.size());
  buf.insert(buf.end(), cell_rates.begin(), cell_rates.end());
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
  if ((int) buf[k++] != RESTART_FORMAT)
    error->all(FLERR, "Fix plantcell/drying: restart record format {} is not {}", buf[0],
               RESTART_FORMAT);
  const size_t n = (size_t) buf[k++];
  const std::vector<double> stored(buf + k, buf + k + n);
  k += n;
  if (stored != schedule)
    error->all(FLERR,
               "Fix plantcell/drying: the restart file continues the schedule x = {}, "
               "not x = {}",
               joined(stored), joined(schedule));
  stage = (int) buf[k++];
  x_applied = buf[k++];
  ramp_step = (int) buf[k++];
  stage_start = (bigint) buf[k++];
  have_reference = buf[k++] != 0.0;
  ref_area = buf[k++];
  ref_diameter = buf[k++];
  ref_perimeter = buf[k++];
  ref_roundness = buf[k++];
  fresh_mass = buf[k++];
  fresh_thickness = buf[k++];
  thickness = buf[k++];
  StageConvergence::State s;
  s.ke_peak = buf[k++];
  s.previous_metric = buf[k++];
  s.have_metric = buf[k++] != 0.0;
  convergence.restore(s);
  const size_t nrows = (size_t) buf[k++];
  rows.assign(buf + k, buf + k + nrows);
  k += nrows;
  const size_t ncells = (size_t) buf[k++];
  cell_rates.assign(buf + k, buf + k + ncells);
  for (size_t r = 0; r < nrows; r += NCOLUMNS) write_row(&rows[r]);
}
