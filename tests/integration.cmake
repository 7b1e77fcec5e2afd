# Tests of USER-PLANTCELL as users meet it (included by tests/CMakeLists.txt): the drying examples
# with their committed rows, the Python example, the Ovito file pair, the plugin, current LAMMPS
# releases and the documentation build. Labels:
#   examples  the drying examples (2021 build) against their committed CSVs, the Python example,
#             the Ovito files read back by MDAnalysis, the calibrated result (also label slow),
#             a killed and resumed checkpointed job (1 and 2 ranks), the seed ensemble tool
#   plugin    the package as a LAMMPS plugin loaded into a LAMMPS without it (builds that LAMMPS)
#   compat    also: full builds against Debian's current lammps sources and their rows (these
#             carry the label compat_build as well: long on a machine without a warm ccache)
#   docs      Sphinx build of doc/src with warnings as errors, style pages and index entries
# Every script that runs an example takes its name from PLANTCELL_DRYING_EXAMPLES and compares
# stage tables by column name (tests/drying_examples.py), so rewritten examples need no edit here.

# the drying examples (file names under examples/*/) that the row comparisons run
set(PLANTCELL_DRYING_EXAMPLES in.drying_singlecell in.drying_sevencell in.drying_unitcell)
# the one example that the Python example and the plugin test run (the Ovito check reads the
# files of every example above)
set(PLANTCELL_MAIN_DRYING_EXAMPLE in.drying_unitcell)

set(_examples ${CMAKE_SOURCE_DIR}/tests/drying_examples.py)
set(_run ${CMAKE_CURRENT_BINARY_DIR}/run)

# the rows of the built-in 2021 build (fixture drying_rows_2021: every comparison below uses
# them), checked against the CSVs committed beside the examples
set(PLANTCELL_ROWS_2021 ${_run}/drying_rows_2021)
plantcell_add_test(examples:drying_rows ${PLANTCELL_PYTHON3} ${_examples} run --lmp $<TARGET_FILE:lmp>
                   --out ${PLANTCELL_ROWS_2021} --reference 1e-6 ${PLANTCELL_DRYING_EXAMPLES})
set_tests_properties(examples:drying_rows PROPERTIES LABELS examples FIXTURES_SETUP drying_rows_2021)

