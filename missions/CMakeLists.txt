simauv_add_library(missions)
target_link_libraries(simauv_missions PUBLIC simauv_core simauv_identify simauv_design PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp fmt::fmt GeographicLib::GeographicLib)
# Where the built-in vehicles are (vehicle_locator.cc): installed, this path from the
# executable's folder; in the build tree, the source tree's data/.
set_source_files_properties(vehicle_locator.cc PROPERTIES COMPILE_DEFINITIONS
  "SIMAUV_DATA_FROM_BIN=\"${SIMAUV_DATA_FROM_BIN}\";SIMAUV_SOURCE_DATA_DIR=\"${SIMAUV_DATA_DIR}\";SIMAUV_BUILD_DIR=\"${PROJECT_BINARY_DIR}\"")
