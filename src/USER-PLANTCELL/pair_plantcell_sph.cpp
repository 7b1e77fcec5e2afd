/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   pair_style plantcell/sph: the cell fluid (weakly compressible SPH with continuity density,
   Morris viscosity, optional Monaghan artificial viscosity), its SPH coupling to the wall
   particles, the fluid-wall boundary repulsion, the wall self-contact and the cell-cell adhesion
   (middle lamella). Interaction matrix (cell = molecule ID; all atoms one cell without IDs):
                     same cell                         different cells
     fluid-fluid     SPH                               nothing
     fluid-wall      SPH + boundary law                nothing
     wall-wall       contact law (non-bonded pairs)    adhesion law
   Wall-wall pairs of a cell have no SPH term: the wall is a solid whose in-plane stress is the
   bond tension; an SPH pressure between wall particles would add a fluid stress along the wall
   (a tension error of order wall spacing / cell radius) and make the wall pressure follow the wall
   stretch. Wall particles carry density and pressure through their fluid neighbors.
   2-D slab model: masses are slab masses, rho is volumetric, SPH sums are divided by the slab
   thickness T. Which terms a type pair has is decided at init; the pair loop is instantiated for
   the kernel and for the optional terms the run uses.
------------------------------------------------------------------------- */

#include "pair_plantcell_sph.h"

#include "angle.h"
#include "angle_hybrid.h"
#include "atom.h"
#include "bond.h"
#include "bond_hybrid.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "plantcell_compat.h"
#include "plantcell_gradient.h"
#include "plantcell_reference.h"
#include "plantcell_timestep.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <sstream>

using namespace LAMMPS_NS;
using namespace PlantCell;

namespace {
const char cite_plantcell[] =
    "USER-PLANTCELL package (SPH-DEM plant tissue drying, fixed-neighbourhood SPH, unit cells):\n\n"
    "@Article{Karunasena14,\n"
    " author = {H. C. P. Karunasena and W. Senadeera and R. J. Brown and Y. T. Gu},\n"
    " title = {A particle based model to simulate microscale morphological changes of plant "
    "tissues during drying},\n"
    " journal = {Soft Matter},\n"
    " year = 2014,\n"
    " volume = 10,\n"
    " pages = {5249--5268}\n"
    "}\n\n"
    "@Misc{PlantCellUnitCell,\n"
    " title = {A unit cell approach to reduce computational time of meshfree based plant tissue "
    "models},\n"
    " note = {the fixed-neighbourhood SPH (FN-SPH) unit cell of seven cells}\n"
    "}\n\n";
// version of the restart record (1: without the guard, 2: without wall_pressure)
constexpr int PARAMETER_FORMAT = 3;
// default guard: density within [0.25, 2] rho0 (2 rho0: a pressure of K, far beyond any turgor;
// the low bound leaves room for fix plantcell/drying, which lowers the density with the mass
// before the cell shrinks: 0.48 rho0 seen at x = 0.2), speed below the sound speed at rho0
// (weakly compressible SPH assumes Mach << 1)
constexpr double GUARD_LO = 0.25, GUARD_HI = 2.0, GUARD_SPEED_AUTO = 0.0;
// the thickest slab accepted, in smoothing lengths
constexpr double MAX_THICKNESS_OVER_H = 1.0e6;
}    // namespace

/* ---------------------------------------------------------------------- */

PairPlantCellSPH::PairPlantCellSPH(LAMMPS *lmp) :
    Pair(lmp), h(0.0), kernel(KernelKind::CUBIC), thickness(100.0), current_thickness(100.0),
    eos_kind(EOSKind::LINEAR),
    gamma(7.0), p_background(0.0), dt_check(1), wall_mirror(1), guard(1), guard_lo(GUARD_LO),
    guard_hi(GUARD_HI), guard_speed(GUARD_SPEED_AUTO), any_artvisc(false), any_law(false),
    inv_thickness(1.0), info_printed(false), printed_dt(-1.0), guard_speed_sq(0.0), nmax(0),
    atom_pressure(nullptr), p_over_rho2(nullptr), inv_rho(nullptr), external_list(nullptr),
    ntypes_p1(0)
{
  if (lmp->citeme) lmp->citeme->add(cite_plantcell);
  restartinfo = 1;
  single_enable = 0;
  comm_forward = 3;
}

/* ---------------------------------------------------------------------- */

PairPlantCellSPH::~PairPlantCellSPH()
{
  memory->destroy(atom_pressure);
  memory->destroy(p_over_rho2);
  memory->destroy(inv_rho);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  ntypes_p1 = n + 1;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  types.assign(n + 1, TypeProps());
  coeffs.assign((n + 1) * (n + 1), PairCoeffs());
}

/* ----------------------------------------------------------------------
   pair_style plantcell/sph h H | cutoff RC  [kernel K] [thickness T] [eos linear|tait]
                            [gamma G] [background PB] [dt_check yes|no]
                            [wall_pressure own|mirror]
                            [guard yes|no] [guard_density LO HI] [guard_speed V|auto]
------------------------------------------------------------------------- */

