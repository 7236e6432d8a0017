# The packages the simauv libraries link, found once for the build (CMakeLists.txt) and once
# for a consumer of the installed package (simauvConfig.cmake).  The libraries are static, so
# their private dependencies (SUNDIALS, yaml-cpp, fmt, GeographicLib, Ceres, NLopt, Ipopt) are
# link dependencies of whoever links them: the consumer must find them too.
# `simauv_dependency(...)` is find_package(... REQUIRED) in the build and find_dependency(...)
# in the package config; the caller defines it before including this file.
simauv_dependency(Eigen3 3.4 NO_MODULE)
simauv_dependency(nlohmann_json 3)
simauv_dependency(SUNDIALS)
simauv_dependency(yaml-cpp)
simauv_dependency(fmt)
simauv_dependency(Threads)
simauv_dependency(Ceres)
simauv_dependency(NLopt)
# GeographicLib: its own CMake config (target GeographicLib::GeographicLib) when built from
# source; Debian 12 ships only a find module, which gives variables, so the target is made here.
find_package(GeographicLib CONFIG QUIET)
if(NOT GeographicLib_FOUND)
  list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
  simauv_dependency(GeographicLib MODULE)
endif()
if(NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")
endif()
# Ipopt has no CMake config, only pkg-config (target PkgConfig::IPOPT).
simauv_dependency(PkgConfig)
if(NOT TARGET PkgConfig::IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
