/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS: plant tissue drying with SPH + DEM.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(plantcell/create,PlantCellCreate);
// clang-format on
#else

#ifndef LMP_COMMAND_PLANTCELL_CREATE_H
#define LMP_COMMAND_PLANTCELL_CREATE_H

#include "command.h"
#include "plantcell_scene.h"

#include <vector>

namespace LAMMPS_NS {

class PlantCellCreate : public Command {
 public:
  PlantCellCreate(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  // one cell of the scene, before jitter: wall ring and fluid positions about its centre
  struct CellTemplate {
    PlantCell::WallPolygon wall;
    std::vector<PlantCell::Vec2> wall_xy, fluid_xy;
    double fluid_spacing, fluid_inset;    // d; distance outermost fluid ring - wall line
    double fluid_mass, wall_mass;         // per particle
  };
  CellTemplate make_template(PlantCell::CellShape, int nwall, double diameter, int nfluid,
                             double spacing, double inset0, double inset_per_spacing);
};

}    // namespace LAMMPS_NS

#endif
#endif
