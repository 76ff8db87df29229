#include "picket/ros2_bridge/messages.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <span>

#include "picket/ros2_bridge/convert.hpp"
#include "picket/wire/sample.hpp"

namespace picket::ros2_bridge {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;

ros2::Header header(std::int64_t t_ns, const std::string& frame) {
  const Stamp s = stamp_from_ns(t_ns);
  ros2::Header h{};
  h.stamp.sec = s.sec;
  h.stamp.nanosec = s.nanosec;
  h.frame_id = wire::borrow(frame);
  return h;
}
}  // namespace

std::string base_frame(std::uint32_t robot_id) { return robot_name(robot_id, "base_link"); }
std::string sonar_frame(std::uint32_t robot_id, std::size_t k) { return robot_name(robot_id, sonar_name(k)); }
std::string camera_frame(std::uint32_t robot_id) { return robot_name(robot_id, "camera_link"); }
std::string camera_optical_frame(std::uint32_t robot_id) { return robot_name(robot_id, "camera_optical_frame"); }

SonarMessages::SonarMessages(const picket_msg_SonarScan& scan, const scenario::SonarSettings& settings) {
  for (std::size_t k = 0; k < kSonars; ++k) {
    frames_[k] = sonar_frame(scan.robot_id, k);
    ros2::Range& r = ranges[k];
    r.header = header(scan.sim_time_ns, frames_[k]);
    r.radiation_type = sensor_msgs_msg_Range_Constants_ULTRASOUND;
    r.field_of_view = static_cast<float>(2.0 * settings.cone_half_angle_deg * std::numbers::pi / 180.0);
    r.min_range = static_cast<float>(settings.min_range_m);
    r.max_range = static_cast<float>(settings.max_range_m);
    r.range = ros_range(scan.range_m[k]);
  }
}

CameraMessages::CameraMessages(const picket_msg_RgbdFrame& f) {
  const Pinhole p{f.intrinsics.width_px, f.intrinsics.height_px, f.intrinsics.fx_px,
                  f.intrinsics.fy_px,    f.intrinsics.cx_px,     f.intrinsics.cy_px};
  const std::size_t n = static_cast<std::size_t>(p.width_px) * p.height_px;
  const auto rgb = wire::view(f.color);
  const auto depth_mm = wire::view(f.depth_mm);
  if (!valid_pinhole(p)) {
    error_ = "RgbdFrame of robot " + std::to_string(f.robot_id) + ": unusable pinhole (" +
             std::to_string(p.width_px) + "x" + std::to_string(p.height_px) + ", fx " + std::to_string(p.fx_px) +
             ", fy " + std::to_string(p.fy_px) + ")";
    return;
  }
  if (rgb.size() != 3 * n || depth_mm.size() != n) {
    error_ = "RgbdFrame of robot " + std::to_string(f.robot_id) + ": " + std::to_string(rgb.size()) +
             " colour bytes and " + std::to_string(depth_mm.size()) + " depths for " + std::to_string(p.width_px) +
             "x" + std::to_string(p.height_px) + " pixels";
    return;
  }
  frame_ = camera_optical_frame(f.robot_id);
  info.header = header(f.sim_time_ns, frame_);
  info.height = p.height_px;
  info.width = p.width_px;
  info.distortion_model = wire::borrow(model_);
  info.d = wire::borrow_seq(std::span<const double>(d_.data(), d_.size()));
  const auto k = camera_k(p);
  const auto r = identity_r();
  const auto pr = camera_p(p);
  std::copy(k.begin(), k.end(), info.k);
  std::copy(r.begin(), r.end(), info.r);
  std::copy(pr.begin(), pr.end(), info.p);
  // binning 0 and an all-zero ROI: full resolution, the whole image (CameraInfo's "not set")

  color.header = info.header;
  color.height = p.height_px;
  color.width = p.width_px;
  color.encoding = wire::borrow(rgb8_);
  color.is_bigendian = 0;
  color.step = 3 * p.width_px;
  color.data = wire::borrow_seq(rgb);

  depth.header = info.header;
  depth.height = p.height_px;
  depth.width = p.width_px;
  depth.encoding = wire::borrow(mono16_);
  depth.is_bigendian = std::endian::native == std::endian::big ? 1 : 0;
  depth.step = 2 * p.width_px;
  // 16UC1 is the depth buffer's own bytes: uint16 in host order, which is_bigendian declares
  depth.data = wire::BorrowedSeq<std::uint8_t>(reinterpret_cast<const std::uint8_t*>(depth_mm.data()), 2 * n);
}