void PairPlantCellSPH::settings(int narg, char **arg)
{
  h = 0.0;
  kernel = KernelKind::CUBIC;
  thickness = 100.0;
  eos_kind = EOSKind::LINEAR;
  gamma = 7.0;
  p_background = 0.0;
  dt_check = 1;
  wall_mirror = 1;
  guard = 1;
  guard_lo = GUARD_LO;
  guard_hi = GUARD_HI;
  guard_speed = GUARD_SPEED_AUTO;
  info_printed = false;
  int iarg = 0;
  auto value = [&](const char *what) {
    if (iarg + 2 > narg) error->all(FLERR, "Pair style plantcell/sph: missing value of {}", what);
    return arg[iarg + 1];
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "h" || key == "cutoff") {
      const double v = utils::numeric(FLERR, value(key.c_str()), false, lmp);
      if (v <= 0.0) error->all(FLERR, "Pair style plantcell/sph: {} = {} must be > 0", key, v);
      h = key == "h" ? v : v / KERNEL_SUPPORT;
    } else if (key == "kernel") {
      if (!kernel_from_name(value("kernel"), kernel))
        error->all(FLERR, "Pair style plantcell/sph: unknown kernel '{}' (cubic, wendland or lucy)",
                   arg[iarg + 1]);
    } else if (key == "thickness") {
      thickness = utils::numeric(FLERR, value("thickness"), false, lmp);
      if (thickness <= 0.0)
        error->all(FLERR, "Pair style plantcell/sph: thickness = {} must be > 0", thickness);
    } else if (key == "eos") {
      const std::string law = value("eos");
      if (law == "linear")
        eos_kind = EOSKind::LINEAR;
      else if (law == "tait")
        eos_kind = EOSKind::TAIT;
      else
        error->all(FLERR, "Pair style plantcell/sph: unknown eos '{}' (linear or tait)", law);
    } else if (key == "gamma") {
      gamma = utils::numeric(FLERR, value("gamma"), false, lmp);
      if (gamma <= 1.0)
        error->all(FLERR, "Pair style plantcell/sph: gamma = {} must be > 1", gamma);
    } else if (key == "background") {
      p_background = utils::numeric(FLERR, value("background"), false, lmp);
      if (p_background < 0.0)
        error->all(FLERR, "Pair style plantcell/sph: background pressure = {} must be >= 0",
                   p_background);
    } else if (key == "dt_check") {
      const std::string flag = value("dt_check");
      if (flag == "yes")
        dt_check = 1;
      else if (flag == "no")
        dt_check = 0;
      else
        error->all(FLERR, "Pair style plantcell/sph: dt_check '{}' must be yes or no", flag);
    } else if (key == "wall_pressure") {
      const std::string mode = value("wall_pressure");
      if (mode == "own")
        wall_mirror = 0;
      else if (mode == "mirror")
        wall_mirror = 1;
      else
        error->all(FLERR, "Pair style plantcell/sph: wall_pressure '{}' must be own or mirror",
                   mode);
    } else if (key == "guard") {
      const std::string flag = value("guard");
      if (flag == "yes")
        guard = 1;
      else if (flag == "no")
        guard = 0;
      else
        error->all(FLERR, "Pair style plantcell/sph: guard '{}' must be yes or no", flag);
    } else if (key == "guard_density") {
      if (iarg + 3 > narg)
        error->all(FLERR,
                   "Pair style plantcell/sph: guard_density needs LO HI (fractions of rho0)");
      guard_lo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      guard_hi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(guard_lo > 0.0 && guard_lo < 1.0 && guard_hi > 1.0))
        error->all(FLERR,
                   "Pair style plantcell/sph: guard_density {} {} must be 0 < LO < 1 < HI "
                   "(fractions of rho0)",
                   guard_lo, guard_hi);
      iarg++;
    } else if (key == "guard_speed") {
      const std::string v = value("guard_speed");
      if (v == "auto")
        guard_speed = GUARD_SPEED_AUTO;
      else {
        guard_speed = utils::numeric(FLERR, v.c_str(), false, lmp);
        if (guard_speed <= 0.0)
          error->all(FLERR, "Pair style plantcell/sph: guard_speed = {} must be > 0 (or auto)",
                     guard_speed);
      }
    } else
      error->all(FLERR, "Pair style plantcell/sph: unknown keyword '{}'", key);
    iarg += 2;
  }
  if (h <= 0.0)
    error->all(FLERR,
               "Pair style plantcell/sph: give the smoothing length (h H) or the kernel "
               "support (cutoff 2H)");
  // a slab is at most MAX_THICKNESS_OVER_H smoothing lengths thick: beyond that the slab masses
  // and forces leave the range of double precision
  if (thickness > MAX_THICKNESS_OVER_H * h)
    error->all(FLERR,
               "Pair style plantcell/sph: thickness = {} is outside the accepted range (0, {:.6g}] "
               "= (0, {:g} h] for h = {}",
               thickness, MAX_THICKNESS_OVER_H * h, MAX_THICKNESS_OVER_H, h);
  current_thickness = thickness;
}

/* ----------------------------------------------------------------------
   pair_coeff I J keyword values ...
   pair_coeff * * file FILE name1 ... nameN      (one name or NULL per atom type)
------------------------------------------------------------------------- */

void PairPlantCellSPH::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "Pair coeff plantcell/sph: expected 'pair_coeff I J keyword values ...'");
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;

  if (strcmp(arg[2], "file") == 0) {
    if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
      error->all(FLERR, "Pair coeff plantcell/sph: a parameter file needs 'pair_coeff * * file'");
    if (narg != 4 + ntypes)
      error->all(FLERR,
                 "Pair coeff plantcell/sph: 'pair_coeff * * file FILE' needs one material name "
                 "(or NULL) per atom type: {} names for {} types",
                 narg - 4, ntypes);
    read_parameter_file(arg[3], std::vector<std::string>(arg + 4, arg + narg));
    return;
  }

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, ntypes, jlo, jhi, error);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      apply_keywords(i, j, narg - 2, arg + 2, i == j, 1.0);
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "Pair coeff plantcell/sph: no type pair in {} {}", arg[0], arg[1]);
}

/* ----------------------------------------------------------------------
   the keywords of one pair_coeff (or parameter file) line for the type pair (i, j); type
   keywords (fluid, wall) set type i and need a diagonal pair; the contact laws' lengths are
   multiplied by length_scale; nothing changes on an error
------------------------------------------------------------------------- */

