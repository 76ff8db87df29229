# ROS 2 message types as IDL (written from the ROS 2 .msg definitions, named as rosidl and the rmw layers
# put them on the wire: sensor_msgs::msg::dds_::Image_, final extensibility, XCDR1), compiled by idlc into a
# library of their own: the ROS 2 bridge publishes them, a recorder can write them; picket's own types never
# depend on them
set(PICKET_ROS2_IDL_FILES builtin_interfaces.idl std_msgs.idl geometry_msgs.idl sensor_msgs.idl nav_msgs.idl
  tf2_msgs.idl rosgraph_msgs.idl)
idlc_generate(TARGET picket_ros2_idl_generated
  FILES ${PICKET_ROS2_IDL_FILES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final)
add_library(picket_ros2_types STATIC)
target_link_libraries(picket_ros2_types PRIVATE picket_ros2_idl_generated PUBLIC picket_wire CycloneDDS::ddsc)
target_include_directories(picket_ros2_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
# where the IDL text lives (a recorder's schemas) and the ROS-side Fast DDS profile
set(PICKET_ROS2_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
