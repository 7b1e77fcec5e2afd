// The turgid single cell (singlecell_deck.h) under fix viscous with a compute plantcell/cell and
// the fluid group, ready for a fix plantcell/drying `fix_line`.
#ifndef PLANTCELL_DRYING_DECK_H
#define PLANTCELL_DRYING_DECK_H

#include "singlecell_deck.h"

#include <string>

namespace PlantCellTest {

inline std::string drying_setup()
{
  return "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\n"
         "fix damp all viscous 30000.0\n"
         "compute cell all plantcell/cell fluid_type 1 wall_type 2\n";
}

inline std::string drying_deck(const std::string &fix_line, const std::string &pair_extra = "")
{
  return singlecell_deck(drying_setup(), pair_extra) + "group fluid type 1\n" + fix_line + "\n";
}

// three cells in a row (tissue 3 1, molecule IDs 1-3, 752 atoms each) with per-atom masses
// (fix property/atom rmass) and the atom-style variable `rate` = 0.8, 1.0, 1.2 by cell, ready for
// a fix plantcell/drying `fix_line`
inline std::string rates_deck(const std::string &fix_line)
{
  std::string deck = scene_deck("tissue 3 1", 300.0, drying_setup());
  deck.replace(deck.find("plantcell/create"), 0, "fix rm all property/atom rmass ghost yes\n");
  return deck + "group fluid type 1\nvariable rate atom 0.8+0.2*(mol-1)\n" + fix_line + "\n";
}

// a schedule whose stages all end at the step cap (tolerances that cannot be met), so that runs
// on other processor counts or from a restart stop at the same steps
inline std::string capped_fix(const std::string &extra = "")
{
  return "fix dry fluid plantcell/drying cell cell schedule 1.0 0.8 0.5 0.2 every 50 ramp 2 "
         "max_steps 400 ke_tol 1e-300 area_tol 1e-300 " + extra;
}

}    // namespace PlantCellTest

#endif