void PairPlantCellSPH::apply_keywords(int i, int j, int narg, char **arg, bool diagonal,
                                      double length_scale)
{
  PairCoeffs c = coeffs[pair_index(i, j)];
  TypeProps t = types[i];
  int iarg = 0;
  auto number = [&](int k) {
    if (iarg + k >= narg)
      error->all(FLERR, "Pair coeff plantcell/sph: keyword '{}' needs more values", arg[iarg]);
    return utils::numeric(FLERR, arg[iarg + k], false, lmp);
  };
  auto exponent = [&](int k) {
    if (iarg + k >= narg)
      error->all(FLERR, "Pair coeff plantcell/sph: keyword '{}' needs more values", arg[iarg]);
    return utils::inumeric(FLERR, arg[iarg + k], false, lmp);
  };
  auto law = [&](ContactLaw &l, bool attractive) {
    l.depth = number(1);
    l.r0 = length_scale * number(2);
    int k = 3;
    l.cutoff = attractive ? length_scale * number(k++) : l.r0;
    l.p1 = exponent(k++);
    l.p2 = exponent(k++);
    if (l.depth < 0.0 || l.r0 <= 0.0)
      error->all(FLERR,
                 "Pair coeff plantcell/sph: {} needs D >= 0 and r0 > 0 (got D = {}, r0 = {})",
                 arg[iarg], l.depth, l.r0);
    if (l.cutoff < l.r0)
      error->all(FLERR, "Pair coeff plantcell/sph: {} cutoff rc = {} must be >= r0 = {}", arg[iarg],
                 l.cutoff, l.r0);
    if (l.p2 < 1 || l.p1 <= l.p2)
      error->all(FLERR, "Pair coeff plantcell/sph: {} exponents must be p1 > p2 >= 1 (got {} {})",
                 arg[iarg], l.p1, l.p2);
    return k;
  };

  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "fluid" || key == "wall") {
      if (!diagonal)
        error->all(FLERR, "Pair coeff plantcell/sph: '{}' sets a type: use it with I = J", key);
      t.role = key == "fluid" ? FLUID : WALL;
      t.rho0 = number(1);
      t.bulk_modulus = number(2);
      if (t.rho0 <= 0.0 || t.bulk_modulus <= 0.0)
        error->all(FLERR, "Pair coeff plantcell/sph: {} needs rho0 > 0 and K > 0 (got {} {})", key,
                   t.rho0, t.bulk_modulus);
      iarg += 3;
    } else if (key == "viscosity") {
      c.viscosity = number(1);
      if (c.viscosity < 0.0)
        error->all(FLERR, "Pair coeff plantcell/sph: viscosity = {} must be >= 0", c.viscosity);
      iarg += 2;
    } else if (key == "artvisc") {
      c.alpha = number(1);
      if (c.alpha < 0.0)
        error->all(FLERR, "Pair coeff plantcell/sph: artvisc alpha = {} must be >= 0", c.alpha);
      iarg += 2;
    } else if (key == "boundary") {
      iarg += law(c.boundary, false);
    } else if (key == "contact") {
      iarg += law(c.contact, false);
    } else if (key == "adhesion") {
      iarg += law(c.adhesion, true);
    } else
      error->all(FLERR, "Pair coeff plantcell/sph: unknown keyword '{}'", key);
  }
  coeffs[pair_index(i, j)] = c;
  types[i] = t;
}

/* ----------------------------------------------------------------------
   parameter file: '#' starts a comment; the first statement is 'units STYLE'; an optional
   'reference_h H' makes the lengths of the contact laws that follow those of a scene with
   smoothing length H, scaled by h/H for this pair style's h (they follow the particle spacing);
   every other line is 'NAME1 NAME2 keyword values ...' with the keywords of pair_coeff, applied
   to every type pair whose material names are NAME1 and NAME2 (type keywords where
   NAME1 = NAME2)
------------------------------------------------------------------------- */

