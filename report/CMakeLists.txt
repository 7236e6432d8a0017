file(GLOB SIMAUV_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(simauv_report STATIC ${SIMAUV_REPORT_SOURCES})
target_include_directories(simauv_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(simauv_report PUBLIC simauv_missions PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
