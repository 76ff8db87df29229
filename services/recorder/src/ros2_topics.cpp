#include "ros2_topics.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "cdr_decode.hpp"
#include "picket/ros2/types.hpp"
#include "picket/ros2_bridge/convert.hpp"
#include "picket/ros2_bridge/messages.hpp"

namespace picket::recorder {
namespace {

constexpr std::string_view kSep =
    "================================================================================\n";

namespace rb = picket::ros2_bridge;

// ---- the ROS 2 message definitions: ROS 2 Humble's .msg files (ros2/common_interfaces, ros2/rcl_interfaces,
// ros2/geometry2), each field and constant line as there, comments and blank lines left out; keyed by the
// name other definitions use them by (pkg/Type)
const std::map<std::string, std::string_view, std::less<>>& msg_files() {
  static const std::map<std::string, std::string_view, std::less<>> files = {
      {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
      {"geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"},
      {"geometry_msgs/Twist", "Vector3 linear\nVector3 angular\n"},
      {"geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n"},
      {"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
      {"geometry_msgs/TransformStamped", "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"},
      {"nav_msgs/Odometry",
       "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
       "geometry_msgs/TwistWithCovariance twist\n"},
      {"sensor_msgs/Image",
       "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\n"
       "uint8[] data\n"},
      {"sensor_msgs/RegionOfInterest",
       "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n"},
      {"sensor_msgs/CameraInfo",
       "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\n"
       "float64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi\n"},
      {"sensor_msgs/Range",
       "std_msgs/Header header\nuint8 ULTRASOUND=0\nuint8 INFRARED=1\nuint8 radiation_type\nfloat32 field_of_view\n"
       "float32 min_range\nfloat32 max_range\nfloat32 range\n"},
      {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
      {"rosgraph_msgs/Clock", "builtin_interfaces/Time clock\n"},
  };
  return files;
}

// the types a definition uses, as rosbag2 finds them: each line's first word unless a primitive, without
// its array suffix, qualified by `pkg` when it has no package; sorted (rosbag2 keeps them in a std::set)
std::set<std::string> used_types(std::string_view text, std::string_view pkg) {
  static const std::set<std::string, std::less<>> primitives = {
      "bool",  "byte",   "char",  "float32", "float64", "int8",   "uint8",  "int16",
      "uint16", "int32", "uint32", "int64",  "uint64",  "string", "wstring"};
  std::set<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t eol = std::min(text.find('\n', at), text.size());
    std::string_view line = text.substr(at, eol - at);
    at = eol + 1;
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string_view::npos || line[first] == '#') continue;
    line = line.substr(first);
    std::string_view type = line.substr(0, line.find(' '));
    type = type.substr(0, type.find('['));
    // bounded strings (string<=N) are primitives too
    if (primitives.contains(type.substr(0, type.find('<')))) continue;
    out.insert(type.find('/') == std::string_view::npos ? std::string(pkg) + "/" + std::string(type)
                                                        : std::string(type));
  }
  return out;
}

// "sensor_msgs/msg/Image" or "sensor_msgs/Image" -> "sensor_msgs/Image"
std::string short_name(std::string_view type) {
  std::string s(type);
  if (const auto p = s.find("/msg/"); p != std::string::npos) s.erase(p, 4);
  return s;
}

void append_dependencies(const std::string& type, std::set<std::string>& seen, std::string& out, int depth) {
  if (depth > 32) throw std::runtime_error("ros2msg: definitions nested deeper than 32 at " + type);
  const std::string_view text = msg_files().at(type);
  for (const std::string& dep : used_types(text, type.substr(0, type.find('/')))) {
    if (!seen.insert(dep).second) continue;
    out += "\n";
    out += kSep;
    out += "MSG: ";
    out += dep;
    out += "\n";
    out += msg_files().at(dep);
    append_dependencies(dep, seen, out, depth + 1);
  }
}

const RecordedType& ros_type(std::string_view name) { return *find_ros2_type(name); }

std::string ros_topic(std::uint32_t robot_id, std::string_view suffix) { return "/" + rb::robot_name(robot_id, suffix); }

template <class T>
void add(Ros2Conversion& out, std::string topic, std::string_view type, const T& sample) {
  const RecordedType& t = ros_type(type);
  out.messages.push_back({std::move(topic), &t, serialize_cdr(t.descriptor, &sample)});
}

void sonar(const picket_msg_SonarScan& s, const scenario::SonarSettings& set, Ros2Conversion& out) {
  const rb::SonarMessages m(s, set);
  for (std::size_t k = 0; k < rb::kSonars; ++k) {
    add(out, ros_topic(s.robot_id, "sonar/" + rb::sonar_name(k)), "sensor_msgs/msg/Range", m.ranges[k]);
  }
}

void rgbd(const picket_msg_RgbdFrame& f, Ros2Conversion& out) {
  const rb::CameraMessages m(f);
  if (!m.ok()) {
    out.error = m.error();
    return;
  }
  add(out, ros_topic(f.robot_id, "camera/image_raw"), "sensor_msgs/msg/Image", m.color);
  add(out, ros_topic(f.robot_id, "camera/camera_info"), "sensor_msgs/msg/CameraInfo", m.info);
  add(out, ros_topic(f.robot_id, "camera/depth/image_raw"), "sensor_msgs/msg/Image", m.depth);
  add(out, ros_topic(f.robot_id, "camera/depth/camera_info"), "sensor_msgs/msg/CameraInfo", m.info);
}

void truth(const picket_msg_WorldTruth& w, rb::StaticTransforms& statics, Ros2Conversion& out) {
  const rb::TruthMessages m(w);
  bool new_robot = false;
  for (const rb::TruthMessages::RobotOdometry& o : m.odometry) {
    add(out, ros_topic(o.robot_id, "odom"), "nav_msgs/msg/Odometry", o.odom);
    new_robot = statics.add_robot(o.robot_id, w.sim_time_ns) || new_robot;
  }
  if (m.has_tf()) add(out, "/tf", "tf2_msgs/msg/TFMessage", m.tf);
  add(out, "/clock", "rosgraph_msgs/msg/Clock", m.clock);
  if (new_robot) add(out, "/tf_static", "tf2_msgs/msg/TFMessage", statics.message());
}

}  // namespace

const std::vector<RecordedType>& ros2_types() {
  // the definitions composed once; RecordedType holds views into them
  static const std::vector<std::string> defs = {
      ros2msg_definition("sensor_msgs/Image"),    ros2msg_definition("sensor_msgs/CameraInfo"),
      ros2msg_definition("sensor_msgs/Range"),    ros2msg_definition("nav_msgs/Odometry"),
      ros2msg_definition("tf2_msgs/TFMessage"),   ros2msg_definition("rosgraph_msgs/Clock")};
  static const std::vector<RecordedType> types = {
      {"sensor_msgs/msg/Image", "ros2msg", defs[0], &sensor_msgs_msg_dds__Image__desc},
      {"sensor_msgs/msg/CameraInfo", "ros2msg", defs[1], &sensor_msgs_msg_dds__CameraInfo__desc},
      {"sensor_msgs/msg/Range", "ros2msg", defs[2], &sensor_msgs_msg_dds__Range__desc},
      {"nav_msgs/msg/Odometry", "ros2msg", defs[3], &nav_msgs_msg_dds__Odometry__desc},
      {"tf2_msgs/msg/TFMessage", "ros2msg", defs[4], &tf2_msgs_msg_dds__TFMessage__desc},
      {"rosgraph_msgs/msg/Clock", "ros2msg", defs[5], &rosgraph_msgs_msg_dds__Clock__desc},
  };
  return types;
}

std::string ros2msg_definition(std::string_view type) {
  const std::string name = short_name(type);
  std::string out(msg_files().at(name));
  std::set<std::string> seen;
  append_dependencies(name, seen, out, 0);
  return out;
}

const RecordedType* find_ros2_type(std::string_view name) {
  for (const RecordedType& t : ros2_types()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

bool converts_to_ros2(std::string_view picket_type) {
  return picket_type == "picket::msg::SonarScan" || picket_type == "picket::msg::RgbdFrame" ||
         picket_type == "picket::msg::WorldTruth";
}

std::vector<std::uint8_t> serialize_cdr(const dds_topic_descriptor_t* desc, const void* sample) {
  dds_ostreamLE_t os{};
  dds_ostreamLE_init(&os, 0, 1);  // XCDR1: what ROS 2's rmw layers put on the wire for final types
  (void)dds_stream_writeLE(&os, static_cast<const char*>(sample), desc->m_ops);
  std::vector<std::uint8_t> out(4 + static_cast<std::size_t>(os.x.m_index), 0);
  out[1] = 0x01;  // CDR_LE encapsulation (00 01), no options (00 00)
  if (os.x.m_index > 0) std::memcpy(out.data() + 4, os.x.m_buffer, os.x.m_index);
  dds_ostreamLE_fini(&os);
  return out;
}

Ros2Conversion Ros2Converter::convert(std::string_view picket_type, std::span<const std::uint8_t> cdr) {
  Ros2Conversion out;
  if (!converts_to_ros2(picket_type)) return out;
  const RecordedType* t = find_type(picket_type);
  std::optional<DecodedSample> d = decode_cdr(t->descriptor, cdr, out.error);
  if (!d) return out;
  if (picket_type == "picket::msg::SonarScan") {
    sonar(d->as<picket_msg_SonarScan>(), model_.sonar, out);
  } else if (picket_type == "picket::msg::RgbdFrame") {
    rgbd(d->as<picket_msg_RgbdFrame>(), out);
  } else {
    truth(d->as<picket_msg_WorldTruth>(), statics_, out);
  }
  return out;
}

}  // namespace picket::recorder
