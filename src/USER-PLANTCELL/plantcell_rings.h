/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   The wall rings of the cells, the one place that knows them. A cell (molecule ID >= 1) is
   enclosed by a ring of wall atoms with consecutive atom IDs in ring order, each bonded to the
   next and the last to the first (plantcell/create numbers them so). Other bonds of a wall atom
   (to atoms of other cells, to fluid atoms) do not belong to its ring. The topology is built
   from the 1-2 special lists and validated: every wall atom must have exactly two 1-2 partners
   among the wall atoms of its cell, and they must be its ring neighbors in ID order (the ends of
   the ID range close the ring); otherwise the run stops with an error naming the cell.
   It is rebuilt after every re-neighboring (local indices change then: neighbor->ncalls counts
   the builds of a run), after invalidate() (call it from init(): every run's setup
   re-neighbors and restarts that count) and whenever it is used outside a run.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_RINGS_H
#define LMP_PLANTCELL_RINGS_H

#include "lmptype.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace PlantCell {

class RingTopology {
 public:
  // a local wall atom and its ring neighbors (local or ghost indices, closest images)
  struct Link {
    int atom, prev, next;
  };

  // the wall rings of the local atoms whose type has is_wall[type] != 0; `command` names the
  // user of the topology in error messages. Rebuilds if the atoms were re-neighbored since the
  // last call or no run is in progress (collective)
  void update(LAMMPS_NS::LAMMPS *lmp, const std::vector<int> &is_wall, const std::string &command);
  void invalidate() { built_for = -1; }

  const std::vector<Link> &links() const { return ring_links; }
  // the largest molecule ID of any atom (all ranks)
  LAMMPS_NS::tagint max_molecule() const { return largest_molecule; }
  // wall atoms of the ring of cell m (0: no ring)
  int ring_size(LAMMPS_NS::tagint m) const { return m >= 0 && m < (LAMMPS_NS::tagint) count.size() ? count[m] : 0; }
  // ring neighbors of wall atom `tag` of cell m by ID
  LAMMPS_NS::tagint prev_id(LAMMPS_NS::tagint tag, LAMMPS_NS::tagint m) const
  {
    return tag > first[m] ? tag - 1 : last[m];
  }
  LAMMPS_NS::tagint next_id(LAMMPS_NS::tagint tag, LAMMPS_NS::tagint m) const
  {
    return tag < last[m] ? tag + 1 : first[m];
  }

 private:
  LAMMPS_NS::bigint built_for = -1;    // neighbor->ncalls of the last build
  LAMMPS_NS::tagint largest_molecule = 0;
  std::vector<LAMMPS_NS::tagint> first, last;    // per molecule ID: ID range of its ring
  std::vector<int> count;                        // per molecule ID: wall atoms
  std::vector<Link> ring_links;

  void build(LAMMPS_NS::LAMMPS *lmp, const std::vector<int> &is_wall, const std::string &command);
};

}    // namespace PlantCell

#endif
