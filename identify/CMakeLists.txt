file(GLOB SIMAUV_IDENTIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(simauv_identify STATIC ${SIMAUV_IDENTIFY_SOURCES})
target_include_directories(simauv_identify PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(simauv_identify PUBLIC simauv_core PRIVATE Ceres::ceres fmt::fmt)
