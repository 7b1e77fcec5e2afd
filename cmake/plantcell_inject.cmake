# Build USER-PLANTCELL into a user's own LAMMPS checkout with LAMMPS's own CMake, unpatched:
#
#   cmake -S <lammps>/cmake -B build -D PKG_SPH=on -D PKG_MOLECULE=on \
#         -D CMAKE_PROJECT_lammps_INCLUDE=<this repo>/cmake/plantcell_inject.cmake
#   cmake --build build -j
#
# The file is included right after project(lammps); the package is added at the end of LAMMPS's
# configuration (deferred call, CMake >= 3.19), when the lammps target and the style headers exist.
cmake_minimum_required(VERSION 3.19)
get_filename_component(_plantcell_repo ${CMAKE_CURRENT_LIST_DIR} DIRECTORY)
set(PLANTCELL_REPO ${_plantcell_repo} CACHE INTERNAL "")
include(${CMAKE_CURRENT_LIST_DIR}/PlantCellPackage.cmake)
function(_plantcell_inject)
  if(NOT PKG_SPH OR NOT PKG_MOLECULE)
    message(FATAL_ERROR "USER-PLANTCELL needs -D PKG_SPH=on -D PKG_MOLECULE=on")
  endif()
  plantcell_add_to_lammps(${LAMMPS_DIR} ${LAMMPS_STYLE_HEADERS_DIR} ${PLANTCELL_REPO}/src/USER-PLANTCELL)
endfunction()
cmake_language(DEFER CALL _plantcell_inject)
