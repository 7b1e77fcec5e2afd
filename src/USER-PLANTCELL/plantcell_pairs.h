/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   The pairs of pair_style plantcell/sph and the one loop that visits them.

   Every pair (i, j) of a half neighbor list is classified by its type pair and by whether i and
   j belong to the same cell (molecule ID; all atoms are one cell without IDs):
     same cell:        SPH (fluid-fluid, fluid-wall) and/or a contact LAW (boundary, contact)
     different cells:  a contact LAW (adhesion) only; the fluid of one cell never sees another
   An SPH pair carries the side weights (w_i, w_j) of its pressure and continuity terms. LAW
   terms act only between atoms that are not special (bonded) neighbors. for_each_pair() and
   for_each_sph_pair() are the only places that apply these rules: the force loop, the
   continuity pass and the diagnostics of the drying fix all visit their pairs through them.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_PAIRS_H
#define LMP_PLANTCELL_PAIRS_H

#include "lmptype.h"
#include "neigh_list.h"
#include "plantcell_wall_contact.h"

namespace PlantCell {

// the terms of a type pair (bits), separately for the same cell and for different cells
enum Term : unsigned char { SPH = 1, LAW = 2 };

// the type-pair tables of the pair style, indexed type_i * row + type_j (types 1..ntypes)
struct PairRules {
  int row = 0;                                   // ntypes + 1
  const unsigned char *same = nullptr;           // Term bits, same cell
  const unsigned char *other = nullptr;          // Term bits, different cells
  const double *side_weights = nullptr;          // (w_i, w_j), two per type pair
  const ContactLaw *law_same = nullptr, *law_other = nullptr;
  const double *const *cutsq = nullptr;          // squared pair cutoff per type pair
  double sph_cutoff_sq = 0.0;                    // (2h)^2: the kernel support

  int index(int itype, int jtype) const { return itype * row + jtype; }
};

// one neighbor j of atom i within its type pair's cutoff
struct NeighborPair {
  int j;
  int index;                 // PairRules::index(type_i, type_j)
  double dx, dy, dz, rsq;    // x_i - x_j
  bool same;                 // same cell
  bool special;              // a special (bonded) neighbor: no LAW term
  unsigned char terms;       // Term bits of the pair (non-zero)
};

struct Point3 {
  double x, y, z;
};

// the atom data the classification needs
struct PairAtoms {
  const int *type;
  const LAMMPS_NS::tagint *molecule;    // nullptr: one cell
};

/* ----------------------------------------------------------------------
   visit every pair of the half list `list` within its type pair's cutoff that has a term:
     auto s = visitor.begin(i);        per-i state (accumulators)
     visitor.pair(s, i, p);            p: NeighborPair
     visitor.end(i, s);
   at the positions pos(k) (atom->x, or shifted ones), a Point3
------------------------------------------------------------------------- */

template <class Pos, class Visitor>
inline void for_each_pair(const LAMMPS_NS::NeighList *list, const PairRules &rules,
                          const PairAtoms &atoms, const Pos &pos, Visitor &visitor)
{
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int *const *firstneigh = list->firstneigh;
  const int *type = atoms.type;
  const LAMMPS_NS::tagint *mol = atoms.molecule;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    auto state = visitor.begin(i);
    const Point3 xi = pos(i);
    const int itype = type[i];
    const LAMMPS_NS::tagint moli = mol ? mol[i] : 0;
    const unsigned char *same_row = rules.same + itype * rules.row;
    const unsigned char *other_row = rules.other + itype * rules.row;
    const double *cutsq_row = rules.cutsq[itype];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      NeighborPair p;
      const int jraw = jlist[jj];
      p.j = jraw & NEIGHMASK;
      const Point3 xj = pos(p.j);
      p.dx = xi.x - xj.x;
      p.dy = xi.y - xj.y;
      p.dz = xi.z - xj.z;
      p.rsq = p.dx * p.dx + p.dy * p.dy + p.dz * p.dz;
      const int jtype = type[p.j];
      if (p.rsq >= cutsq_row[jtype]) continue;
      p.same = !mol || mol[p.j] == moli;
      p.terms = p.same ? same_row[jtype] : other_row[jtype];
      if (!p.terms) continue;
      p.special = (jraw >> SBBITS) & 3;
      p.index = itype * rules.row + jtype;
      visitor.pair(state, i, p);
    }
    visitor.end(i, state);
  }
}

/* ----------------------------------------------------------------------
   the SPH pairs alone: same cell, SPH term, within the kernel support; pair(s, i, p, w) gets
   the side weights w[0] (i's side) and w[1] (j's side)
------------------------------------------------------------------------- */

template <class Visitor> struct SphPairFilter {
  const PairRules &rules;
  Visitor &visitor;
  auto begin(int i) { return visitor.begin(i); }
  template <class State> void pair(State &s, int i, const NeighborPair &p)
  {
    if (!p.same || !(p.terms & SPH) || p.rsq >= rules.sph_cutoff_sq) return;
    visitor.pair(s, i, p, rules.side_weights + 2 * p.index);
  }
  template <class State> void end(int i, State &s) { visitor.end(i, s); }
};

template <class Pos, class Visitor>
inline void for_each_sph_pair(const LAMMPS_NS::NeighList *list, const PairRules &rules,
                              const PairAtoms &atoms, const Pos &pos, Visitor &visitor)
{
  SphPairFilter<Visitor> filter{rules, visitor};
  for_each_pair(list, rules, atoms, pos, filter);
}

// a visitor from three lambdas: begin(i) -> state, pair(state, i, pair...), end(i, state)
template <class Begin, class Pair, class End> struct LambdaVisitor {
  Begin begin_fn;
  Pair pair_fn;
  End end_fn;
  auto begin(int i) { return begin_fn(i); }
  template <class State, class... Args> void pair(State &s, int i, const Args &...args)
  {
    pair_fn(s, i, args...);
  }
  template <class State> void end(int i, State &s) { end_fn(i, s); }
};
template <class Begin, class Pair, class End>
inline LambdaVisitor<Begin, Pair, End> make_visitor(Begin begin, Pair pair, End end)
{
  return {begin, pair, end};
}

// positions for the classification: the atoms' own
struct AtomPositions {
  const double *const *x;
  Point3 operator()(int k) const { return {x[k][0], x[k][1], x[k][2]}; }
};

}    // namespace PlantCell

#endif
