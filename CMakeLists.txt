# USER-PLANTCELL wrapper build: LAMMPS (SPH, MOLECULE, MPI, OpenMP) + this package -> lmp
#
#   cmake -S . -B build                    # fetches Debian's LAMMPS source (cached) if none is given
#   cmake -S . -B build -D LAMMPS_ROOT=/path/to/lammps   # a user's own LAMMPS tree (2021 .. current)
#   cmake --build build -j2 && ctest --test-dir build
cmake_minimum_required(VERSION 3.16)
project(plantcell CXX C)

set(LAMMPS_ROOT "" CACHE PATH "LAMMPS source tree (holds cmake/ and src/); empty: Debian's lammps source package")
option(PLANTCELL_TESTS "Build the USER-PLANTCELL test suite" ON)

if(NOT LAMMPS_ROOT)
  execute_process(COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/fetch-lammps.sh
                  OUTPUT_VARIABLE _tree OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "Could not fetch Debian's lammps source package (tools/fetch-lammps.sh). "
                        "Give a LAMMPS tree with -D LAMMPS_ROOT=<path>.")
  endif()
  string(REGEX REPLACE ".*\n" "" _tree "${_tree}")
  set(LAMMPS_ROOT ${_tree} CACHE PATH "LAMMPS source tree" FORCE)
endif()
if(NOT EXISTS ${LAMMPS_ROOT}/cmake/CMakeLists.txt OR NOT EXISTS ${LAMMPS_ROOT}/src/version.h)
  message(FATAL_ERROR "LAMMPS_ROOT=${LAMMPS_ROOT} is not a LAMMPS source tree (no cmake/ or src/version.h)")
endif()

find_package(MPI QUIET COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "No MPI found: install the Debian packages libopenmpi-dev and openmpi-bin")
endif()

# exactly what the package needs from LAMMPS; LAMMPS's option() calls keep these cache values
set(PKG_SPH ON CACHE BOOL "" FORCE)
set(PKG_MOLECULE ON CACHE BOOL "" FORCE)
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_OMP ON CACHE BOOL "")
set(BUILD_SHARED_LIBS ON CACHE BOOL "shared liblammps: fast relinks of lmp and the tests")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "errors as C++ exceptions (the tests catch them)" FORCE)
set(LAMMPS_MACHINE "" CACHE STRING "")
set(WITH_JPEG OFF CACHE BOOL "")
set(WITH_PNG OFF CACHE BOOL "")
set(WITH_FFMPEG OFF CACHE BOOL "")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# current LAMMPS needs C++17 and honours a preset standard; 29 Sep 2021 forces C++11 (set below)
set(CMAKE_CXX_STANDARD 17)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_subdirectory(${LAMMPS_ROOT}/cmake ${CMAKE_BINARY_DIR}/lammps)
set_property(TARGET lammps lmp PROPERTY CXX_STANDARD 17)

include(cmake/PlantCellPackage.cmake)
get_directory_property(LAMMPS_STYLE_HEADERS_DIR DIRECTORY ${LAMMPS_ROOT}/cmake DEFINITION LAMMPS_STYLE_HEADERS_DIR)
plantcell_add_to_lammps(${LAMMPS_ROOT} ${LAMMPS_STYLE_HEADERS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src/USER-PLANTCELL)

# lmp where users expect it
set(PLANTCELL_LMP $<TARGET_FILE:lmp>)
add_custom_target(plantcell ALL DEPENDS lmp)

if(PLANTCELL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
