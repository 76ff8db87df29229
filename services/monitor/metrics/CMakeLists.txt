# the run's metrics from ground truth: pure, no DDS, no clock; one accumulator per metric
add_library(picket_metrics STATIC src/floor_geometry.cpp src/percentile.cpp src/run_metrics.cpp
  src/collision_metric.cpp src/clearance_metric.cpp src/centring_metric.cpp src/process_metric.cpp
  src/selection_metric.cpp src/follow_metric.cpp
  src/attribution.cpp src/claim_count_metric.cpp src/coverage_metric.cpp src/stuck_metric.cpp
  src/truth_source.cpp)
target_include_directories(picket_metrics PUBLIC include)
target_link_libraries(picket_metrics PUBLIC picket_scenario picket_common nlohmann_json::nlohmann_json)
picket_add_flags(picket_metrics)
