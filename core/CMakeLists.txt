simauv_add_library(core)
target_link_libraries(simauv_core PUBLIC Eigen3::Eigen PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Threads::Threads)
