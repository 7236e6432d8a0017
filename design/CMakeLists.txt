simauv_add_library(design)
target_link_libraries(simauv_design PUBLIC simauv_core PRIVATE NLopt::nlopt fmt::fmt)
