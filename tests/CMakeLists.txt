# Every tests/<folder>/<file>_test.cc is one GoogleTest executable, registered with CTest.
include(GoogleTest)
file(GLOB_RECURSE SIMAUV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${SIMAUV_TEST_SOURCES})
  if(SIMAUV_SANITIZE AND src MATCHES "_heavy_test\\.cc$")
    continue()
  endif()
  # The executable is named <folder>_<file>_test: core/flight_check.cc and
  # optimize/flight_check.cc both have a flight_check_test.
  get_filename_component(file ${src} NAME_WE)
  get_filename_component(folder ${src} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  set(name ${folder}_${file})
  add_executable(${name} ${src})
  # Every test links every library: a test lives where the file it tests lives
  # (tests/<folder>/<file>_test.cc for <folder>/<file>.cc), whatever that file's readers fill.
  target_link_libraries(${name} PRIVATE simauv_report simauv_identify simauv_endurance simauv_design simauv_optimize
                        simauv_missions simauv_core Ceres::ceres GTest::gtest_main)
  set(test_prefix "")
  if(src MATCHES "/tests/optimize/")
    set(test_prefix "optimize.")  # so that `ctest -R optimize` selects them
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SIMAUV_DATA_DIR="${SIMAUV_DATA_DIR}"
                             SIMAUV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(SIMAUV_SANITIZE)
    target_compile_definitions(${name} PRIVATE SIMAUV_SANITIZED=1)  # tests/heavy_test.h
  endif()
  # A <file>_heavy_test.cc holds statistical tests over many seeded flights (minutes in
  # Release): labelled `heavy`, and not built under the sanitizers (CI's hour).
  set(test_labels "")
  if(src MATCHES "_heavy_test\\.cc$")
    set(test_labels LABELS heavy)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${test_prefix}" DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" ${test_labels})
endforeach()

# The `simauv` executable end to end: every subcommand on the shipped examples, bad input.
add_test(NAME cli.EndToEnd COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_end_to_end_test.sh $<TARGET_FILE:simauv> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.EndToEnd PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" TIMEOUT 600)

# The command's habits: --version, "did you mean", --help's vehicles, exit codes by error type.
add_test(NAME cli.Habits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_habits_test.sh $<TARGET_FILE:simauv> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.Habits PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" TIMEOUT 120)

# Runs whole or absent (SIGINT/SIGTERM mid-run, a busy or unwritable --out), numeric flags
# range-checked, resource limits (issue 14).
add_test(NAME cli.Reliability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_reliability_test.sh $<TARGET_FILE:simauv> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.Reliability PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" TIMEOUT 300)

# An alog through a mapping file identifies what its CSV does (scripts/log_to_alog.py); two
# identifications, so the optimised build only.
if(NOT SIMAUV_SANITIZE)
  add_test(NAME cli.MappedLogIdentify COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_mapped_log_test.sh $<TARGET_FILE:simauv> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.MappedLogIdentify PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" TIMEOUT 600)
endif()

# Each kind of report in headless Chromium: images decoded at their sizes, no overflow,
# screenshots (tests/report/browser_check.sh; skipped without chromium).  Minutes on a
# loaded machine (a browser start per page), so heavy.
if(NOT SIMAUV_SANITIZE)
  add_test(NAME report.BrowserCheck COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_check.sh $<TARGET_FILE:simauv> ${CMAKE_SOURCE_DIR})
  set_tests_properties(report.BrowserCheck PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" TIMEOUT 900 SKIP_RETURN_CODE 77 LABELS heavy)
endif()

# Issue 16: a risk study under `mpirun -n 2` writes the files one process writes (only when
# CMake found MPI; without it the build has the stub, which says MPI is absent).
if(SIMAUV_HAVE_MPI AND NOT SIMAUV_SANITIZE)  # Open MPI leaks by design under LeakSanitizer
  add_test(NAME cli.RiskMpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_risk_mpi_test.sh $<TARGET_FILE:simauv>)
  set_tests_properties(cli.RiskMpi PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}" TIMEOUT 300)
endif()

# The bad-input suite: every reader and every kind of flag given bad input (issue 14); the
# exit code, the message (file, line, key or flag, value) and no output folder left behind.
# Under the sanitizers every third case (each start of the instrumented binary takes half a
# second, and the suite took 11 minutes of CI's hour there); the optimised build runs all.
set(bad_input_env "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}")
if(SIMAUV_SANITIZE)
  list(APPEND bad_input_env "BAD_INPUT_EVERY=3")
endif()
add_test(NAME cli.BadInput COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.py $<TARGET_FILE:simauv> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.BadInput PROPERTIES ENVIRONMENT "${bad_input_env}" TIMEOUT 900)
