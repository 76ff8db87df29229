# policies combine the pieces: the thesis's main loop, its config and YAML overrides, the factory;
# yaml-cpp is public because apply_policy_yaml() takes a YAML::Node; the YAML is read by the strict
# reader the scenario loader uses (picket_config)
add_library(picket_policy STATIC src/frame_freshness.cpp src/picket_policy.cpp src/policy.cpp src/policy_config.cpp
  src/policy_segment.cpp src/thesis_policy.cpp)
target_include_directories(picket_policy PUBLIC include)
target_link_libraries(picket_policy PUBLIC picket_perception picket_navigation picket_tracking picket_coordination
  picket_config yaml-cpp)
picket_add_flags(picket_policy)
