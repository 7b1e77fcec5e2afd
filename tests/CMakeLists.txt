# USER-PLANTCELL tests (GoogleTest under CTest). Every tests/<label>/test_*.cpp is one program;
# the folder is its CTest label:
#   unit     pure physics pieces (kernels, equations of state, wall laws, polygon metrics) and
#            the error-message documentation check (check_error_docs.py)
#   physics  LAMMPS runs through the library interface that assert physics
#   mpi      the same programs under mpirun -np 2 (1 and 2 ranks must agree)
#   slow     long physics runs (skipped by the quick subset: ctest -LE slow)
#   mpi3     the mpi programs of PLANTCELL_NP3_TESTS under mpirun -np 3 (also labelled mpi)
# tests/mpi/*.cpp compare a run on MPI_COMM_WORLD with the same run on MPI_COMM_SELF: they run on
# 2 and 3 ranks only (on one rank both sides would be the same run, a test that cannot fail).
find_package(GTest QUIET)
if(NOT GTest_FOUND OR NOT TARGET GTest::gmock)
  message(FATAL_ERROR "GoogleTest/GoogleMock not found: install the Debian packages libgtest-dev "
                      "and libgmock-dev (tools/install-deps.sh does), or configure with "
                      "-D PLANTCELL_TESTS=off")
endif()
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
if(NOT MPIEXEC_EXECUTABLE)
  message(FATAL_ERROR "mpirun not found: install the Debian package openmpi-bin")
endif()

add_library(plantcell_testlib STATIC common/plantcell_test.cpp common/test_main.cpp)
target_include_directories(plantcell_testlib PUBLIC common)
target_link_libraries(plantcell_testlib PUBLIC lammps GTest::gtest GTest::gmock MPI::MPI_CXX)
target_include_directories(plantcell_testlib PUBLIC ${LAMMPS_ROOT}/src ${CMAKE_SOURCE_DIR}/src/USER-PLANTCELL)
target_compile_definitions(plantcell_testlib PUBLIC PLANTCELL_LAMMPS_VERSION=${PLANTCELL_LAMMPS_VERSION}
  PLANTCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PLANTCELL_LMP="$<TARGET_FILE:lmp>")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(plantcell_testlib PUBLIC Eigen3::Eigen)

set(PLANTCELL_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 2)
# the mpi programs that also run on 3 ranks (an odd split of the cells; label mpi3)
set(PLANTCELL_NP3_TESTS test_pair_plantcell_sph_mpi test_fix_drying_mpi test_forces_step0_mpi)

# every test runs in a folder of its own: a program that runs as several tests at once (serial and
# on 2 or 3 ranks, plain and under valgrind) writes its restart and data files under one name
function(plantcell_add_test name)
  string(REPLACE ":" "_" folder ${name})
  set(folder ${CMAKE_CURRENT_BINARY_DIR}/run/${folder})
  file(MAKE_DIRECTORY ${folder})
  add_test(NAME ${name} COMMAND ${ARGN} WORKING_DIRECTORY ${folder})
endfunction()

foreach(label unit physics mpi slow)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/test_*.cpp)
  foreach(src ${_tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE plantcell_testlib)
    if(NOT label STREQUAL "mpi")
      plantcell_add_test(${label}:${name} $<TARGET_FILE:${name}>)
      set_tests_properties(${label}:${name} PROPERTIES LABELS ${label})
    else()
      plantcell_add_test(mpi:${name}:np2 ${PLANTCELL_MPIRUN} $<TARGET_FILE:${name}>)
      set_tests_properties(mpi:${name}:np2 PROPERTIES LABELS mpi PROCESSORS 2)
      if(name IN_LIST PLANTCELL_NP3_TESTS)
        plantcell_add_test(mpi:${name}:np3 ${MPIEXEC_EXECUTABLE} --allow-run-as-root
                           --oversubscribe -np 3 $<TARGET_FILE:${name}>)
        set_tests_properties(mpi:${name}:np3 PROPERTIES LABELS "mpi;mpi3" PROCESSORS 3)
      endif()
    endif()
  endforeach()
endforeach()

# every error and warning message of src/USER-PLANTCELL is in doc/src/Howto_plantcell_errors.rst
# and every message listed there still exists (a script, not a GoogleTest program)
find_program(PLANTCELL_PYTHON3 python3 HINTS /usr/bin)
if(NOT PLANTCELL_PYTHON3)
  message(FATAL_ERROR "python3 not found: install the Debian package python3")
endif()
add_test(NAME unit:error_messages_documented
         COMMAND ${PLANTCELL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_error_docs.py
                 ${CMAKE_SOURCE_DIR}/src/USER-PLANTCELL ${CMAKE_SOURCE_DIR}/doc/src/Howto_plantcell_errors.rst)
set_tests_properties(unit:error_messages_documented PROPERTIES LABELS unit)

# the benchmark driver's quick matrix (coarse scenes in every neighbor mode through the full
# drying schedule, ~4 min): the modes agree, nothing leaks, the unit cell is within 5 % of the
# reference (tools/bench_drying.py --check; timings are reported, never checked)
add_test(NAME bench:drying_quick
         COMMAND ${PLANTCELL_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/bench_drying.py --quick --check
                 --out ${CMAKE_CURRENT_BINARY_DIR}/bench_drying_quick --lmp $<TARGET_FILE:lmp>)
set_tests_properties(bench:drying_quick PROPERTIES LABELS "bench;slow")

# the package's sources against the headers of current LAMMPS releases (Debian's newer suites):
# compiles every plantcell_compat.h branch; skipped where the source cannot be fetched
foreach(suite trixie sid)
  add_test(NAME compat:lammps-${suite} COMMAND ${CMAKE_SOURCE_DIR}/tools/check-lammps-api.sh --debian ${suite})
  set_tests_properties(compat:lammps-${suite} PROPERTIES LABELS compat SKIP_RETURN_CODE 77)
endforeach()

# memcheck of package code on the small scenes (label slow): invalid reads/writes and leaks are
# errors; tests/valgrind.supp suppresses only leaks of Open MPI, the dynamic loader and LAMMPS
# 2021's command objects that leak when a command throws
find_program(VALGRIND_EXECUTABLE valgrind)
if(VALGRIND_EXECUTABLE)
  foreach(name test_fn_pair test_scene_cell test_fix_drying test_wall test_fn_lists)
    plantcell_add_test(slow:valgrind:${name} ${VALGRIND_EXECUTABLE} --error-exitcode=9
                       --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite
                       --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp $<TARGET_FILE:${name}>)
    set_tests_properties(slow:valgrind:${name} PROPERTIES LABELS slow)
  endforeach()
else()
  message(STATUS "valgrind not found: the memcheck tests are not registered (Debian package valgrind)")
endif()

# the examples, the Python example, the Ovito files, the plugin, current LAMMPS and the docs
include(${CMAKE_CURRENT_SOURCE_DIR}/integration.cmake)
