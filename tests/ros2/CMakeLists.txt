# the ROS 2 bridge: its pure conversions (unit), and a Fast DDS participant (code we did not write)
# receiving its images and ranges and driving a robot through cmd_vel (integration)
picket_add_test(NAME test_ros2_convert SOURCES convert_test.cpp LIBS picket_ros2_convert)

# scripts/bench_ros2's probe: what the bridge adds for a subscriber (both sides of a running bridge, one clock)
add_executable(bench_ros2_latency bench_ros2_latency.cpp)
target_link_libraries(bench_ros2_latency PRIVATE picket_ros2_types picket_wire)
target_compile_definitions(bench_ros2_latency PRIVATE
  PICKET_ROS2_CONFIG_PATH="${PROJECT_SOURCE_DIR}/idl/ros2/cyclonedds-ros2-loopback.xml")
picket_add_flags(bench_ros2_latency)

# the ROS-side peer: Fast DDS (Debian libfastrtps-dev, scripts/setup installs it). Without it the suite
# fails here, it does not skip: the bridge is only checked by a DDS that is not Cyclone
find_package(fastrtps QUIET)
find_package(fastcdr QUIET)
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND)
  message(WARNING "Fast DDS (libfastrtps-dev) not found: test_ros2_fastdds_missing will fail; run scripts/setup")
  add_test(NAME test_ros2_fastdds_missing
    COMMAND sh -c "echo 'Fast DDS (Debian libfastrtps-dev) was not found when the build was configured: the ROS 2 bridge cannot be checked by a ROS DDS. Install it (scripts/setup) and re-run cmake.' >&2; exit 1")
  set_tests_properties(test_ros2_fastdds_missing PROPERTIES LABELS "integration")
  return()
endif()
add_executable(picket-ros2-fastdds-peer fastdds_peer.cpp)
target_link_libraries(picket-ros2-fastdds-peer PRIVATE fastrtps fastcdr)
picket_add_flags(picket-ros2-fastdds-peer)

if(NOT TARGET picket-sim OR NOT TARGET picket-ros2-bridge)
  return()
endif()
picket_add_test(NAME test_ros2_fastdds SOURCES test_ros2_fastdds.cpp ${PROJECT_SOURCE_DIR}/tests/integration/sim/sim_harness.cpp
  LIBS picket_wire picket_ros2_types picket_test_support LABELS integration SERIAL)
target_include_directories(test_ros2_fastdds PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/sim)
target_compile_definitions(test_ros2_fastdds PRIVATE
  PICKET_FASTDDS_PROFILE="${PROJECT_SOURCE_DIR}/idl/ros2/fastdds-loopback.xml"
  PICKET_ROS2_CONFIG_PATH="${PROJECT_SOURCE_DIR}/idl/ros2/cyclonedds-ros2-loopback.xml")
add_dependencies(test_ros2_fastdds picket-sim picket-ros2-bridge picket-ros2-fastdds-peer)
# `picket up --ros2` starts a whole fleet: the truth probe, the monitor and a robot beside the sim
foreach(t picket-robot picket-monitor picket-probe)
  if(TARGET ${t})
    add_dependencies(test_ros2_fastdds ${t})
  endif()
endforeach()
