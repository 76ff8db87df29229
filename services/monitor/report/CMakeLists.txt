# the run's files: metrics.json, timeseries.json, report.md (thesis Tables 1-4 beside ours)
add_library(picket_report STATIC src/metrics_json.cpp src/report_markdown.cpp src/thesis_tables.cpp
  src/plot_runner.cpp src/status_json.cpp src/write_health.cpp)
target_include_directories(picket_report PUBLIC include)
target_link_libraries(picket_report PUBLIC picket_metrics nlohmann_json::nlohmann_json)
picket_add_flags(picket_report)
