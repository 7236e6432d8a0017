simauv_add_library(report)
target_link_libraries(simauv_report PUBLIC simauv_missions PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
