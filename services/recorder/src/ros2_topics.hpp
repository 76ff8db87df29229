// The ROS-typed channels of a recording (picket-record --ros2): what the ROS 2 bridge publishes, converted
// from the picket samples recorded, with ROS 2 names (`/robot_N/camera/image_raw`, `/robot_N/odom`,
// `/robot_N/sonar/soK`, `/tf`), ROS 2 message schemas (encoding `ros2msg`: the .msg text, then each
// dependency after a line of '=' and `MSG: pkg/Type`, as rosbag2 and Foxglove write them) and XCDR1 CDR
// (as ROS 2 puts it on the wire), serialised by Cyclone's CDR writer from the ROS types' idlc descriptors
// (idl/ros2). Pure: no participant, no network, no clock.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "picket/scenario/scenario.hpp"
#include "topic_catalog.hpp"

namespace picket::recorder {

// sensor_msgs/msg/Image, sensor_msgs/msg/Range, nav_msgs/msg/Odometry, tf2_msgs/msg/TFMessage (each once):
// name in ROS's pkg/msg/Type spelling, encoding ros2msg, the full definition text, the idlc descriptor
const std::vector<RecordedType>& ros2_types();
const RecordedType* find_ros2_type(std::string_view name);

// True for the picket types that have ROS-typed counterparts (SonarScan, RgbdFrame, WorldTruth).
bool converts_to_ros2(std::string_view picket_type);

struct Ros2Message {
  std::string topic;  // the ROS 2 name, with its leading slash: "/robot_3/odom"
  const RecordedType* type{nullptr};
  std::vector<std::uint8_t> cdr;  // encapsulation header (CDR little endian) + XCDR1 body
};

struct Ros2Conversion {
  std::vector<Ros2Message> messages;
  std::string error;  // set (and no messages) when the picket sample does not decode or is malformed
};

// The ROS 2 messages of one recorded picket sample (its CDR as recorded, encapsulation included):
//  SonarScan  -> one sensor_msgs/Range per transducer, /robot_N/sonar/so0..so7 (REP 117 ranges)
//  RgbdFrame  -> sensor_msgs/Image rgb8, /robot_N/camera/image_raw
//  WorldTruth -> nav_msgs/Odometry per robot body, /robot_N/odom; one tf2_msgs/TFMessage on /tf with every
//                robot and intruder (world -> robot_N/base_link, world -> <intruder>/base_link)
// The same names, frames and values as picket-ros2-bridge publishes. Other types: no messages, no error.
Ros2Conversion to_ros2(std::string_view picket_type, std::span<const std::uint8_t> cdr,
                       const scenario::SonarSettings& sonar);

// `sample` (of the type `desc` describes) as CDR: a little-endian encapsulation header, then XCDR1.
std::vector<std::uint8_t> serialize_cdr(const dds_topic_descriptor_t* desc, const void* sample);

}  // namespace picket::recorder
