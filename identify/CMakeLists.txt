simauv_add_library(identify)
target_link_libraries(simauv_identify PUBLIC simauv_core PRIVATE Ceres::ceres fmt::fmt)