TruthMessages::TruthMessages(const picket_msg_WorldTruth& w) {
  const auto bodies = wire::view(w.bodies);
  // reserved once: the messages borrow these strings, so neither vector may grow past it
  child_frames_.reserve(bodies.size());
  transforms_.reserve(bodies.size());
  odometry.reserve(bodies.size());
  for (const picket_msg_BodyTruth& b : bodies) {
    if (b.kind != picket_msg_BODY_ROBOT && b.kind != picket_msg_BODY_INTRUDER) continue;
    if (!std::isfinite(b.x_m) || !std::isfinite(b.y_m) || !std::isfinite(b.yaw_rad)) continue;
    const Quat q = yaw_quaternion(b.yaw_rad);
    child_frames_.push_back(b.kind == picket_msg_BODY_ROBOT ? base_frame(b.robot_id)
                                                           : std::string(wire::view(b.name)) + "/base_link");
    ros2::TransformStamped t{};
    t.header = header(w.sim_time_ns, world_);
    t.child_frame_id = wire::borrow(child_frames_.back());
    t.transform.translation = {b.x_m, b.y_m, 0.0};
    t.transform.rotation = {q.x, q.y, q.z, q.w};
    transforms_.push_back(t);
    if (b.kind != picket_msg_BODY_ROBOT) continue;
    RobotOdometry& ro = odometry.emplace_back();
    ro.robot_id = b.robot_id;
    ros2::Odometry& o = ro.odom;
    o = ros2::Odometry{};  // ground truth: covariances stay zero
    o.header = t.header;
    o.child_frame_id = t.child_frame_id;
    o.pose.pose.position = {b.x_m, b.y_m, 0.0};
    o.pose.pose.orientation = {q.x, q.y, q.z, q.w};
    const BodyVelocity v = body_velocity(b.vx_m_s, b.vy_m_s, b.yaw_rad);
    o.twist.twist.linear = {v.forward_m_s, v.left_m_s, 0.0};
    o.twist.twist.angular = {0.0, 0.0, b.yaw_rate_rad_s};
  }
  tf.transforms = wire::borrow_seq(std::span<const ros2::TransformStamped>(transforms_.data(), transforms_.size()));
  const Stamp s = stamp_from_ns(w.sim_time_ns);
  clock.clock.sec = s.sec;
  clock.clock.nanosec = s.nanosec;
}

bool StaticTransforms::add_robot(std::uint32_t robot_id, std::int64_t stamp_ns) {
  for (std::uint32_t r : robots_) {
    if (r == robot_id) return false;
  }
  robots_.push_back(robot_id);
  const std::string base = base_frame(robot_id);
  for (std::size_t k = 0; k < kSonars; ++k) {
    const thesis::SonarMount& m = thesis::kPioneerSonars[k];
    const Quat q = yaw_quaternion(m.angle_deg * kDegToRad);
    entries_.push_back({base, sonar_frame(robot_id, k), stamp_ns, {m.x_m, m.y_m, thesis::kSonarHeight_m},
                        {q.x, q.y, q.z, q.w}});
  }
  // the camera looks straight ahead from its mount (the sim renders it so: camera_rig.cpp)
  const std::string camera = camera_frame(robot_id);
  entries_.push_back({base, camera, stamp_ns, {model_.camera.mount_forward_m, 0.0, model_.camera.mount_height_m},
                      {0.0, 0.0, 0.0, 1.0}});
  entries_.push_back({camera, camera_optical_frame(robot_id), stamp_ns, {0.0, 0.0, 0.0}, kOpticalRotation});
  return true;
}

const ros2::TFMessage& StaticTransforms::message() {
  transforms_.clear();
  transforms_.reserve(entries_.size());
  for (const Entry& e : entries_) {
    ros2::TransformStamped t{};
    t.header = header(e.stamp_ns, e.parent);
    t.child_frame_id = wire::borrow(e.child);
    t.transform.translation = {e.xyz[0], e.xyz[1], e.xyz[2]};
    t.transform.rotation = {e.q[0], e.q[1], e.q[2], e.q[3]};
    transforms_.push_back(t);
  }
  message_.transforms =
      wire::borrow_seq(std::span<const ros2::TransformStamped>(transforms_.data(), transforms_.size()));
  return message_;
}

}  // namespace picket::ros2_bridge