void PairPlantCellSPH::read_parameter_file(const std::string &file,
                                           const std::vector<std::string> &names)
{
  std::string text;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(file, lmp, nullptr);
    if (!fp)
      PlantCellCompat::error_one(
          lmp, FLERR, fmt::format("Pair coeff plantcell/sph: cannot open parameter file {}", file));
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
    fclose(fp);
  }
  int size = (int) text.size();
  MPI_Bcast(&size, 1, MPI_INT, 0, world);
  text.resize(size);
  MPI_Bcast(&text[0], size, MPI_CHAR, 0, world);

  const int ntypes = atom->ntypes;
  std::istringstream lines(text);
  std::string line;
  bool have_units = false;
  double length_scale = 1.0;
  int lineno = 0;
  std::vector<bool> named(names.size(), false);
  while (std::getline(lines, line)) {
    lineno++;
    line = line.substr(0, line.find('#'));
    std::vector<std::string> words = utils::split_words(line);
    if (words.empty()) continue;
    if (!have_units) {
      if (words.size() != 2 || words[0] != "units")
        error->all(FLERR,
                   "Pair coeff plantcell/sph: {} line {}: the first statement must be "
                   "'units STYLE'",
                   file, lineno);
      if (words[1] != update->unit_style)
        error->all(FLERR,
                   "Pair coeff plantcell/sph: parameter file {} is in units {}, the run in "
                   "units {}",
                   file, words[1], update->unit_style);
      have_units = true;
      continue;
    }
    if (words[0] == "reference_h") {
      if (words.size() != 2 || !utils::is_double(words[1]) || !(std::stod(words[1]) > 0.0))
        error->all(FLERR,
                   "Pair coeff plantcell/sph: {} line {}: expected 'reference_h H' with H > 0",
                   file, lineno);
      length_scale = h / std::stod(words[1]);
      continue;
    }
    if (words.size() < 3)
      error->all(FLERR, "Pair coeff plantcell/sph: {} line {}: expected 'NAME1 NAME2 keyword ...'",
                 file, lineno);
    std::vector<char *> args;
    for (size_t k = 2; k < words.size(); k++) args.push_back(&words[k][0]);
    for (int i = 1; i <= ntypes; i++)
      for (int j = i; j <= ntypes; j++) {
        const std::string &a = names[i - 1], &b = names[j - 1];
        if (!((a == words[0] && b == words[1]) || (a == words[1] && b == words[0]))) continue;
        apply_keywords(i, j, (int) args.size(), args.data(), i == j || words[0] == words[1],
                       length_scale);
        if (words[0] == words[1] && i != j) {
          // both types carry the material: its type keywords apply to each of them
          apply_keywords(j, j, (int) args.size(), args.data(), true, length_scale);
          setflag[j][j] = 1;
        }
        setflag[i][j] = 1;
        named[i - 1] = named[j - 1] = true;
      }
  }
  if (!have_units) error->all(FLERR, "Pair coeff plantcell/sph: {} has no 'units' statement", file);
  for (int i = 1; i <= ntypes; i++)
    if (names[i - 1] != "NULL" && !named[i - 1])
      error->all(FLERR, "Pair coeff plantcell/sph: material '{}' (type {}) is not in {}",
                 names[i - 1], i, file);
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::init_style()
{
  if (!atom->rho_flag || !atom->vest_flag)
    error->all(FLERR, "Pair style plantcell/sph requires atom_style sph (or hybrid ... sph)");
  if (force->ftm2v != 1.0)
    error->all(FLERR,
               "Pair style plantcell/sph requires a unit style with ftm2v = 1 (lj, si, cgs, "
               "micro, nano) as fix sph does; this run has units {}",
               update->unit_style);
  inv_thickness = domain->dimension == 2 ? 1.0 / current_thickness : 1.0;
  // fixed neighborhoods (fix plantcell/fn) replace LAMMPS's list: then no list is requested
  external_list = nullptr;
  for (int ifix = 0; ifix < modify->nfix; ifix++)
    if (auto provider = dynamic_cast<PlantCell::NeighborProvider *>(modify->fix[ifix]))
      external_list = provider->neighbor_list();
  if (!external_list)
    PlantCellCompat::request_list(neighbor, this, instance_me, PlantCellCompat::ListKind::HALF);

  const int n = atom->ntypes;
  eos.assign(n + 1, EOS());
  for (int i = 1; i <= n; i++)
    if (types[i].role != NO_ROLE) {
      // a background beyond the bulk modulus is no longer a small offset of a weakly
      // compressible fluid (and 1e300 overflows the forces)
      if (p_background >= types[i].bulk_modulus)
        error->all(FLERR,
                   "Pair style plantcell/sph: background pressure {} is outside the accepted "
                   "range [0, K) = [0, {}) set by the bulk modulus of atom type {}",
                   p_background, types[i].bulk_modulus, i);
      eos[i] = EOS(eos_kind, types[i].rho0, types[i].bulk_modulus, p_background, gamma);
    }
  rho_lo.assign(n + 1, 0.0);
  rho_hi.assign(n + 1, HUGE_VAL);
  double c0_max = 0.0;
  for (int i = 1; i <= n; i++)
    if (types[i].role != NO_ROLE && guard) {
      rho_lo[i] = guard_lo * types[i].rho0;
      rho_hi[i] = guard_hi * types[i].rho0;
      c0_max = MAX(c0_max, std::sqrt(eos[i].sound_speed_sq(types[i].rho0)));
    }
  const double vmax = guard_speed > 0.0 ? guard_speed : c0_max;
  guard_speed_sq = guard ? vmax * vmax : HUGE_VAL;
  terms_same.assign((n + 1) * (n + 1), 0);
  terms_other.assign((n + 1) * (n + 1), 0);
  law_same.assign((n + 1) * (n + 1), ContactLaw());
  law_other.assign((n + 1) * (n + 1), ContactLaw());
  visc2.assign((n + 1) * (n + 1), 0.0);
  alpha_c.assign((n + 1) * (n + 1), 0.0);
  side_weights.assign(2 * (n + 1) * (n + 1), 1.0);
  any_artvisc = any_law = false;
  rules.row = n + 1;
  rules.same = terms_same.data();
  rules.other = terms_other.data();
  rules.side_weights = side_weights.data();
  rules.law_same = law_same.data();
  rules.law_other = law_other.data();
  rules.cutsq = cutsq;
  rules.sph_cutoff_sq = (KERNEL_SUPPORT * h) * (KERNEL_SUPPORT * h);

  if (!info_printed && comm->me == 0) {
    utils::logmesg(lmp,
                   "Pair plantcell/sph: {} kernel, smoothing length h = {}, kernel support "
                   "(cutoff) 2h = {}; {} EOS, background pressure {}; slab thickness T = {}{}; "
                   "wall pressure {}\n",
                   kernel_name(kernel), h, KERNEL_SUPPORT * h,
                   eos_kind == EOSKind::TAIT ? "Tait" : "linear", p_background, thickness,
                   domain->dimension == 2 ? "" : " (unused in 3-D)",
                   wall_mirror ? "mirrored from the fluid" : "own");
    if (guard)
      utils::logmesg(lmp,
                     "Pair plantcell/sph guard: density in [{}, {}] rho0, speed <= {:.4g}, "
                     "finite forces\n",
                     guard_lo, guard_hi, vmax);
    info_printed = true;
  }
}

/* ----------------------------------------------------------------------
   decide the terms of the type pair (i, j) for the same cell and for different cells
------------------------------------------------------------------------- */

