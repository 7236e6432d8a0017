file(GLOB SIMAUV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(simauv_core STATIC ${SIMAUV_CORE_SOURCES})
target_include_directories(simauv_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(simauv_core PUBLIC Eigen3::Eigen PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
