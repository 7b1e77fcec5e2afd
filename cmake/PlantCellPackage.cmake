# Adds USER-PLANTCELL to an already configured LAMMPS `lammps` target.
# Used by the wrapper build (../CMakeLists.txt) and by plantcell_inject.cmake for a user's own
# LAMMPS checkout. Everything that depends on the LAMMPS version is derived here.

# numeric LAMMPS version YYYYMMDD from <root>/src/version.h (LAMMPS itself provides no macro)
function(plantcell_lammps_version lammps_root out_var)
  file(STRINGS ${lammps_root}/src/version.h _line REGEX "LAMMPS_VERSION \"")
  if(NOT _line MATCHES "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"")
    message(FATAL_ERROR "USER-PLANTCELL: cannot parse LAMMPS_VERSION in ${lammps_root}/src/version.h")
  endif()
  set(_day ${CMAKE_MATCH_1})
  set(_year ${CMAKE_MATCH_3})
  set(_months x Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _months ${CMAKE_MATCH_2} _m)
  if(_m LESS 1)
    message(FATAL_ERROR "USER-PLANTCELL: unknown month '${CMAKE_MATCH_2}' in LAMMPS_VERSION")
  endif()
  math(EXPR _num "${_year}*10000 + ${_m}*100 + ${_day}")
  set(${out_var} ${_num} PARENT_SCOPE)
endfunction()

# plantcell_add_to_lammps(<lammps_root> <style_headers_dir> <package_dir>)
function(plantcell_add_to_lammps lammps_root style_dir pc_dir)
  include(${lammps_root}/cmake/Modules/StyleHeaderUtils.cmake)
  plantcell_lammps_version(${lammps_root} _ver)
  if(_ver LESS 20210929)
    message(FATAL_ERROR "USER-PLANTCELL needs LAMMPS 29 Sep 2021 or newer (found ${_ver})")
  endif()
  message(STATUS "USER-PLANTCELL: LAMMPS version ${_ver} from ${lammps_root}")

  file(GLOB _src CONFIGURE_DEPENDS ${pc_dir}/[^.]*.cpp)
  file(GLOB _hdr CONFIGURE_DEPENDS ${pc_dir}/[^.]*.h)
  target_sources(lammps PRIVATE ${_src})
  # basename includes from style_*.h, DIRNAME/file.h includes from packages_*.h
  get_filename_component(_parent ${pc_dir} DIRECTORY)
  target_include_directories(lammps PRIVATE ${pc_dir} ${_parent})
  target_include_directories(lammps PUBLIC $<BUILD_INTERFACE:${pc_dir}>)
  target_compile_definitions(lammps PRIVATE PLANTCELL_LAMMPS_VERSION=${_ver})

  find_package(Eigen3 3.3 NO_MODULE QUIET)
  if(NOT TARGET Eigen3::Eigen)
    message(FATAL_ERROR "USER-PLANTCELL needs Eigen 3.3+: install the Debian package libeigen3-dev "
                        "(or set Eigen3_DIR)")
  endif()
  target_link_libraries(lammps PRIVATE Eigen3::Eigen)

  RegisterStyles(${pc_dir})
  RegisterPackages(${pc_dir})
  GenerateStyleHeaders(${style_dir})
  GeneratePackagesHeaders(${style_dir})

  # list the package under "Installed packages" (lmp -h, info, LAMMPS::is_installed_pkg)
  file(READ ${style_dir}/lmpinstalledpkgs.h _pkgs)
  if(NOT _pkgs MATCHES "\"USER-PLANTCELL\"")
    string(REPLACE "  NULL\n" "  \"USER-PLANTCELL\",\n  NULL\n" _pkgs "${_pkgs}")
    file(WRITE ${style_dir}/lmpinstalledpkgs.h.tmp "${_pkgs}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
                    ${style_dir}/lmpinstalledpkgs.h.tmp ${style_dir}/lmpinstalledpkgs.h)
  endif()
  set(PLANTCELL_LAMMPS_VERSION ${_ver} PARENT_SCOPE)
endfunction()
