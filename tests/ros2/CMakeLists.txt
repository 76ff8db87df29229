# the ROS 2 bridge: its pure conversions (unit), and a Fast DDS participant (code we did not write)
# receiving its images and ranges and driving a robot through cmd_vel (integration)
picket_add_test(NAME test_ros2_convert SOURCES convert_test.cpp LIBS picket_ros2_convert)
