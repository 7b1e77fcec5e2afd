# The registration of USER-PLANTCELL's styles as a LAMMPS plugin, generated at configure time from
# the style macros of the package's headers (PairStyle(name,Class), BondStyle, AngleStyle,
# DihedralStyle, ImproperStyle, ComputeStyle, FixStyle, RegionStyle, CommandStyle): a style added
# to src/USER-PLANTCELL later needs no edit here. Used by plugin/CMakeLists.txt only; the built-in
# package build never compiles it.

# plantcell_plugin_registration(<package_dir> <template> <output.cpp> <styles_var>)
# writes <output.cpp> from <template> and sets <styles_var> to the list "kind name" of the styles
function(plantcell_plugin_registration pc_dir template output styles_var)
  # LAMMPS's plugin loader (src/PLUGIN/plugin.cpp, 8 Apr 2021 and later) accepts these kinds; the
  # first group is created from (LAMMPS *), the second from (LAMMPS *, int, char **)
  set(_v1 Pair Bond Angle Dihedral Improper Command)
  set(_v2 Compute Fix Region)
  file(GLOB _headers CONFIGURE_DEPENDS ${pc_dir}/[^.]*.h)
  list(SORT _headers)
  set(_includes "")
  set(_creators "")
  set(_registrations "")
  set(_styles "")
  set(_n 0)
  foreach(_h ${_headers})
    file(STRINGS ${_h} _macros REGEX "^[A-Za-z]+Style\\(")
    get_filename_component(_file ${_h} NAME)
    foreach(_m ${_macros})
      if(NOT _m MATCHES "^([A-Za-z]+)Style\\(([^,]+),([A-Za-z0-9_]+)\\)")
        message(FATAL_ERROR "USER-PLANTCELL plugin: cannot parse the style macro '${_m}' in ${_file}")
      endif()
      set(_kind ${CMAKE_MATCH_1})
      set(_name ${CMAKE_MATCH_2})
      set(_class ${CMAKE_MATCH_3})
      string(TOLOWER ${_kind} _style)
      if(_kind IN_LIST _v1)
        string(APPEND _creators "${_kind} *create_${_n}(LAMMPS *lmp)\n{\n  return new ${_class}(lmp);\n}\n")
        set(_member v1)
        set(_factory lammpsplugin_factory1)
      elseif(_kind IN_LIST _v2)
        string(APPEND _creators "${_kind} *create_${_n}(LAMMPS *lmp, int narg, char **arg)\n{\n"
                                "  return new ${_class}(lmp, narg, arg);\n}\n")
        set(_member v2)
        set(_factory lammpsplugin_factory2)
      else()
        message(FATAL_ERROR "USER-PLANTCELL plugin: ${_file} declares a ${_kind} style (${_name}), "
                            "which LAMMPS plugins cannot register")
      endif()
      string(APPEND _includes "#include \"${_file}\"\n")
      string(APPEND _registrations
        "  plugin.style = \"${_style}\";\n"
        "  plugin.name = \"${_name}\";\n"
        "  plugin.info = \"USER-PLANTCELL ${_style} style ${_name}\";\n"
        "  plugin.creator.${_member} = (${_factory} *) &create_${_n};\n"
        "  (*register_style)(&plugin, lmp);\n")
      list(APPEND _styles "${_style} ${_name}")
      math(EXPR _n "${_n} + 1")
    endforeach()
  endforeach()
  if(_n EQUAL 0)
    message(FATAL_ERROR "USER-PLANTCELL plugin: no style macro found in ${pc_dir}/*.h")
  endif()
  set(PLANTCELL_PLUGIN_INCLUDES "${_includes}")
  set(PLANTCELL_PLUGIN_CREATORS "${_creators}")
  set(PLANTCELL_PLUGIN_REGISTRATIONS "${_registrations}")
  configure_file(${template} ${output} @ONLY)
  set(${styles_var} "${_styles}" PARENT_SCOPE)
endfunction()
