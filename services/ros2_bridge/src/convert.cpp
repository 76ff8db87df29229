#include "picket/ros2_bridge/convert.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "picket/thesis/constants.hpp"

namespace picket::ros2_bridge {

namespace {
constexpr std::int64_t kNsPerS = 1'000'000'000;
}

std::string dds_topic(std::string_view ros_name) { return "rt/" + std::string(ros_name); }

std::string robot_name(std::uint32_t robot_id, std::string_view suffix) {
  return "robot_" + std::to_string(robot_id) + "/" + std::string(suffix);
}

std::string sonar_name(std::size_t index) { return "so" + std::to_string(index); }

Stamp stamp_from_ns(std::int64_t t_ns) {
  // floor division: -1 ns is sec -1, nanosec 999999999
  std::int64_t sec = t_ns / kNsPerS;
  std::int64_t ns = t_ns % kNsPerS;
  if (ns < 0) {
    ns += kNsPerS;
    --sec;
  }
  sec = std::clamp<std::int64_t>(sec, std::numeric_limits<std::int32_t>::min(),
                                 std::numeric_limits<std::int32_t>::max());
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(ns)};
}

Quat yaw_quaternion(double yaw_rad) {
  return {0.0, 0.0, std::sin(0.5 * yaw_rad), std::cos(0.5 * yaw_rad)};
}

BodyVelocity body_velocity(double vx_m_s, double vy_m_s, double yaw_rad) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  return {c * vx_m_s + s * vy_m_s, -s * vx_m_s + c * vy_m_s};
}

float ros_range(float picket_range_m) {
  if (std::isnan(picket_range_m) || picket_range_m < 0.0F) return std::numeric_limits<float>::quiet_NaN();
  return picket_range_m;
}

bool valid_pinhole(const Pinhole& p) {
  return p.width_px > 0 && p.height_px > 0 && std::isfinite(p.fx_px) && std::isfinite(p.fy_px) && p.fx_px > 0.0 &&
         p.fy_px > 0.0 && std::isfinite(p.cx_px) && std::isfinite(p.cy_px);
}

std::array<double, 9> camera_k(const Pinhole& p) {
  return {p.fx_px, 0.0, p.cx_px, 0.0, p.fy_px, p.cy_px, 0.0, 0.0, 1.0};
}

std::array<double, 12> camera_p(const Pinhole& p) {
  return {p.fx_px, 0.0, p.cx_px, 0.0, 0.0, p.fy_px, p.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0};
}

std::array<double, 9> identity_r() { return {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}; }

DiffDrive pioneer_drive() {
  return {thesis::kPioneerWheelRadius_m, thesis::kPioneerAxleTrack_m, thesis::kMaxSpeed_rad_s};
}

std::string_view twist_verdict_name(TwistVerdict v) {
  switch (v) {
    case TwistVerdict::kAccepted: return "accepted";
    case TwistVerdict::kSaturated: return "saturated";
    case TwistVerdict::kNonFinite: return "non_finite";
    case TwistVerdict::kAbsurd: return "absurd";
  }
  return "unknown";
}

WheelCommand wheels_from_twist(const Twist& t, const DiffDrive& base) {
  WheelCommand out;
  for (double v : {t.linear_x, t.linear_y, t.linear_z, t.angular_x, t.angular_y, t.angular_z}) {
    if (!std::isfinite(v)) {
      out.verdict = TwistVerdict::kNonFinite;
      return out;
    }
  }
  const double half_track = 0.5 * base.axle_track_m;
  const double left = (t.linear_x - t.angular_z * half_track) / base.wheel_radius_m;
  const double right = (t.linear_x + t.angular_z * half_track) / base.wheel_radius_m;
  const double fastest = std::max(std::abs(left), std::abs(right));
  // finite inputs can still overflow to inf (1e308 m/s): that is absurd too
  if (!std::isfinite(fastest) || fastest > kAbsurdFactor * base.max_wheel_speed_rad_s) {
    out.verdict = TwistVerdict::kAbsurd;
    return out;
  }
  out.left_rad_s = left;
  out.right_rad_s = right;
  if (fastest > base.max_wheel_speed_rad_s) {
    const double scale = base.max_wheel_speed_rad_s / fastest;
    out.left_rad_s *= scale;
    out.right_rad_s *= scale;
    out.verdict = TwistVerdict::kSaturated;
  }
  return out;
}

}  // namespace picket::ros2_bridge
