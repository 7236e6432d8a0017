file(GLOB SIMAUV_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(simauv_optimize STATIC ${SIMAUV_OPTIMIZE_SOURCES})
target_include_directories(simauv_optimize PUBLIC ${CMAKE_SOURCE_DIR})
# Solver types stay out of the public headers, so the solvers link privately.
target_link_libraries(simauv_optimize PUBLIC simauv_core PRIVATE PkgConfig::IPOPT NLopt::nlopt Ceres::ceres fmt::fmt)
