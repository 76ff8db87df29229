#include "ros2_topics.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "cdr_decode.hpp"
#include "picket/ros2/types.hpp"
#include "picket/ros2_bridge/convert.hpp"
#include "picket/wire/sample.hpp"

namespace picket::recorder {
namespace {

namespace rb = picket::ros2_bridge;

constexpr std::size_t kSonars = 8;
// the bridge's frame names (services/ros2_bridge/src/bridge.cpp): a recording and a live bridge agree
constexpr std::string_view kWorldFrame = "world";
constexpr std::string_view kBaseFrame = "base_link";
constexpr std::string_view kCameraFrame = "camera_optical_frame";

// ---- the ROS 2 message definitions (the .msg files of ROS 2 Humble's common_interfaces), one block each
constexpr std::string_view kSep =
    "================================================================================\n";
constexpr std::string_view kTime = "int32 sec\nuint32 nanosec\n";
constexpr std::string_view kHeader = "builtin_interfaces/Time stamp\nstring frame_id\n";
constexpr std::string_view kVector3 = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr std::string_view kPoint = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr std::string_view kQuaternion = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
constexpr std::string_view kPose = "Point position\nQuaternion orientation\n";
constexpr std::string_view kPoseWithCovariance = "Pose pose\nfloat64[36] covariance\n";
constexpr std::string_view kTwist = "Vector3 linear\nVector3 angular\n";
constexpr std::string_view kTwistWithCovariance = "Twist twist\nfloat64[36] covariance\n";
constexpr std::string_view kTransform = "Vector3 translation\nQuaternion rotation\n";
constexpr std::string_view kTransformStamped =
    "std_msgs/Header header\nstring child_frame_id\nTransform transform\n";
constexpr std::string_view kImage =
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\n"
    "uint8[] data\n";
constexpr std::string_view kRange =
    "uint8 ULTRASOUND=0\nuint8 INFRARED=1\nstd_msgs/Header header\nuint8 radiation_type\nfloat32 field_of_view\n"
    "float32 min_range\nfloat32 max_range\nfloat32 range\n";
constexpr std::string_view kOdometry =
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
    "geometry_msgs/TwistWithCovariance twist\n";
constexpr std::string_view kTFMessage = "geometry_msgs/TransformStamped[] transforms\n";

struct Dep {
  std::string_view name;
  std::string_view text;
};
// the ros2msg schema: the main definition, then each dependency (every type it uses, at any depth)
std::string definition(std::string_view main, std::initializer_list<Dep> deps) {
  std::string s(main);
  for (const Dep& d : deps) {
    s += kSep;
    s += "MSG: ";
    s += d.name;
    s += '\n';
    s += d.text;
  }
  return s;
}

const std::string& image_def() {
  static const std::string s =
      definition(kImage, {{"std_msgs/Header", kHeader}, {"builtin_interfaces/Time", kTime}});
  return s;
}
const std::string& range_def() {
  static const std::string s =
      definition(kRange, {{"std_msgs/Header", kHeader}, {"builtin_interfaces/Time", kTime}});
  return s;
}
const std::string& odometry_def() {
  static const std::string s = definition(
      kOdometry, {{"std_msgs/Header", kHeader},
                  {"builtin_interfaces/Time", kTime},
                  {"geometry_msgs/PoseWithCovariance", kPoseWithCovariance},
                  {"geometry_msgs/Pose", kPose},
                  {"geometry_msgs/Point", kPoint},
                  {"geometry_msgs/Quaternion", kQuaternion},
                  {"geometry_msgs/TwistWithCovariance", kTwistWithCovariance},
                  {"geometry_msgs/Twist", kTwist},
                  {"geometry_msgs/Vector3", kVector3}});
  return s;
}
const std::string& tf_def() {
  static const std::string s = definition(kTFMessage, {{"geometry_msgs/TransformStamped", kTransformStamped},
                                                       {"std_msgs/Header", kHeader},
                                                       {"builtin_interfaces/Time", kTime},
                                                       {"geometry_msgs/Transform", kTransform},
                                                       {"geometry_msgs/Vector3", kVector3},
                                                       {"geometry_msgs/Quaternion", kQuaternion}});
  return s;
}

const RecordedType& ros_type(std::string_view name) { return *find_ros2_type(name); }

ros2::Header header(std::int64_t t_ns, const std::string& frame) {
  const rb::Stamp s = rb::stamp_from_ns(t_ns);
  ros2::Header h{};
  h.stamp.sec = s.sec;
  h.stamp.nanosec = s.nanosec;
  h.frame_id = wire::borrow(frame);
  return h;
}

std::string ros_topic(std::uint32_t robot_id, std::string_view suffix) { return "/" + rb::robot_name(robot_id, suffix); }

void sonar(const picket_msg_SonarScan& s, const scenario::SonarSettings& set, Ros2Conversion& out) {
  const RecordedType& t = ros_type("sensor_msgs/msg/Range");
  for (std::size_t k = 0; k < kSonars; ++k) {
    const std::string frame = rb::robot_name(s.robot_id, rb::sonar_name(k));
    ros2::Range r{};
    r.header = header(s.sim_time_ns, frame);
    r.radiation_type = sensor_msgs_msg_Range_Constants_ULTRASOUND;
    r.field_of_view = static_cast<float>(2.0 * set.cone_half_angle_deg * M_PI / 180.0);
    r.min_range = static_cast<float>(set.min_range_m);
    r.max_range = static_cast<float>(set.max_range_m);
    r.range = rb::ros_range(s.range_m[k]);
    out.messages.push_back({ros_topic(s.robot_id, "sonar/" + rb::sonar_name(k)), &t, serialize_cdr(t.descriptor, &r)});
  }
}

void rgbd(const picket_msg_RgbdFrame& f, Ros2Conversion& out) {
  const rb::Pinhole p{f.intrinsics.width_px, f.intrinsics.height_px, f.intrinsics.fx_px,
                      f.intrinsics.fy_px,    f.intrinsics.cx_px,     f.intrinsics.cy_px};
  const std::size_t n = static_cast<std::size_t>(p.width_px) * p.height_px;
  const auto rgb = wire::view(f.color);
  if (!rb::valid_pinhole(p) || rgb.size() != 3 * n) {
    out.error = "RgbdFrame of robot " + std::to_string(f.robot_id) + ": " + std::to_string(rgb.size()) +
                " colour bytes for " + std::to_string(p.width_px) + "x" + std::to_string(p.height_px) + " pixels";
    return;
  }
  const std::string frame = rb::robot_name(f.robot_id, kCameraFrame);
  ros2::Image im{};
  im.header = header(f.sim_time_ns, frame);
  im.height = p.height_px;
  im.width = p.width_px;
  im.encoding = const_cast<char*>("rgb8");  // only read by the CDR writer
  im.is_bigendian = 0;
  im.step = 3 * p.width_px;
  im.data = wire::BorrowedSeq<std::uint8_t>(rgb.data(), rgb.size());
  const RecordedType& t = ros_type("sensor_msgs/msg/Image");
  out.messages.push_back({ros_topic(f.robot_id, "camera/image_raw"), &t, serialize_cdr(t.descriptor, &im)});
}

void truth(const picket_msg_WorldTruth& w, Ros2Conversion& out) {
  const std::string world(kWorldFrame);
  const RecordedType& odom_t = ros_type("nav_msgs/msg/Odometry");
  std::vector<std::string> child_frames;
  std::vector<ros2::TransformStamped> tfs;
  const auto bodies = wire::view(w.bodies);
  child_frames.reserve(bodies.size());
  tfs.reserve(bodies.size());
  for (const picket_msg_BodyTruth& b : bodies) {
    if (b.kind != picket_msg_BODY_ROBOT && b.kind != picket_msg_BODY_INTRUDER) continue;
    if (!std::isfinite(b.x_m) || !std::isfinite(b.y_m) || !std::isfinite(b.yaw_rad)) continue;
    const rb::Quat q = rb::yaw_quaternion(b.yaw_rad);
    child_frames.push_back(b.kind == picket_msg_BODY_ROBOT
                               ? rb::robot_name(b.robot_id, kBaseFrame)
                               : std::string(wire::view(b.name)) + "/" + std::string(kBaseFrame));
    ros2::TransformStamped t{};
    t.header = header(w.sim_time_ns, world);
    t.transform.translation = {b.x_m, b.y_m, 0.0};
    t.transform.rotation = {q.x, q.y, q.z, q.w};
    tfs.push_back(t);
    if (b.kind != picket_msg_BODY_ROBOT) continue;
    ros2::Odometry o{};
    o.header = header(w.sim_time_ns, world);
    o.child_frame_id = wire::borrow(child_frames.back());
    o.pose.pose.position = {b.x_m, b.y_m, 0.0};
    o.pose.pose.orientation = {q.x, q.y, q.z, q.w};
    const rb::BodyVelocity v = rb::body_velocity(b.vx_m_s, b.vy_m_s, b.yaw_rad);
    o.twist.twist.linear = {v.forward_m_s, v.left_m_s, 0.0};
    o.twist.twist.angular = {0.0, 0.0, b.yaw_rate_rad_s};
    out.messages.push_back({ros_topic(b.robot_id, "odom"), &odom_t, serialize_cdr(odom_t.descriptor, &o)});
  }
  if (tfs.empty()) return;
  // child_frames no longer grows: its strings stay where they are
  for (std::size_t i = 0; i < tfs.size(); ++i) tfs[i].child_frame_id = wire::borrow(child_frames[i]);
  ros2::TFMessage m{};
  m.transforms = wire::BorrowedSeq<ros2::TransformStamped>(tfs.data(), tfs.size());
  const RecordedType& tf_t = ros_type("tf2_msgs/msg/TFMessage");
  out.messages.push_back({"/tf", &tf_t, serialize_cdr(tf_t.descriptor, &m)});
}

}  // namespace

const std::vector<RecordedType>& ros2_types() {
  static const std::vector<RecordedType> types = {
      {"sensor_msgs/msg/Image", "ros2msg", image_def(), &sensor_msgs_msg_dds__Image__desc},
      {"sensor_msgs/msg/Range", "ros2msg", range_def(), &sensor_msgs_msg_dds__Range__desc},
      {"nav_msgs/msg/Odometry", "ros2msg", odometry_def(), &nav_msgs_msg_dds__Odometry__desc},
      {"tf2_msgs/msg/TFMessage", "ros2msg", tf_def(), &tf2_msgs_msg_dds__TFMessage__desc},
  };
  return types;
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

Ros2Conversion to_ros2(std::string_view picket_type, std::span<const std::uint8_t> cdr,
                       const scenario::SonarSettings& sonar_settings) {
  Ros2Conversion out;
  if (!converts_to_ros2(picket_type)) return out;
  const RecordedType* t = find_type(picket_type);
  std::optional<DecodedSample> d = decode_cdr(t->descriptor, cdr, out.error);
  if (!d) return out;
  if (picket_type == "picket::msg::SonarScan") {
    sonar(d->as<picket_msg_SonarScan>(), sonar_settings, out);
  } else if (picket_type == "picket::msg::RgbdFrame") {
    rgbd(d->as<picket_msg_RgbdFrame>(), out);
  } else {
    truth(d->as<picket_msg_WorldTruth>(), out);
  }
  return out;
}

}  // namespace picket::recorder
