# picket-ros2-bridge: a running fleet's sensors and ground truth republished with ROS 2 types and names on
# an untagged participant in ROS_DOMAIN_ID, and (--drive N) cmd_vel into robot N's wheels. Cyclone only.
# the pure conversions (no DDS, no generated types)
add_library(picket_ros2_convert STATIC src/convert.cpp)
target_include_directories(picket_ros2_convert PUBLIC include)
target_link_libraries(picket_ros2_convert PUBLIC picket_thesis)
picket_add_flags(picket_ros2_convert)
