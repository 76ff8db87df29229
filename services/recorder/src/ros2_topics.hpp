// The ROS-typed channels of a recording (picket-record --ros2): what the ROS 2 bridge publishes, converted
// from the picket samples recorded by the bridge's own message builders (picket/ros2_bridge/messages.hpp),
// with ROS 2 names (`/robot_N/camera/image_raw`, `/robot_N/odom`, `/robot_N/sonar/soK`, `/tf`, ...), ROS 2
// message schemas (encoding `ros2msg`: the .msg definition, then each dependency after a line of 80 '=' and
// `MSG: pkg/Type`, in the order rosbag2 writes them) and XCDR1 CDR (as ROS 2 puts it on the wire),
// serialised by Cyclone's CDR writer from the ROS types' idlc descriptors (idl/ros2).
// Pure: no participant, no network, no clock.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "picket/ros2_bridge/messages.hpp"
#include "topic_catalog.hpp"

namespace picket::recorder {

// sensor_msgs/msg/Image, CameraInfo, Range, nav_msgs/msg/Odometry, tf2_msgs/msg/TFMessage,
// rosgraph_msgs/msg/Clock (each once): name in ROS's pkg/msg/Type spelling, encoding ros2msg, the full
// definition text, the idlc descriptor
const std::vector<RecordedType>& ros2_types();
const RecordedType* find_ros2_type(std::string_view name);

// The ros2msg text of `type` ("sensor_msgs/msg/Image" or "sensor_msgs/Image") as rosbag2 composes it: the
// type's definition, then for each type it uses (in sorted order, depth first, each once) "\n", 80 '=',
// "\nMSG: pkg/Type\n" and that type's definition. The definitions are ROS 2 Humble's .msg files with their
// comments and blank lines left out (readers ignore both). Throws std::out_of_range for a type not known.
std::string ros2msg_definition(std::string_view type);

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

// Converts recorded picket samples (their CDR as recorded, encapsulation included) into ROS 2 messages:
//  SonarScan  -> one sensor_msgs/Range per transducer, /robot_N/sonar/so0..so7 (REP 117 ranges)
//  RgbdFrame  -> /robot_N/camera/image_raw (Image rgb8), /robot_N/camera/camera_info,
//                /robot_N/camera/depth/image_raw (Image 16UC1, mm), /robot_N/camera/depth/camera_info
//  WorldTruth -> nav_msgs/Odometry per robot body, /robot_N/odom; one tf2_msgs/TFMessage on /tf with every
//                robot and intruder; rosgraph_msgs/Clock on /clock; and, when it shows a robot not seen
//                before, /tf_static with every robot's sensor transforms so far (as the bridge latches it)
// Other types: no messages, no error. Stateful only for /tf_static.
class Ros2Converter {
 public:
  explicit Ros2Converter(ros2_bridge::SensorModel model) : model_(model), statics_(model) {}
  Ros2Conversion convert(std::string_view picket_type, std::span<const std::uint8_t> cdr);

 private:
  ros2_bridge::SensorModel model_;
  ros2_bridge::StaticTransforms statics_;
};

// `sample` (of the type `desc` describes) as CDR: a little-endian encapsulation header, then XCDR1.
std::vector<std::uint8_t> serialize_cdr(const dds_topic_descriptor_t* desc, const void* sample);

}  // namespace picket::recorder
