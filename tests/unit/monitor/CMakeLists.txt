# the monitor's pure parts: metrics on constructed truth streams, report files, video drawing
picket_add_test(NAME test_monitor
  SOURCES test_geometry.cpp test_metrics.cpp test_accumulators.cpp test_report.cpp test_video.cpp
    test_truth_source.cpp test_metrics_fixture.cpp test_robot_segment.cpp test_claims_missed.cpp
  LIBS picket_metrics picket_report picket_video nlohmann_json::nlohmann_json)
# the plot script needs python3 with matplotlib: without it the case exits 77, which ctest shows as a skip
add_test(NAME monitor_plot_script COMMAND test_monitor "[plots]")
set_tests_properties(monitor_plot_script PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
