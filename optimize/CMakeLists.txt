simauv_add_library(optimize)
# Solver types stay out of the public headers, so the solvers link privately.
target_link_libraries(simauv_optimize PUBLIC simauv_core PRIVATE PkgConfig::IPOPT NLopt::nlopt Ceres::ceres fmt::fmt)