# Ovito: the data file with the wall topology and the dump of every drying example, read back by
# MDAnalysis (Debian's python3-mdanalysis)
set(_folders)
foreach(ex ${PLANTCELL_DRYING_EXAMPLES})
  get_filename_component(_ext ${ex} EXT)
  string(SUBSTRING ${_ext} 1 -1 _stem)
  file(GLOB _src ${CMAKE_SOURCE_DIR}/examples/*/${ex})
  get_filename_component(_folder ${_src} DIRECTORY)
  get_filename_component(_folder ${_folder} NAME)
  list(APPEND _folders ${PLANTCELL_ROWS_2021}/${_stem}/examples/${_folder})
endforeach()
plantcell_add_test(examples:ovito_files ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/check_ovito_files.py ${_folders})
set_tests_properties(examples:ovito_files PROPERTIES LABELS examples FIXTURES_REQUIRED drying_rows_2021)

# the headline result, pinned: the full schedules of the fixture's seven-cell and unit-cell
# examples converge, the seven cells are within 5 % of the seed's Table 2, the unit cell within
# 2 % (A, P, R) and 10 kPa (turgor) of our seven cells at every stage (tests/check_calibration.py)
plantcell_add_test(examples:calibrated_drying ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/check_calibration.py
                   ${PLANTCELL_ROWS_2021})
set_tests_properties(examples:calibrated_drying PROPERTIES LABELS "examples;slow"
                     FIXTURES_REQUIRED drying_rows_2021)

# checkpoints and resume: a checkpointed seven-cell job (short stages) killed with SIGKILL inside
# its third stage and resumed by tools/resume_drying.sh gives the uninterrupted job's rows to
# 1e-6, on 1 and on 2 ranks (the 2-rank job also guards the occasional neighbor lists across
# runs that start where the previous one ended: tests/check_resume.py)
foreach(np 1 2)
  plantcell_add_test(examples:resume_np${np} ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/check_resume.py
                     --lmp $<TARGET_FILE:lmp> --out ${_run}/resume_np${np} --np ${np})
  set_tests_properties(examples:resume_np${np} PROPERTIES LABELS examples PROCESSORS ${np}
                       SKIP_RETURN_CODE 77)
endforeach()

# the seed ensemble (tools/drying_ensemble.py): the single cell with short stages and wall
# seeds 1, 1, 2; a repeated seed gives identical rows, distinct seeds distinct ones
plantcell_add_test(examples:drying_ensemble ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/drying_ensemble.py
                   --lmp $<TARGET_FILE:lmp> --example in.drying_singlecell --seeds 1 1 2
                   --var stage_time 8.0 --var dump_every 8.0 --out ${_run}/drying_ensemble --check)
set_tests_properties(examples:drying_ensemble PROPERTIES LABELS examples)

# the hold of a stage (tools/hold_stage.py): the single cell's turgid stage converged at
# force_tol 3e-4 stays over 4000 more steps (measured: turgor -0.01 kPa, area -0.000 %); its
# x = 0.8 stage capped at 8 us does not (turgor -3.07 kPa, elongation +0.53 %)
plantcell_add_test(examples:hold_stage_stays ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/hold_stage.py
                   --lmp $<TARGET_FILE:lmp> --example in.drying_singlecell --schedule 1.0
                   --var drying "force_tol 3e-4" --steps 4000 --every 1000
                   --out ${_run}/hold_stage_stays --check)
plantcell_add_test(examples:hold_stage_leaves ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/hold_stage.py
                   --lmp $<TARGET_FILE:lmp> --example in.drying_singlecell --schedule "1.0 0.8"
                   --var stage_time 8.0 --steps 4000 --every 1000
                   --out ${_run}/hold_stage_leaves --check)
set_tests_properties(examples:hold_stage_stays examples:hold_stage_leaves PROPERTIES LABELS examples)
set_tests_properties(examples:hold_stage_leaves PROPERTIES
                     PASS_REGULAR_EXPRESSION "the stage's state did not stay: .*turgor")

# Python: examples/python/drying.py through Debian's python3-lammps and our liblammps
plantcell_add_test(examples:python_drying ${PLANTCELL_PYTHON3} ${_examples} python
                   --lib $<TARGET_FILE_DIR:lammps> --out ${_run}/examples_python_drying/out
                   --example ${PLANTCELL_MAIN_DRYING_EXAMPLE})
set_tests_properties(examples:python_drying PROPERTIES LABELS examples)

# the documentation: Sphinx (Debian's python3-sphinx, doc/conf.py) with warnings as errors,
# LAMMPS's own pages taken from the tree we build against; every style of `lmp -h` has a page
# with an index entry and is in Packages_plantcell.rst (tests/check_docs.py)
plantcell_add_test(docs:sphinx ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/check_docs.py
                   --lmp $<TARGET_FILE:lmp> --lammps-doc ${LAMMPS_ROOT}/doc/src --out ${_run}/docs_sphinx/html)
set_tests_properties(docs:sphinx PROPERTIES LABELS docs)

# the plugin: a LAMMPS with PLUGIN + SPH + MOLECULE and without this package (Debian's own lmp
# has neither PLUGIN nor SPH), built from the same tree once per machine (kept in
# ~/.cache/plantcell/plugin-host, it holds nothing of this repository; 14 min of CPU, measured
# 28 min wall while two other builds ran), the
# plugin built by plugin/CMakeLists.txt, and the main drying example run with `plugin load`:
# rows equal to the built-in package's
set(_plugin ${CMAKE_CURRENT_BINARY_DIR}/plugin)
plantcell_add_test(plugin:host_lammps ${CMAKE_SOURCE_DIR}/tools/build-plugin.sh --link ${_plugin}/host
                   --host cache ${LAMMPS_ROOT})
set_tests_properties(plugin:host_lammps PROPERTIES LABELS plugin FIXTURES_SETUP plugin_host RUN_SERIAL ON)
plantcell_add_test(plugin:build ${CMAKE_SOURCE_DIR}/tools/build-plugin.sh ${_plugin}/so -D LAMMPS_ROOT=${LAMMPS_ROOT})
set_tests_properties(plugin:build PROPERTIES LABELS plugin FIXTURES_SETUP plugin_so)
plantcell_add_test(plugin:drying ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/check_plugin.py
                   --host ${_plugin}/host/lmp --plugin ${_plugin}/so/plantcellplugin.so --out ${_run}/plugin_drying/out
                   --rows ${PLANTCELL_ROWS_2021} ${PLANTCELL_MAIN_DRYING_EXAMPLE})
set_tests_properties(plugin:drying PROPERTIES LABELS plugin
                     FIXTURES_REQUIRED "plugin_host;plugin_so;drying_rows_2021")

# current LAMMPS: full builds of lmp with this package against Debian's newer lammps sources
# (trixie: 4 Feb 2025; sid: the newest, 4 Jul 2026 when this was written), then the drying
# examples on each, rows against the 2021 build's within a relative 1e-6 of each column's
# largest magnitude. Skipped (exit 77) where the source cannot be fetched. The builds take long
# on a machine without a warm ccache (label compat_build; .ci/run runs every label).
foreach(suite trixie sid)
  set(_lmp ${CMAKE_CURRENT_BINARY_DIR}/compat/${suite}/lmp)
  plantcell_add_test(compat:build-${suite} ${CMAKE_SOURCE_DIR}/tools/build-compat.sh ${suite}
                     ${CMAKE_CURRENT_BINARY_DIR}/compat/${suite})
  set_tests_properties(compat:build-${suite} PROPERTIES LABELS "compat;compat_build" SKIP_RETURN_CODE 77
                       FIXTURES_SETUP compat_${suite} RUN_SERIAL ON)
  plantcell_add_test(compat:drying-${suite} ${PLANTCELL_PYTHON3} ${_examples} run --lmp ${_lmp}
                     --out ${_run}/compat_drying-${suite}/rows --reference 1e-6 --against ${PLANTCELL_ROWS_2021}
                     ${PLANTCELL_DRYING_EXAMPLES})
  set_tests_properties(compat:drying-${suite} PROPERTIES LABELS "compat;compat_build" SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED "compat_${suite};drying_rows_2021")
endforeach()
