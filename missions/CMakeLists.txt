file(GLOB SIMAUV_MISSIONS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(simauv_missions STATIC ${SIMAUV_MISSIONS_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../core/hull_coefficients.h)
target_include_directories(simauv_missions PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(simauv_missions PUBLIC simauv_core PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp fmt::fmt GeographicLib::GeographicLib)
# The data folder the built-in vehicle names resolve to (vehicle_locator.cc).
target_compile_definitions(simauv_missions PRIVATE SIMAUV_DATA_DIR="${SIMAUV_DATA_DIR}")