double PairPlantCellSPH::init_one(int i, int j)
{
  for (int t : {i, j})
    if (types[t].role == NO_ROLE)
      error->all(FLERR,
                 "Pair plantcell/sph: atom type {} has no role: set it with "
                 "'pair_coeff {} {} fluid|wall rho0 K'",
                 t, t, t);
  const int ij = pair_index(i, j);
  if (!setflag[i][j]) {
    // Morris's pair viscosity for two fluids: harmonic mean; no contact law unless given
    const PairCoeffs &a = coeffs[pair_index(i, i)], &b = coeffs[pair_index(j, j)];
    PairCoeffs mixed;
    if (a.viscosity + b.viscosity > 0.0)
      mixed.viscosity = 2.0 * a.viscosity * b.viscosity / (a.viscosity + b.viscosity);
    mixed.alpha = 0.5 * (a.alpha + b.alpha);
    coeffs[ij] = mixed;
  }
  const PairCoeffs &c = coeffs[ij];
  const int ri = types[i].role, rj = types[j].role;
  const bool fluid_wall = (ri == FLUID && rj == WALL) || (ri == WALL && rj == FLUID);
  const bool wall_wall = ri == WALL && rj == WALL;
  if (c.boundary.active() && !fluid_wall)
    error->all(FLERR,
               "Pair coeff plantcell/sph: 'boundary' acts between fluid and wall types, "
               "not on type pair {} {}",
               i, j);
  if ((c.contact.active() || c.adhesion.active()) && !wall_wall)
    error->all(FLERR,
               "Pair coeff plantcell/sph: 'contact' and 'adhesion' act between wall types, "
               "not on type pair {} {}",
               i, j);

  unsigned char same = wall_wall ? 0 : SPH;
  ContactLaw lsame = fluid_wall ? c.boundary : c.contact;
  if (lsame.active()) same |= LAW;
  const unsigned char other = c.adhesion.active() ? LAW : 0;
  if (same & LAW || other) {
    any_law = true;
    if (atom->molecular != Atom::ATOMIC) {
      // bonded wall neighbors must be told apart (special bits) or left out of the list
      for (int level = 1; level <= 3; level++)
        if (force->special_lj[level] == 1.0 && force->special_coul[level] == 1.0)
          error->all(FLERR,
                     "Pair plantcell/sph: special_bonds lj/coul 1.0 (1-{} neighbors) hides "
                     "bonded wall pairs from the wall contact laws; use the default "
                     "special_bonds lj/coul 0 0 0 or any weight other than 1",
                     level + 1);
    }
  }
  if (c.alpha > 0.0 && (same & SPH)) any_artvisc = true;
  const double c_mean = 0.5 *
      (std::sqrt(types[i].bulk_modulus / types[i].rho0) +
       std::sqrt(types[j].bulk_modulus / types[j].rho0));
  const int ji = pair_index(j, i);
  for (int k : {ij, ji}) {
    terms_same[k] = same;
    terms_other[k] = other;
    law_same[k] = lsame;
    law_other[k] = c.adhesion;
    visc2[k] = 2.0 * c.viscosity;
    alpha_c[k] = c.alpha * c_mean;
  }
  // mirrored wall: the fluid particle's P/rho^2 acts for both (twice), the wall's not, and the
  // wall particle counts twice in the fluid's continuity sum (once in neither); a pair's pressure
  // and continuity terms carry the same weights, so the fluid's elastic energy stays the
  // potential of the pressure forces
  const bool mirror = wall_mirror && fluid_wall;
  side_weights[2 * ij] = mirror ? (ri == FLUID ? 2.0 : 0.0) : 1.0;
  side_weights[2 * ij + 1] = mirror ? (rj == FLUID ? 2.0 : 0.0) : 1.0;
  side_weights[2 * ji] = side_weights[2 * ij + 1];
  side_weights[2 * ji + 1] = side_weights[2 * ij];

  double cut = (same & SPH) ? KERNEL_SUPPORT * h : 0.0;
  if (lsame.active()) cut = MAX(cut, lsame.cutoff);
  if (c.adhesion.active()) cut = MAX(cut, c.adhesion.cutoff);
  return cut;
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::set_slab_thickness(double t)
{
  if (!(t > 0.0 && t <= MAX_THICKNESS_OVER_H * h))
    error->all(FLERR,
               "Pair plantcell/sph: slab thickness {} is outside the accepted range (0, {:.6g}] "
               "= (0, {:g} h]",
               t, MAX_THICKNESS_OVER_H * h, MAX_THICKNESS_OVER_H);
  current_thickness = t;
  if (domain->dimension == 2) inv_thickness = 1.0 / t;
}

/* ----------------------------------------------------------------------
   the type's equation of state as pair_coeff set it (also before init)
------------------------------------------------------------------------- */

double PairPlantCellSPH::density_at_turgor(int type, double p_gauge) const
{
  const TypeProps &t = types[type];
  return EOS(eos_kind, t.rho0, t.bulk_modulus, p_background, gamma).density_gauge(p_gauge);
}

/* ----------------------------------------------------------------------
   pressure and P/rho^2 of every local and ghost atom, once per step
------------------------------------------------------------------------- */

void PairPlantCellSPH::update_pressure()
{
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(atom_pressure);
    memory->destroy(p_over_rho2);
    memory->destroy(inv_rho);
    memory->create(atom_pressure, nmax, "plantcell/sph:pressure");
    memory->create(p_over_rho2, nmax, "plantcell/sph:p_over_rho2");
    memory->create(inv_rho, nmax, "plantcell/sph:inv_rho");
  }
  const double *rho = atom->rho;
  const double *const *v = atom->v;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nall; i++) {
    const int t = type[i];
    if (types[t].role == NO_ROLE) {
      atom_pressure[i] = p_over_rho2[i] = inv_rho[i] = 0.0;
      continue;
    }
    if (i < nlocal) {
      // checked by the owner of each atom; the comparisons are false for NaN, so NaN and a
      // non-positive density stop the run also with guard no (bounds 0 and infinity); a
      // density <= 0 at setup is the unset one
      if (rho[i] <= 0.0 && update->setupflag)
        PlantCellCompat::error_one(
            lmp, FLERR,
            fmt::format("Pair plantcell/sph: atom {} (type {}) has density {}: set the densities "
                        "(e.g. 'set group all sph/rho RHO0')",
                        atom->tag[i], t, rho[i]));
      if (!(rho[i] > rho_lo[t] && rho[i] <= rho_hi[t])) guard_failure(i, "density");
      const double vsq = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
      if (!(vsq <= guard_speed_sq)) guard_failure(i, "speed");
    }
    const double p = eos[t].pressure(rho[i]);
    atom_pressure[i] = p;
    inv_rho[i] = 1.0 / rho[i];
    p_over_rho2[i] = p * inv_rho[i] * inv_rho[i];
  }
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // fix sph sets vest = v in setup_pre_force, after the ghosts were sent: refresh them
  if (update->setupflag) PlantCellCompat::forward_comm(comm, this);
  update_pressure();
  const NeighList *l = external_list ? external_list : list;
  with_kernel(kernel, h, domain->dimension, [&](const auto &w) {
    dispatch(w, l);
  });
  if (guard) check_forces();
  if (eflag) tally_elastic_energy(l);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the blow-up guard's stop: step, atom, cell, the quantity and its bounds
------------------------------------------------------------------------- */

void PairPlantCellSPH::guard_failure(int i, const std::string &quantity) const
{
  const int t = atom->type[i];
  const double *vi = atom->v[i], *fi = atom->f[i];
  std::string value, bounds;
  if (quantity == "density") {
    value = fmt::format("{}", atom->rho[i]);
    bounds = fmt::format("[{}, {}] = guard_density {} {} x rho0 {}", rho_lo[t], rho_hi[t], guard_lo,
                         guard_hi, types[t].rho0);
  } else if (quantity == "speed") {
    value =
        fmt::format("{} (v = {} {} {})", std::sqrt(vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]),
                    vi[0], vi[1], vi[2]);
    bounds = fmt::format("[0, {:.6g}] = guard_speed", std::sqrt(guard_speed_sq));
  } else {
    value = fmt::format("({} {} {})", fi[0], fi[1], fi[2]);
    bounds = "finite";
  }
  PlantCellCompat::error_one(
      lmp, FLERR,
      fmt::format("Pair plantcell/sph: blow-up guard at step {}: atom {} (cell {}, type {}) has "
                  "{} {} outside {}; the run is unstable: reduce the timestep, check the "
                  "parameters against the printed time-step limits, or add damping "
                  "(pair_style plantcell/sph ... guard no disables the bounds; a NaN or "
                  "non-positive density and a NaN speed stop the run always)",
                  update->ntimestep, atom->tag[i], atom->molecule ? atom->molecule[i] : 0, t,
                  quantity, value, bounds));
}

