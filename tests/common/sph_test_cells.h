// Small hand-built plant cells for the pair plantcell/sph tests (units micro): rings of wall
// particles (type 2, bonded ring, angles) around fluid particles (type 1) on a square lattice,
// one molecule ID per cell, written as a data file for atom_style hybrid angle sph. Densities and
// velocities are perturbed deterministically so that every SPH term is non-zero; atom IDs do not
// depend on the number of ranks.
#ifndef PLANTCELL_SPH_TEST_CELLS_H
#define PLANTCELL_SPH_TEST_CELLS_H

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace PlantCellTest {

struct TestCells {
  int ncells = 2;
  int nwall = 24;                 // wall particles per cell
  double radius = 10.0;           // um, ring radius
  double spacing = 2.5;           // um, fluid lattice spacing
  double gap = 1.2;               // um, closest wall-wall distance of neighboring cells
  double mass = 625.0;            // pg, rho0 d^2 T with d = 2.5 um, T = 100 um
  double rho_amplitude = 0.003;   // relative density perturbation
  double v_amplitude = 0.05;      // um/us velocity perturbation

  double centre_x(int c) const { return (c - 0.5 * (ncells - 1)) * (2.0 * radius + gap); }

  // write the data file; returns the number of atoms
  int write(const std::string &path) const
  {
    struct P {
      int type, mol;
      double x, y;
    };
    std::vector<P> atoms;
    std::vector<std::vector<int>> bonds, angles;
    const double pi = 3.14159265358979323846;
    for (int c = 0; c < ncells; c++) {
      const double cx = centre_x(c);
      const int first = (int) atoms.size() + 1;
      for (int k = 0; k < nwall; k++) {
        const double a = 2.0 * pi * k / nwall;
        atoms.push_back({2, c + 1, cx + radius * std::cos(a), radius * std::sin(a)});
      }
      for (int k = 0; k < nwall; k++) {
        bonds.push_back({first + k, first + (k + 1) % nwall});
        angles.push_back({first + (k + nwall - 1) % nwall, first + k, first + (k + 1) % nwall});
      }
      const int n = (int) std::ceil(radius / spacing);
      for (int a = -n; a <= n; a++)
        for (int b = -n; b <= n; b++) {
          const double x = (a + 0.5) * spacing, y = (b + 0.5) * spacing;
          if (std::hypot(x, y) < radius - spacing) atoms.push_back({1, c + 1, cx + x, y});
        }
    }
    const double xhi = ncells * (radius + 0.5 * gap) + 3.0 * radius, yhi = 3.0 * radius;
    std::ofstream out(path);
    out.precision(17);
    out << "plant cells for pair plantcell/sph tests\n\n"
        << atoms.size() << " atoms\n2 atom types\n" << bonds.size() << " bonds\n1 bond types\n"
        << angles.size() << " angles\n1 angle types\n\n"
        << -xhi << " " << xhi << " xlo xhi\n" << -yhi << " " << yhi << " ylo yhi\n-1 1 zlo zhi\n\n"
        << "Masses\n\n1 " << mass << "\n2 " << mass << "\n\nAtoms # hybrid\n\n";
    for (size_t i = 0; i < atoms.size(); i++) {
      const double rho = 1.0 + rho_amplitude * std::sin(0.7 * i + 0.3);
      out << i + 1 << " " << atoms[i].type << " " << atoms[i].x << " " << atoms[i].y << " 0 "
          << atoms[i].mol << " " << rho << " 0 1\n";
    }
    out << "\nVelocities\n\n";
    for (size_t i = 0; i < atoms.size(); i++)
      out << i + 1 << " " << v_amplitude * std::sin(1.3 * i) << " "
          << v_amplitude * std::cos(0.9 * i + 0.2) << " 0\n";
    out << "\nBonds\n\n";
    for (size_t k = 0; k < bonds.size(); k++)
      out << k + 1 << " 1 " << bonds[k][0] << " " << bonds[k][1] << "\n";
    out << "\nAngles\n\n";
    for (size_t k = 0; k < angles.size(); k++)
      out << k + 1 << " 1 " << angles[k][0] << " " << angles[k][1] << " " << angles[k][2] << "\n";
    return (int) atoms.size();
  }

  // wall bond rest length and rest angle of the ring as built
  double bond_length() const { return 2.0 * radius * std::sin(3.14159265358979323846 / nwall); }
  double rest_angle_deg() const { return 180.0 - 360.0 / nwall; }
};

// the deck that reads the cells and sets every term of the pair style
inline std::string test_cells_deck(const std::string &data, const TestCells &cells,
                                   const std::string &pair_extra = "", double viscosity = 1.0,
                                   double alpha = 0.1)
{
  const std::string mu = std::to_string(viscosity), art = std::to_string(alpha);
  return "units micro\ndimension 2\nboundary p p p\natom_style hybrid angle sph\n"
         "read_data " + data + "\n"
         "pair_style plantcell/sph h 3.0 thickness 100.0 " + pair_extra + "\n"
         "pair_coeff 1 1 fluid 1.0 1.9e4 viscosity " + mu + " artvisc " + art + "\n"
         "pair_coeff 2 2 wall 1.0 1.9e4 contact 2.0e3 2.0 4 2 adhesion 2.0e3 " +
         std::to_string(cells.gap) + " 2.5 4 2\n"
         "pair_coeff 1 2 viscosity " + mu + " artvisc " + art + " boundary 2.0e3 2.6 4 2\n"
         "bond_style harmonic\nbond_coeff 1 1.0e4 " + std::to_string(cells.bond_length()) + "\n"
         "angle_style harmonic\nangle_coeff 1 1.0e3 " + std::to_string(cells.rest_angle_deg()) + "\n"
         "neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\n"
         "timestep 0.002\nfix integrate all plantcell/integrate\nfix plane all enforce2d\n";
}

}    // namespace PlantCellTest

#endif
