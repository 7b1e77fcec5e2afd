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
  // the seed's single cell and unit cell (Hansani et al.): 96 + 656 and 252 + 1728 particles,
  // turgid equivalent diameter 163.5 um; a unit cell stands for this many cells
  static constexpr int SINGLE_WALL = 96, SINGLE_FLUID = 656, UNIT_WALL = 252, UNIT_FLUID = 1728;
  static constexpr double SINGLE_DIAMETER = 163.5;
  static constexpr int CELLS_PER_UNIT = 7;

  enum class SceneKind { SINGLE, CLUSTER, UNITCELL, TISSUE };

  // the command line: the scene and every keyword's value. A negative nwall, nfluid, spacing,
  // gap or pitch means "not given": the default follows from the cell template. parse_options
  // sets scene, unit_cells, center and angles (their defaults depend on the scene, the box and
  // the atom style).
  struct Options {
    SceneKind scene;
    int nx = 1, ny = 1;    // tissue Nx Ny; single and unitcell are a 1 x 1 packing
    int rings = 1;
    bool unit_cells;    // cells unit, or the unitcell scene
    bool periodic = false;
    PlantCell::CellShape shape = PlantCell::CellShape::CIRCLE;
    double diameter = SINGLE_DIAMETER;
    int nwall = -1, nfluid = -1;
    double spacing = -1.0, margin = 1.0, gap = -1.0, pitch = -1.0;
    bool center_given = false;
    PlantCell::Vec2 center;
    double jitter = 0.0;
    int jitter_seed = 0;
    // types and thickness: -1 = not given (pair_style plantcell/sph's, or 1, 2 and 100)
    int fluid_type = -1, wall_type = -1, bond_type = 1, angle_type = 1;
    bool angles;
    double density = -1.0, wall_density = -1.0, thickness = -1.0;
    double turgor = -1.0;        // density from the fluid model's equation of state at this turgor
    double resolution = 1.0;     // particle spacing over the seed's: counts / f (wall), / f^2 (fluid)
    int lamella_type = -1;          // bond type of the middle-lamella links, -1: no links
    double lamella_range = -1.0;    // longest link (distance), -1: gap + one wall spacing
  };

  // one cell of the scene, before jitter: wall ring and fluid positions about its centre
  struct CellTemplate {
    PlantCell::WallPolygon wall;
    std::vector<PlantCell::Vec2> wall_xy, fluid_xy;
    double fluid_spacing, fluid_inset;    // d; distance outermost fluid ring - wall line
    double fluid_mass, wall_mass;         // per particle
  };

  // the scene's cells: each one is the template scaled by its own jitter factor about its
  // centre. Cell c (0-based) has molecule ID molecule(c) and atom IDs first_tag(c) onwards: its
  // wall ring in ring order, then its fluid.
  struct Scene {
    CellTemplate cell;
    double gap, pitch;
    double max_radius;                        // circumradius of the largest cell (jitter)
    std::vector<PlantCell::Vec2> centres;     // box coordinates, before wrapping
    std::vector<double> scale;                // jitter factor of each cell
    tagint tag_offset = 0, mol_offset = 0;    // the largest IDs already in the box

    int ncells() const { return (int) centres.size(); }
    int nwall() const { return cell.wall.nwall; }
    int nfluid() const { return (int) cell.fluid_xy.size(); }
    int natoms_cell() const { return nwall() + nfluid(); }
    bigint natoms() const { return (bigint) ncells() * natoms_cell(); }
    // a ring of n wall particles has n bonds and n angles
    bigint nring_bonds() const { return (bigint) ncells() * nwall(); }
    tagint first_tag(int c) const { return tag_offset + (tagint) c * natoms_cell() + 1; }
    tagint molecule(int c) const { return mol_offset + c + 1; }
    // where template point r of cell c lies in the box (before wrapping)
    PlantCell::Vec2 position(int c, const PlantCell::Vec2 &r) const
    {
      return {centres[c].x + scale[c] * r.x, centres[c].y + scale[c] * r.y};
    }
  };

  // the middle-lamella links of this rank's cells: for local cell c (c - block first), each link
  // as (wall index in the cell, partner atom ID), stored on this cell's atom
  struct Lamella {
    std::vector<std::vector<std::pair<int, tagint>>> links;
    int per_atom = 0;     // most links stored on one atom (all ranks)
    bigint total = 0;     // links of the scene
    double range = 0.0;
  };

  void check_box_and_atom_style();
  Options parse_options(int narg, char **arg);
  void parse_keywords(Options &, int iarg, int narg, char **arg);
  void apply_fluid_model(Options &);
  void check_options(const Options &);

  CellTemplate cell_template(const Options &);
  CellTemplate make_template(PlantCell::CellShape, int nwall, double diameter, int nfluid,
                             double spacing, double inset0, double inset_per_spacing);
  Scene layout_scene(const Options &);
  static std::vector<PlantCell::Vec2> cell_centres(const Options &, double pitch);
  void place_periodic_tissue(const Options &, Scene &);
  void place_centred(const Options &, Scene &);

  // the cells this rank builds: [first, end)
  std::pair<int, int> cell_block(const Scene &) const;
  Lamella find_lamella(const Options &, const Scene &);
  int ring_bonds_per_atom() const;
  int ring_angles_per_atom(const Options &) const;
  void reserve_topology(const Options &, int lamella_per_atom);
  void assign_ids(Scene &);

  void create_cells(const Options &, const Scene &, const Lamella &);
  void add_ring_topology(const Options &, int i, tagint first, int k, int nwall);
  void register_atoms(const Options &, const Scene &, const Lamella &, int nlocal_previous);
  void set_type_masses(const Options &, const CellTemplate &);
  void print_summary(const Options &, const Scene &, const Lamella &, double seconds);
};

}    // namespace LAMMPS_NS

#endif
#endif