// the pair forces of the local atoms must be finite (NaN/inf from any term); other styles'
// forces are caught a step later through the speed
void PairPlantCellSPH::check_forces() const
{
  const double *const *f = atom->f;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    if (!std::isfinite(f[i][0] + f[i][1] + f[i][2])) guard_failure(i, "force");
}

/* ---------------------------------------------------------------------- */

template <class K> void PairPlantCellSPH::dispatch(const BoundKernel<K> &w, const NeighList *l)
{
  if (any_artvisc) {
    if (any_law) {
      if (evflag)
        eval<K, true, true, true>(w, l);
      else
        eval<K, true, true, false>(w, l);
    } else {
      if (evflag)
        eval<K, true, false, true>(w, l);
      else
        eval<K, true, false, false>(w, l);
    }
  } else {
    if (any_law) {
      if (evflag)
        eval<K, false, true, true>(w, l);
      else
        eval<K, false, true, false>(w, l);
    } else {
      if (evflag)
        eval<K, false, false, true>(w, l);
      else
        eval<K, false, false, false>(w, l);
    }
  }
}

/* ----------------------------------------------------------------------
   the pair loop on a half list; with newton off, pairs with a ghost are computed on both ranks
   and each updates its own atom; with newton on, drho of ghosts is reverse-communicated by the
   sph atom style
------------------------------------------------------------------------- */

template <class K, bool ARTVISC, bool LAWS, bool EVFLAG>
void PairPlantCellSPH::eval(const BoundKernel<K> &w, const NeighList *l)
{
  const double *const *v = atom->vest;
  double *const *f = atom->f;
  const double *rho = atom->rho;
  double *drho = atom->drho;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const tagint *mol = atom->molecule;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double h_art = w.h, eta_sq = 0.01 * w.h * w.h;
  // the per-type tables and per-atom arrays as locals: the stores to f and drho cannot move them
  const PlantCell::ContactLaw *const law_same_p = law_same.data(), *const law_other_p = law_other.data();
  const double *const visc2_p = visc2.data(), *const alpha_c_p = alpha_c.data();
  const double *const side_weights_p = side_weights.data();
  const double *const p_over_rho2_p = p_over_rho2, *const inv_rho_p = inv_rho;
  const bool energy = EVFLAG && eflag_either;

  // per atom i: its data and the sums of its pairs
  struct Row {
    double vx, vy, vz, m, rho, inv_rho, p_over_rho2, inv_t;
    double fx, fy, fz, drho;
  };
  auto begin = [&](int i) {
    return Row{v[i][0], v[i][1], v[i][2], rmass ? rmass[i] : mass[type[i]], rho[i], inv_rho_p[i],
               p_over_rho2_p[i], sph_scale(mol ? mol[i] : 0), 0.0, 0.0, 0.0, 0.0};
  };
  auto pair = [&](Row &s, int i, const NeighborPair &p) {
    const int j = p.j;
    const double r = std::sqrt(p.rsq);
    double fpair = 0.0;    // central part: F_i += fpair * (x_i - x_j)
    double fvisc = 0.0;    // viscous part, along v_ij: F_i += fvisc * (v_i - v_j)
    double dvx = 0.0, dvy = 0.0, dvz = 0.0, evdwl = 0.0;
    bool acts = false;
    if ((p.terms & SPH) && p.rsq < w.cutoff_sq) {
      const double mj = rmass ? rmass[j] : mass[type[j]];
      const double gradw = w.dwdr_over_r(r);    // grad_i W = gradw * (x_i - x_j)
      dvx = s.vx - v[j][0];
      dvy = s.vy - v[j][1];
      dvz = s.vz - v[j][2];
      const double dvdotr = dvx * p.dx + dvy * p.dy + dvz * p.dz;
      const double mm = s.inv_t * s.m * mj * gradw;
      const double *pw = side_weights_p + 2 * p.index;
      double pterm = pw[0] * s.p_over_rho2 + pw[1] * p_over_rho2_p[j];
      if (ARTVISC && dvdotr < 0.0) {
        const double mu_ij = h_art * dvdotr / (p.rsq + eta_sq);
        pterm -= alpha_c_p[p.index] * mu_ij * 2.0 / (s.rho + rho[j]);
      }
      fpair = -mm * pterm;
      fvisc = mm * visc2_p[p.index] * s.inv_rho * inv_rho_p[j];
      const double ddrho = s.inv_t * dvdotr * gradw;
      s.drho += pw[0] * mj * ddrho;
      if (newton_pair || j < nlocal) drho[j] += pw[1] * s.m * ddrho;
      acts = true;
    }
    if (LAWS && (p.terms & LAW) && !p.special) {
      const ContactLaw &law = p.same ? law_same_p[p.index] : law_other_p[p.index];
      if (r < law.cutoff) {
        fpair += law.fpair(r);
        if (energy) evdwl = law.energy(r);
        acts = true;
      }
    }
    if (!acts) return;
    const double fx = fpair * p.dx + fvisc * dvx;
    const double fy = fpair * p.dy + fvisc * dvy;
    const double fz = fpair * p.dz + fvisc * dvz;
    s.fx += fx;
    s.fy += fy;
    s.fz += fz;
    if (newton_pair || j < nlocal) {
      f[j][0] -= fx;
      f[j][1] -= fy;
      f[j][2] -= fz;
    }
    if (EVFLAG) ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, p.dx, p.dy, p.dz);
  };
  auto end = [&](int i, const Row &s) {
    f[i][0] += s.fx;
    f[i][1] += s.fy;
    f[i][2] += s.fz;
    drho[i] += s.drho;
  };
  auto forces = make_visitor(begin, pair, end);
  for_each_pair(l, pair_rules(), PairAtoms{type, mol}, AtomPositions{atom->x}, forces);
}

