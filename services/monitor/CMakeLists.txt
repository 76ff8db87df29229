# the monitor: watches truth, claims and events; metrics, report, plots and a top-down video.
# It only watches: the fleet keeps working without it.
add_subdirectory(metrics)
add_subdirectory(report)
add_subdirectory(video)

add_executable(picket-monitor main.cpp monitor_node.cpp claim_intake.cpp wire_convert.cpp replay.cpp
  truth_admission.cpp)
target_link_libraries(picket-monitor PRIVATE picket_metrics picket_report picket_video picket_wire picket_common_dds
  picket_scenario CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
  picket_mcap picket_record_catalog)  # --replay: a recording read back (services/recorder)
# where scripts/plot_run.py lives (overridable with --plot-script)
target_compile_definitions(picket-monitor PRIVATE PICKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
picket_add_flags(picket-monitor)
