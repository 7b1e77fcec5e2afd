/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   Every difference between LAMMPS versions lives here.
   Keyed on PLANTCELL_LAMMPS_VERSION (YYYYMMDD), which the build derives from the tree's
   src/version.h (LAMMPS itself has no numeric version macro). Cut-offs:
     20220324  neighbor->add_request(), comm->forward_comm(this)/reverse_comm(this)
     20250612  domain->minimum_image(FLERR, ...)
   and one overload chosen by what the headers declare: Neighbor::build_one's preflag argument.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_COMPAT_H
#define LMP_PLANTCELL_COMPAT_H

#ifndef PLANTCELL_LAMMPS_VERSION
#error "PLANTCELL_LAMMPS_VERSION (YYYYMMDD) must be defined by the build system"
#endif

#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "fix.h"
#include "pair.h"

#include <cstdio>
#include <string>
#include <type_traits>

#define PLANTCELL_HAVE_ADD_REQUEST (PLANTCELL_LAMMPS_VERSION >= 20220324)
#define PLANTCELL_MINIMUM_IMAGE_FLERR (PLANTCELL_LAMMPS_VERSION >= 20250612)

namespace PlantCellCompat {

#if !PLANTCELL_HAVE_ADD_REQUEST
inline void forward_comm_2021(LAMMPS_NS::Comm *c, LAMMPS_NS::Pair *p) { c->forward_comm_pair(p); }
inline void forward_comm_2021(LAMMPS_NS::Comm *c, LAMMPS_NS::Fix *f) { c->forward_comm_fix(f); }
inline void forward_comm_2021(LAMMPS_NS::Comm *c, LAMMPS_NS::Compute *p) { c->forward_comm_compute(p); }
inline void reverse_comm_2021(LAMMPS_NS::Comm *c, LAMMPS_NS::Pair *p) { c->reverse_comm_pair(p); }
inline void reverse_comm_2021(LAMMPS_NS::Comm *c, LAMMPS_NS::Fix *f) { c->reverse_comm_fix(f); }
inline void reverse_comm_2021(LAMMPS_NS::Comm *c, LAMMPS_NS::Compute *p) { c->reverse_comm_compute(p); }
#endif

// forward/reverse communication of a style's own per-atom buffers
template <class Style> inline void forward_comm(LAMMPS_NS::Comm *comm, Style *style)
{
#if PLANTCELL_HAVE_ADD_REQUEST
  comm->forward_comm(style);
#else
  forward_comm_2021(comm, style);
#endif
}
template <class Style> inline void reverse_comm(LAMMPS_NS::Comm *comm, Style *style)
{
#if PLANTCELL_HAVE_ADD_REQUEST
  comm->reverse_comm(style);
#else
  reverse_comm_2021(comm, style);
#endif
}

// kinds of neighbor list the package asks for
enum class ListKind { HALF, FULL, FULL_OCCASIONAL };

// instance: the caller's instance_me (used by the 2021 API only)
template <class Style>
inline void request_list(LAMMPS_NS::Neighbor *neighbor, Style *style, int instance, ListKind kind,
                         double cutoff = -1.0)
{
#if PLANTCELL_HAVE_ADD_REQUEST
  (void) instance;
  int flags = LAMMPS_NS::NeighConst::REQ_DEFAULT;
  if (kind != ListKind::HALF) flags |= LAMMPS_NS::NeighConst::REQ_FULL;
  if (kind == ListKind::FULL_OCCASIONAL) flags |= LAMMPS_NS::NeighConst::REQ_OCCASIONAL;
  auto req = neighbor->add_request(style, flags);
  if (cutoff > 0.0) req->set_cutoff(cutoff);
#else
  int irq = neighbor->request(style, instance);
  auto req = neighbor->requests[irq];
  if (!std::is_same<Style, LAMMPS_NS::Pair>::value && !std::is_base_of<LAMMPS_NS::Pair, Style>::value) {
    req->pair = 0;
    if (std::is_base_of<LAMMPS_NS::Fix, Style>::value) req->fix = 1;
    if (std::is_base_of<LAMMPS_NS::Compute, Style>::value) req->compute = 1;
  }
  if (kind != ListKind::HALF) {
    req->half = 0;
    req->full = 1;
  }
  if (kind == ListKind::FULL_OCCASIONAL) req->occasional = 1;
  if (cutoff > 0.0) {
    req->cut = 1;
    req->cutoff = cutoff;
  }
#endif
}

// build an occasional neighbor list, or keep it when it is current. In LAMMPS 29 Sep 2021,
// Neighbor::build_one(list) keeps a list built at or after the last reneighboring step; but a run
// that starts on the step the list was last built (a new run after one that ended there)
// re-neighbors at that same step, migrating and sorting atoms, and the kept list then indexes
// atoms that have moved or left (seen as writes past nlocal on 2 ranks with runs ending
// mid-stage). There, preflag 1 (as fix bond/create uses it) rebuilds a list built on the
// reneighboring step itself, at the cost of at most one extra build on such a step. Later
// releases reset every occasional list at each re-neighboring and dropped the preflag argument:
// the overloads below pick the call the headers offer (no version cut-off is known for it).
template <class N>
inline auto build_one_current(N *neighbor, LAMMPS_NS::NeighList *list, int)
    -> decltype(neighbor->build_one(list, 1), void())
{
  neighbor->build_one(list, 1);
}
template <class N> inline void build_one_current(N *neighbor, LAMMPS_NS::NeighList *list, long)
{
  neighbor->build_one(list);
}
inline void build_occasional(LAMMPS_NS::Neighbor *neighbor, LAMMPS_NS::NeighList *list)
{
  build_one_current(neighbor, list, 0);
}

// minimum-image convention on a displacement
inline void minimum_image(LAMMPS_NS::Domain *domain, double &dx, double &dy, double &dz)
{
#if PLANTCELL_MINIMUM_IMAGE_FLERR
  domain->minimum_image(FLERR, dx, dy, dz);
#else
  domain->minimum_image(dx, dy, dz);
#endif
}

// error->one with the message visible: LAMMPS 29 Sep 2021 built with exceptions (as the package
// builds it) writes the message to the buffered screen and log and throws, and lmp's main() then
// calls MPI_Abort without flushing them, so a piped or redirected run loses the message. Flushing
// on the way out is harmless in every version.
[[noreturn]] inline void error_one(LAMMPS_NS::LAMMPS *lmp, const std::string &file, int line,
                                   const std::string &message)
{
  try {
    lmp->error->one(file, line, message);
  } catch (...) {
    if (lmp->screen) fflush(lmp->screen);
    if (lmp->logfile) fflush(lmp->logfile);
    throw;
  }
#if defined(__GNUC__)
  __builtin_unreachable();
#endif
}

}    // namespace PlantCellCompat

#endif
