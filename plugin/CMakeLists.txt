# USER-PLANTCELL as a LAMMPS plugin: plantcellplugin.so, which `plugin load` adds to an lmp that
# has the PLUGIN, SPH and MOLECULE packages (LAMMPS 8 Apr 2021 or newer, built as a shared
# library or with exported symbols), without rebuilding that LAMMPS:
#
#   cmake -S plugin -B build-plugin -D LAMMPS_ROOT=/path/to/lammps     # the host's source tree
#   cmake --build build-plugin                                         # -> build-plugin/plantcellplugin.so
#   lmp -in in.script       with   plugin load /path/to/build-plugin/plantcellplugin.so
#
# Without LAMMPS_ROOT, Debian's lammps source (29 Sep 2021, tools/fetch-lammps.sh) is used. The
# plugin must be compiled against the headers of the LAMMPS version it is loaded into, with the
# same LAMMPS_EXCEPTIONS setting (-D PLANTCELL_LAMMPS_EXCEPTIONS=off for a 2021-2022 host built
# without it; from 2023 on LAMMPS always has exceptions) and the default integer sizes (smallbig).
# The style registration is generated at configure time from the package's style macros
# (cmake/PlantCellPlugin.cmake).
cmake_minimum_required(VERSION 3.16)
project(plantcellplugin CXX)

get_filename_component(_repo ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
set(PLANTCELL_DIR ${_repo}/src/USER-PLANTCELL)
set(LAMMPS_ROOT "" CACHE PATH "source tree (holds src/) of the LAMMPS the plugin is loaded into")
option(PLANTCELL_LAMMPS_EXCEPTIONS "the host LAMMPS was built with LAMMPS_EXCEPTIONS" ON)
if(NOT LAMMPS_ROOT)
  execute_process(COMMAND ${_repo}/tools/fetch-lammps.sh OUTPUT_VARIABLE _tree
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "Could not fetch Debian's lammps source; give -D LAMMPS_ROOT=<tree>")
  endif()
  string(REGEX REPLACE ".*\n" "" _tree "${_tree}")
  set(LAMMPS_ROOT ${_tree} CACHE PATH "" FORCE)
endif()
if(NOT EXISTS ${LAMMPS_ROOT}/src/lammpsplugin.h)
  message(FATAL_ERROR "${LAMMPS_ROOT}/src/lammpsplugin.h not found: LAMMPS_ROOT must be a LAMMPS "
                      "source tree of 8 Apr 2021 or newer")
endif()

include(${_repo}/cmake/PlantCellPackage.cmake)
include(${_repo}/cmake/PlantCellPlugin.cmake)
plantcell_lammps_version(${LAMMPS_ROOT} _ver)
plantcell_plugin_registration(${PLANTCELL_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/plantcellplugin.cpp.in
                              ${CMAKE_CURRENT_BINARY_DIR}/plantcellplugin.cpp _styles)
string(REPLACE ";" ", " _list "${_styles}")
message(STATUS "USER-PLANTCELL plugin for LAMMPS ${_ver}: ${_list}")

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 NO_MODULE REQUIRED)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

file(GLOB _src CONFIGURE_DEPENDS ${PLANTCELL_DIR}/[^.]*.cpp)
add_library(plantcellplugin MODULE ${CMAKE_CURRENT_BINARY_DIR}/plantcellplugin.cpp ${_src})
set_target_properties(plantcellplugin PROPERTIES PREFIX "" CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(plantcellplugin PRIVATE ${PLANTCELL_DIR} ${LAMMPS_ROOT}/src)
target_compile_definitions(plantcellplugin PRIVATE PLANTCELL_LAMMPS_VERSION=${_ver} LAMMPS_SMALLBIG)
if(PLANTCELL_LAMMPS_EXCEPTIONS)
  target_compile_definitions(plantcellplugin PRIVATE LAMMPS_EXCEPTIONS)
endif()
# LAMMPS's own symbols come from the lmp/liblammps the plugin is loaded into
target_link_libraries(plantcellplugin PRIVATE MPI::MPI_CXX Eigen3::Eigen)
install(TARGETS plantcellplugin LIBRARY DESTINATION lib/lammps/plugins)
