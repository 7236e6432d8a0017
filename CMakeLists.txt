cmake_minimum_required(VERSION 3.22)
project(simauv VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SIMAUV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIMAUV_BENCH "Build the benchmarks in bench/" ON)
option(SIMAUV_TESTS "Build the tests in tests/" ON)
option(SIMAUV_PYTHON "Build the Python module (python/) when pybind11 and Python are found" ON)
# The static libraries also go into the Python extension (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(SIMAUV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer harnesses (tests/fuzz/, scripts/fuzz.sh): clang++ only; every library is built with
# coverage for the fuzzer and with ASan and UBSan, so a reader's crash or undefined behaviour
# is a finding.
option(SIMAUV_FUZZ "Build the libFuzzer harnesses in tests/fuzz/ (needs clang++)" OFF)
if(SIMAUV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SIMAUV_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
option(SIMAUV_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)
if(SIMAUV_WERROR)
  add_compile_options(-Werror)
  if(SIMAUV_SANITIZE)
    # GCC 12 at -O1 with the sanitizers reports -Wmaybe-uninitialized inside libstdc++'s
    # std::regex and std::function (false positives the GCC manual warns of for
    # -fsanitize builds): a warning there, not an error. The Release build keeps it an error.
    add_compile_options(-Wno-error=maybe-uninitialized)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
macro(simauv_dependency)
  find_package(${ARGV} REQUIRED)
endmacro()
include(simauvDependencies)
find_package(CLI11 REQUIRED)
include(simauvLibrary)

# The data folder: data/ in the source tree; installed, share/simauv/ (vehicles/, reference/,
# trials/ and missions/ with the shipped inputs).  The command finds the installed copy from
# its own path (missions/vehicle_locator.cc), so it needs the way from bin/ to it.
set(SIMAUV_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
set(SIMAUV_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/simauv")
file(RELATIVE_PATH SIMAUV_DATA_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${SIMAUV_INSTALL_DATADIR}")

# The version `simauv --version` prints: the project's, and `git describe` when configured
# from a git checkout.
set(SIMAUV_VERSION_TEXT "${PROJECT_VERSION}")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SIMAUV_GIT_DESCRIBE
                  RESULT_VARIABLE git_result OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_result EQUAL 0 AND SIMAUV_GIT_DESCRIBE)
    set(SIMAUV_VERSION_TEXT "${PROJECT_VERSION} (git ${SIMAUV_GIT_DESCRIBE})")
  endif()
endif()

add_subdirectory(core)
add_subdirectory(missions)
add_subdirectory(optimize)
add_subdirectory(design)
add_subdirectory(identify)
add_subdirectory(endurance)
add_subdirectory(report)
add_subdirectory(cli)
if(SIMAUV_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SIMAUV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# Not under the sanitizers: an ASan-built extension needs libasan preloaded into python3.
if(SIMAUV_PYTHON AND NOT SIMAUV_SANITIZE)
  add_subdirectory(python)
endif()
if(SIMAUV_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The package: libraries and headers (cmake/simauvLibrary.cmake), the command (cli/), the
# data, and the CMake config that find_package(simauv) reads.
foreach(folder vehicles reference trials)
  install(DIRECTORY data/${folder} DESTINATION ${SIMAUV_INSTALL_DATADIR})
endforeach()
install(DIRECTORY missions/theseus missions/remus100 DESTINATION ${SIMAUV_INSTALL_DATADIR}/missions)
include(CMakePackageConfigHelpers)
set(SIMAUV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/simauv)
install(EXPORT simauvTargets NAMESPACE simauv:: DESTINATION ${SIMAUV_CMAKE_DIR})
configure_package_config_file(cmake/simauvConfig.cmake.in ${PROJECT_BINARY_DIR}/simauvConfig.cmake
                              INSTALL_DESTINATION ${SIMAUV_CMAKE_DIR} PATH_VARS SIMAUV_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/simauvConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/simauvConfig.cmake ${PROJECT_BINARY_DIR}/simauvConfigVersion.cmake
              cmake/simauvDependencies.cmake DESTINATION ${SIMAUV_CMAKE_DIR})
