// The turgid single cell of examples/singlecell (96 wall + 656 fluid particles, units micro) and
// other scenes with the same physics as test decks; `neighbor_setup` chooses the neighbor mode.
#ifndef PLANTCELL_SINGLECELL_DECK_H
#define PLANTCELL_SINGLECELL_DECK_H

#include <string>

namespace PlantCellTest {

// any scene of plantcell/create with real cells ("single", "cluster", "tissue 4 2 ...") in a box of
// half-width `half_box` (um); `pair_extra` adds pair_style plantcell/sph settings. The pair style
// comes first: it owns the slab thickness and the type roles the scene is built with
inline std::string scene_deck(const std::string &scene, double half_box,
                              const std::string &neighbor_setup, const std::string &pair_extra = "")
{
  const std::string box = std::to_string(half_box);
  return std::string(R"(units micro
dimension 2
atom_style hybrid angle sph
boundary p p p
region box block -)") + box + " " + box + " -" + box + " " + box + R"( -0.5 0.5 units box
create_box 2 box bond/types 1 angle/types 1
pair_style plantcell/sph h 6.563 thickness 100.0 )" + pair_extra + R"(
pair_coeff * * file )" +
      PLANTCELL_SOURCE_DIR + R"(/potentials/apple.plantcell protoplasm wall
plantcell/create )" + scene + R"( density 1.00984
bond_style plantcell/wall
bond_coeff 1 modulus 1.85e5 6.0 rest geometry prestretch 1.01377
angle_style plantcell/bend
angle_coeff 1 modulus 1.85e5 6.0 rest geometry
special_bonds lj/coul 0.0 0.0 0.0
timestep 0.002
fix integrate all plantcell/integrate
fix plane all enforce2d
)" + neighbor_setup + "\n";
}

inline std::string singlecell_deck(const std::string &neighbor_setup,
                                   const std::string &pair_extra = "")
{
  return scene_deck("single", 120.0, neighbor_setup, pair_extra);
}

}    // namespace PlantCellTest

#endif
