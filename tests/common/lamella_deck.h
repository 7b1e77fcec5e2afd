// Scenes of real cells joined by the middle lamella: scene_deck with a second bond type for the
// links (plantcell/create ... lamella 2, bond_style plantcell/wall role lamella).
#ifndef PLANTCELL_LAMELLA_DECK_H
#define PLANTCELL_LAMELLA_DECK_H

#include "singlecell_deck.h"

#include <string>

namespace PlantCellTest {

// the lamella modulus of the drying examples (kPa); link width = the wall spacing (um)
constexpr double LAMELLA_MODULUS = 1.0e4, LAMELLA_WIDTH = 5.35;

// `scene` (cluster or tissue) with lamella links of bond type 2; `link_extra` adds bond_coeff
// keywords of the links (e.g. "break 0.2")
inline std::string lamella_deck(const std::string &scene, double half_box,
                                const std::string &neighbor_setup,
                                const std::string &link_extra = "",
                                const std::string &pair_extra = "")
{
  std::string deck = scene_deck(scene + " lamella 2", half_box, neighbor_setup, pair_extra);
  auto replace = [&](const std::string &from, const std::string &to) {
    deck.replace(deck.find(from), from.size(), to);
  };
  replace("bond/types 1", "bond/types 2");
  replace("angle_style",
          "bond_coeff 2 modulus " + std::to_string(LAMELLA_MODULUS) + " " +
              std::to_string(LAMELLA_WIDTH) + " rest geometry role lamella " + link_extra +
              "\nangle_style");
  return deck;
}

}    // namespace PlantCellTest

#endif
