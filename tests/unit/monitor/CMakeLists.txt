# the monitor's pure parts: metrics on constructed truth streams, report files, video drawing
picket_add_test(NAME test_monitor
  SOURCES test_geometry.cpp test_metrics.cpp test_report.cpp test_video.cpp
  LIBS picket_metrics picket_report picket_video nlohmann_json::nlohmann_json)