/* ----------------------------------------------------------------------
   PlantCell::FluidModel::density_rate: the continuity sums of eval() alone, for an integrator
   that advances the density before the forces (fix plantcell/integrate); the kernel gradient is
   taken at the positions x - lag * vest, the same pairs (same cell, SPH term) as eval()
------------------------------------------------------------------------- */

void PairPlantCellSPH::density_rate(double *rate, double lag)
{
  const NeighList *l = external_list ? external_list : list;
  with_kernel(kernel, h, domain->dimension, [&](const auto &w) {
    continuity_sum(w, l, rate, lag);
  });
}

template <class K>
void PairPlantCellSPH::continuity_sum(const BoundKernel<K> &w, const NeighList *l, double *rate,
                                      double lag) const
{
  const double *const *x = atom->x;
  const double *const *v = atom->vest;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const tagint *mol = atom->molecule;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  for (int i = 0; i < nall; i++) rate[i] = 0.0;

  struct Row {
    double vx, vy, vz, m, inv_t, rate;
  };
  // the kernel gradient at the positions x - lag * vest
  auto drifted = [&](int k) {
    return Point3{x[k][0] - lag * v[k][0], x[k][1] - lag * v[k][1], x[k][2] - lag * v[k][2]};
  };
  auto begin = [&](int i) {
    return Row{v[i][0], v[i][1], v[i][2], rmass ? rmass[i] : mass[type[i]],
               sph_scale(mol ? mol[i] : 0), 0.0};
  };
  auto pair = [&](Row &s, int, const NeighborPair &p, const double *pw) {
    const int j = p.j;
    const double dvx = s.vx - v[j][0], dvy = s.vy - v[j][1], dvz = s.vz - v[j][2];
    const double ddrho =
        s.inv_t * (dvx * p.dx + dvy * p.dy + dvz * p.dz) * w.dwdr_over_r(std::sqrt(p.rsq));
    s.rate += pw[0] * (rmass ? rmass[j] : mass[type[j]]) * ddrho;
    if (newton_pair || j < nlocal) rate[j] += pw[1] * s.m * ddrho;
  };
  auto end = [&](int i, const Row &s) { rate[i] += s.rate; };
  auto sums = make_visitor(begin, pair, end);
  for_each_sph_pair(l, pair_rules(), PairAtoms{type, mol}, drifted, sums);
}

/* ---------------------------------------------------------------------- */

int PairPlantCellSPH::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                        int * /*pbc*/)
{
  const double *const *vest = atom->vest;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const double *v = vest[list[k]];
    buf[m++] = v[0];
    buf[m++] = v[1];
    buf[m++] = v[2];
  }
  return m;
}

void PairPlantCellSPH::unpack_forward_comm(int n, int first, double *buf)
{
  double **vest = atom->vest;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    vest[i][0] = buf[m++];
    vest[i][1] = buf[m++];
    vest[i][2] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   elastic energy of the compressed fluid, sum_i m_i e(rho_i) over local atoms: the potential
   energy of the SPH pressure forces
------------------------------------------------------------------------- */

void PairPlantCellSPH::tally_elastic_energy(const NeighList *l)
{
  const double *rho = atom->rho;
  const double *rmass = atom->rmass_flag ? atom->rmass : nullptr;
  const double *mass = atom->mass;
  const int *type = atom->type;
  for (int ii = 0; ii < l->inum; ii++) {
    const int i = l->ilist[ii];
    const int t = type[i];
    const double e = (rmass ? rmass[i] : mass[t]) * eos[t].specific_energy(rho[i]);
    if (eflag_global) eng_vdwl += e;
    if (eflag_atom) eatom[i] += e;
  }
}

void PairPlantCellSPH::set_gradient_factors(const std::vector<double> &per_molecule)
{
  gradient_factors = per_molecule;
}

/* ---------------------------------------------------------------------- */

void PairPlantCellSPH::setup()
{
  check_timestep();
}

/* ----------------------------------------------------------------------
   the stable time steps of the fluid, the contact laws and (through PlantCell::WallModel and
   BendingModel) the wall; print them when they or dt change, refuse a larger dt
------------------------------------------------------------------------- */

void PairPlantCellSPH::check_timestep()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  double local[3] = {0.0, 0.0, 0.0};    // max c^2, max v^2, -min inertial mass
  local[2] = -1e300;
  const InertialMass inertial_mass(lmp);
  for (int i = 0; i < nlocal; i++) {
    const int t = type[i];
    if (types[t].role == NO_ROLE) continue;
    local[0] = MAX(local[0], eos[t].sound_speed_sq(atom->rho[i]));
    const double *vi = atom->v[i];
    local[1] = MAX(local[1], vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
    local[2] = MAX(local[2], -inertial_mass(i));
  }
  double global[3];
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, world);
  const double c_max = std::sqrt(global[0]), v_max = std::sqrt(global[1]), m_min = -global[2];

  const int n = atom->ntypes;
  double alpha_max = 0.0, dt_viscous = NO_TIMESTEP_LIMIT, k_max = 0.0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      const int ij = pair_index(i, j);
      if (types[i].role == NO_ROLE || types[j].role == NO_ROLE) continue;
      if (terms_same[ij] & SPH) {
        alpha_max = MAX(alpha_max, coeffs[ij].alpha);
        dt_viscous =
            MIN(dt_viscous,
                viscous_timestep_limit(h, MIN(types[i].rho0, types[j].rho0), coeffs[ij].viscosity));
      }
      if (terms_same[ij] & LAW) k_max = MAX(k_max, law_same[ij].stiffness());
      if (terms_other[ij] & LAW) k_max = MAX(k_max, law_other[ij].stiffness());
    }
  // LAMMPS's fix sph needs a smaller acoustic step than the second-order fix plantcell/integrate
  bool fix_sph = false;
  for (int ifix = 0; ifix < modify->nfix; ifix++)
    if (strcmp(modify->fix[ifix]->style, "sph") == 0) fix_sph = true;
  const double courant = fix_sph ? COURANT_FIX_SPH : COURANT_SECOND_ORDER;
  const double dt_acoustic = acoustic_timestep_limit(h, c_max, alpha_max, v_max, courant);
  // two particles of the smallest mass on one contact spring: reduced mass m/2
  const double dt_contact = m_min > 0.0 ? spring_timestep_limit(k_max, 0.5 * m_min)
                                        : NO_TIMESTEP_LIMIT;

  double dt_wall = NO_TIMESTEP_LIMIT, dt_bend = NO_TIMESTEP_LIMIT;
  std::vector<Bond *> bonds;
  if (auto hybrid = dynamic_cast<BondHybrid *>(force->bond))
    bonds.assign(hybrid->styles, hybrid->styles + hybrid->nstyles);
  else if (force->bond)
    bonds.push_back(force->bond);
  for (Bond *b : bonds)
    if (auto wall = dynamic_cast<WallModel *>(b)) dt_wall = MIN(dt_wall, wall->timestep_limit());
  std::vector<Angle *> angles;
  if (auto hybrid = dynamic_cast<AngleHybrid *>(force->angle))
    angles.assign(hybrid->styles, hybrid->styles + hybrid->nstyles);
  else if (force->angle)
    angles.push_back(force->angle);
  for (Angle *a : angles)
    if (auto bend = dynamic_cast<BendingModel *>(a)) dt_bend = MIN(dt_bend, bend->timestep_limit());

  const double dt_min = MIN(MIN(MIN(dt_acoustic, dt_viscous), dt_contact), MIN(dt_wall, dt_bend));
  const double dt = update->dt;
  auto fmt_limit = [](double t) {
    return t == NO_TIMESTEP_LIMIT ? std::string("none") : fmt::format("{:.4g}", t);
  };
  const std::string limits = fmt::format(
      "acoustic {} h/(c_max (1 + 1.2 alpha) + v_max) = {} ({}; c_max = {:.4g}, v_max = {:.4g}), "
      "viscous 0.125 h^2 rho0/mu = {}, contact laws {}, wall springs {}, bending {}",
      courant, fmt_limit(dt_acoustic), fix_sph ? "fix sph" : "second-order integrator", c_max,
      v_max, fmt_limit(dt_viscous), fmt_limit(dt_contact), fmt_limit(dt_wall), fmt_limit(dt_bend));
  if (comm->me == 0 && dt != printed_dt)
    utils::logmesg(lmp, "Pair plantcell/sph time-step limits: {}; dt = {}\n", limits, dt);
  printed_dt = dt;
  if (dt > dt_min) {
    if (dt_check)
      error->all(FLERR,
                 "Pair plantcell/sph: time step {} exceeds the stable limit {:.4g} ({}); "
                 "reduce the timestep, or override with pair_style plantcell/sph ... dt_check no",
                 dt, dt_min, limits);
    else if (comm->me == 0)
      error->warning(FLERR,
                     "Pair plantcell/sph: time step {} exceeds the stable limit {:.4g} "
                     "(dt_check no)",
                     dt, dt_min);
  }
}

