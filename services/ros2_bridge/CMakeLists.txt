# picket-ros2-bridge: a running fleet's sensors and ground truth republished with ROS 2 types and names on
# an untagged participant in ROS_DOMAIN_ID, and (--drive N) cmd_vel into robot N's wheels. Cyclone only.
# the pure conversions (no DDS, no generated types)
add_library(picket_ros2_convert STATIC src/convert.cpp)
target_include_directories(picket_ros2_convert PUBLIC include)
target_link_libraries(picket_ros2_convert PUBLIC picket_thesis)
picket_add_flags(picket_ros2_convert)

# the ROS 2 messages of picket samples (Range, Image, CameraInfo, Odometry, TF, Clock, static TF): built here
# for the bridge and the recorder alike
add_library(picket_ros2_messages STATIC src/messages.cpp)
target_include_directories(picket_ros2_messages PUBLIC include)
target_link_libraries(picket_ros2_messages PUBLIC picket_ros2_convert picket_ros2_types picket_wire picket_scenario)
picket_add_flags(picket_ros2_messages)

add_library(picket_ros2_bridge STATIC src/bridge.cpp)
target_include_directories(picket_ros2_bridge PUBLIC include)
target_link_libraries(picket_ros2_bridge PUBLIC picket_ros2_messages picket_ros2_convert picket_ros2_types picket_wire
  picket_scenario spdlog::spdlog)
picket_add_flags(picket_ros2_bridge)

add_executable(picket-ros2-bridge main.cpp)
target_link_libraries(picket-ros2-bridge PRIVATE picket_ros2_bridge CLI11::CLI11)
target_compile_definitions(picket-ros2-bridge PRIVATE
  PICKET_ROS2_CONFIG_PATH="${PROJECT_SOURCE_DIR}/idl/ros2/cyclonedds-ros2-loopback.xml")
picket_add_flags(picket-ros2-bridge)
