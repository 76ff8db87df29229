// the ROS 2 message types (idl/ros2/*.idl) for picket's wire layer: wire::Writer<ros2::Image> etc.
#pragma once

#include "builtin_interfaces.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "picket/wire/topics.hpp"
#include "rosgraph_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"

namespace picket::ros2 {

using Time = builtin_interfaces_msg_dds__Time_;
using Header = std_msgs_msg_dds__Header_;
using Vector3 = geometry_msgs_msg_dds__Vector3_;
using Quaternion = geometry_msgs_msg_dds__Quaternion_;
using Pose = geometry_msgs_msg_dds__Pose_;
using Twist = geometry_msgs_msg_dds__Twist_;
using TransformStamped = geometry_msgs_msg_dds__TransformStamped_;
using Image = sensor_msgs_msg_dds__Image_;
using CameraInfo = sensor_msgs_msg_dds__CameraInfo_;
using Range = sensor_msgs_msg_dds__Range_;
using Odometry = nav_msgs_msg_dds__Odometry_;
using TFMessage = tf2_msgs_msg_dds__TFMessage_;
using Clock = rosgraph_msgs_msg_dds__Clock_;

}  // namespace picket::ros2

namespace picket::wire {

#define PICKET_ROS2_TYPE(T)                                                \
  template <>                                                              \
  struct TypeSupport<T> {                                                  \
    static const dds_topic_descriptor_t* descriptor() { return &T##_desc; } \
  }
PICKET_ROS2_TYPE(geometry_msgs_msg_dds__Twist_);
PICKET_ROS2_TYPE(sensor_msgs_msg_dds__Image_);
PICKET_ROS2_TYPE(sensor_msgs_msg_dds__CameraInfo_);
PICKET_ROS2_TYPE(sensor_msgs_msg_dds__Range_);
PICKET_ROS2_TYPE(nav_msgs_msg_dds__Odometry_);
PICKET_ROS2_TYPE(tf2_msgs_msg_dds__TFMessage_);
PICKET_ROS2_TYPE(rosgraph_msgs_msg_dds__Clock_);
#undef PICKET_ROS2_TYPE

}  // namespace picket::wire
