# the monitor's pure parts: metrics on constructed truth streams, report files, video drawing
picket_add_test(NAME test_monitor
  SOURCES geometry_test.cpp metrics_test.cpp accumulators_test.cpp report_test.cpp video_test.cpp
    truth_source_test.cpp metrics_fixture_test.cpp robot_segment_test.cpp
    claims_missed_test.cpp
  LIBS picket_metrics picket_report picket_video nlohmann_json::nlohmann_json)
# the plot script needs python3 with matplotlib: without it the case exits 77, which ctest shows as a skip
add_test(NAME monitor_plot_script COMMAND test_monitor "[plots]")
set_tests_properties(monitor_plot_script PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
