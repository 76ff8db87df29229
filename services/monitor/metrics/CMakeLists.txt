# the run's metrics from ground truth: pure, no DDS, no clock
add_library(picket_metrics STATIC src/floor_geometry.cpp src/percentile.cpp src/run_metrics.cpp)
target_include_directories(picket_metrics PUBLIC include)
target_link_libraries(picket_metrics PUBLIC picket_scenario)
picket_add_flags(picket_metrics)
