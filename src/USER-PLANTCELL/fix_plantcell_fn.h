/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/fn,FixPlantCellFN);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_FN_H
#define LMP_FIX_PLANTCELL_FN_H

#include "fix.h"
#include "plantcell_cellgrid.h"
#include "plantcell_model.h"

#include <vector>

namespace LAMMPS_NS {

class FixPlantCellFN : public Fix, public PlantCell::NeighborProvider {
 public:
  FixPlantCellFN(class LAMMPS *, int, char **);
  ~FixPlantCellFN() override;
  int setmask() override;
  void init() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void min_post_neighbor() override { post_neighbor(); }
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  NeighList *neighbor_list() override { return active; }
  // rebuild run: the neighborhoods are found again at every drying stage too. auto rebuilds by
  // the displacement bound alone (exact; a stage's mass change moves no atom), never never.
  void stage_started() override
  {
    if (policy == RUN) rebuild_requested = 1;
  }

 private:
  enum Policy { NEVER, RUN, AUTO };
  Policy policy;
  double radius_factor;    // stored radius in units of the pair cutoff (kernel support)
  double radius;           // stored neighborhood radius (distance units)
  double support;          // pair cutoff = kernel support 2h
  double active_cutoff;    // support + neighbor skin: the list handed to the pair
  int check_every;         // steps between checks for missed pairs (0 = setup and end of run)
  int built;               // 1 once the partners exist (also after read_restart)
  int rebuild_requested;

  // per-atom state (migrates, restarts): partner IDs and the position at the last build
  int maxpartner;
  int *npartner;
  tagint **partner;
  double **x_build;

  NeighList *active;
  std::vector<int> active_neighbors;
  PlantCell::CellGrid grid;
  std::vector<const double *> grid_points;

  bigint partner_builds, active_builds, missed_pairs;
  int stats_max, stats_min, stats_none;
  double stats_average;

  bool rebuild_due();
  void build_partners();
  void build_active();
  void check_missed(bool warn);
  double max_displacement();
  void bin_owned_and_ghosts(double cut);
  int special_code(int i, tagint jtag) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