/* ----------------------------------------------------------------------
   settings, types and type-pair coefficients as one record (restart files)
------------------------------------------------------------------------- */

std::vector<double> PairPlantCellSPH::pack_parameters() const
{
  std::vector<double> buf = {(double) PARAMETER_FORMAT,
                             h,
                             (double) kernel,
                             thickness,
                             (double) eos_kind,
                             gamma,
                             p_background,
                             (double) dt_check,
                             (double) guard,
                             guard_lo,
                             guard_hi,
                             guard_speed,
                             (double) wall_mirror};
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    buf.push_back(types[i].role);
    buf.push_back(types[i].rho0);
    buf.push_back(types[i].bulk_modulus);
  }
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      const PairCoeffs &c = coeffs[pair_index(i, j)];
      buf.push_back(setflag[i][j]);
      buf.push_back(c.viscosity);
      buf.push_back(c.alpha);
      for (const ContactLaw *l : {&c.boundary, &c.contact, &c.adhesion})
        buf.insert(buf.end(), {l->depth, l->r0, l->cutoff, (double) l->p1, (double) l->p2});
    }
  return buf;
}

void PairPlantCellSPH::unpack_parameters(const std::vector<double> &buf)
{
  size_t k = 0;
  const int format = (int) buf[k++];
  if (format < 1 || format > PARAMETER_FORMAT)
    error->all(FLERR, "Pair plantcell/sph: restart record format {} is not 1 to {}", buf[0],
               PARAMETER_FORMAT);
  h = buf[k++];
  kernel = (KernelKind) (int) buf[k++];
  thickness = current_thickness = buf[k++];
  eos_kind = (EOSKind) (int) buf[k++];
  gamma = buf[k++];
  p_background = buf[k++];
  dt_check = (int) buf[k++];
  guard = 1;
  guard_lo = GUARD_LO;
  guard_hi = GUARD_HI;
  guard_speed = GUARD_SPEED_AUTO;
  if (format >= 2) {
    guard = (int) buf[k++];
    guard_lo = buf[k++];
    guard_hi = buf[k++];
    guard_speed = buf[k++];
  }
  wall_mirror = format >= 3 ? (int) buf[k++] : 0;
  if (!allocated) allocate();
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    types[i].role = (int) buf[k++];
    types[i].rho0 = buf[k++];
    types[i].bulk_modulus = buf[k++];
  }
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      PairCoeffs &c = coeffs[pair_index(i, j)];
      setflag[i][j] = (int) buf[k++];
      c.viscosity = buf[k++];
      c.alpha = buf[k++];
      for (ContactLaw *l : {&c.boundary, &c.contact, &c.adhesion}) {
        l->depth = buf[k++];
        l->r0 = buf[k++];
        l->cutoff = buf[k++];
        l->p1 = (int) buf[k++];
        l->p2 = (int) buf[k++];
      }
    }
}

void PairPlantCellSPH::write_restart(FILE *fp)
{
  const std::vector<double> buf = pack_parameters();
  const int n = (int) buf.size();
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(buf.data(), sizeof(double), n, fp);
}

void PairPlantCellSPH::read_restart(FILE *fp)
{
  int n = 0;
  if (comm->me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  std::vector<double> buf(n);
  if (comm->me == 0) utils::sfread(FLERR, buf.data(), sizeof(double), n, fp, nullptr, error);
  MPI_Bcast(buf.data(), n, MPI_DOUBLE, 0, world);
  unpack_parameters(buf);
}

/* ---------------------------------------------------------------------- */

double PairPlantCellSPH::memory_usage()
{
  return 3.0 * nmax * sizeof(double) + (double) coeffs.size() * sizeof(PairCoeffs);
}
