// what the ROS 2 bridge computes, apart from the wire: ROS names and frames, stamps, quaternions, the
// sonar's REP 117 readings, the camera's K and P, and cmd_vel -> wheel speeds by the Pioneer's kinematics.
// Pure: plain values in and out, no DDS, no generated types, no clock.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace picket::ros2_bridge {

// ---- names
// The DDS topic of a ROS 2 topic: "rt/" + name (ROS's prefix for topics, as the rmw layers map them).
std::string dds_topic(std::string_view ros_name);
// "robot_<id>/<suffix>" (a robot's namespace, for topics and TF frames alike)
std::string robot_name(std::uint32_t robot_id, std::string_view suffix);
// "so0" .. "so7": the Pioneer manual's names of the front sonars, left (+90 deg) round to right (-90 deg)
std::string sonar_name(std::size_t index);

// ---- time and orientation
// builtin_interfaces/Time: seconds and nanoseconds (0..999999999) of a sim time in nanoseconds; a negative
// time is carried as ROS carries it (sec negative, nanosec still non-negative)
struct Stamp {
  std::int32_t sec{0};
  std::uint32_t nanosec{0};
};
Stamp stamp_from_ns(std::int64_t t_ns);

// a unit quaternion (x, y, z, w)
struct Quat {
  double x{0.0};
  double y{0.0};
  double z{0.0};
  double w{1.0};
};
// The rotation by `yaw_rad` about +z (the floor's normal).
Quat yaw_quaternion(double yaw_rad);

// a velocity over the floor in the body frame (x forward, y left), as nav_msgs/Odometry's twist carries it
struct BodyVelocity {
  double forward_m_s{0.0};
  double left_m_s{0.0};
};
// The world-frame velocity (vx, vy) of a body heading `yaw_rad`, in that body's frame.
BodyVelocity body_velocity(double vx_m_s, double vy_m_s, double yaw_rad);

// ---- sonar
// One picket sonar reading as sensor_msgs/Range's range: picket's +inf (no echo within range) stays +inf
// (REP 117: nothing detected); a finite reading is passed as read (the sim already clamps it up to
// min_range); NaN or a negative value (never sent by the sim) becomes NaN: ROS consumers discard it.
float ros_range(float picket_range_m);

// ---- camera
// a pinhole model as picket's RGB-D frames carry it
struct Pinhole {
  std::uint32_t width_px{0};
  std::uint32_t height_px{0};
  double fx_px{0.0};
  double fy_px{0.0};
  double cx_px{0.0};
  double cy_px{0.0};
};
// True when the model can be published: a non-empty image, finite positive focal lengths, finite centre.
bool valid_pinhole(const Pinhole& p);
// CameraInfo's K (row-major 3x3 intrinsics) and P (3x4 projection of an unrectified monocular camera:
// [K | 0]); R is the identity.
std::array<double, 9> camera_k(const Pinhole& p);
std::array<double, 12> camera_p(const Pinhole& p);
std::array<double, 9> identity_r();

// ---- cmd_vel
// what geometry_msgs/Twist carries (the bridge copies the sample into this)
struct Twist {
  double linear_x{0.0};
  double linear_y{0.0};
  double linear_z{0.0};
  double angular_x{0.0};
  double angular_y{0.0};
  double angular_z{0.0};
};

// a differential-drive base: the Pioneer's wheel radius and axle track, and the sim's wheel limit
struct DiffDrive {
  double wheel_radius_m{0.0};
  double axle_track_m{0.0};
  double max_wheel_speed_rad_s{0.0};
};
// The Pioneer 3-DX (picket/thesis constants: wheel radius, axle track, MAX_SPEED).
DiffDrive pioneer_drive();

// a Twist asking more than this many times the wheel limit is garbage (a unit slip: mm/s, deg/s), not a
// wish to go fast: refused, not scaled
inline constexpr double kAbsurdFactor = 10.0;

enum class TwistVerdict : std::uint8_t {
  kAccepted,   // within the wheel limit: driven as asked
  kSaturated,  // beyond the limit (within kAbsurdFactor): both wheels scaled so the faster is at the limit
               // (the turn's curvature kept), as ROS base drivers saturate
  kNonFinite,  // a NaN or infinite field: refused, wheels unchanged
  kAbsurd,     // a wheel speed beyond kAbsurdFactor x the limit: refused, wheels unchanged
};
inline constexpr std::size_t kTwistVerdictCount = 4;
std::string_view twist_verdict_name(TwistVerdict v);

struct WheelCommand {
  TwistVerdict verdict{TwistVerdict::kAccepted};
  double left_rad_s{0.0};   // only meaningful unless refused
  double right_rad_s{0.0};
};
inline bool refused(TwistVerdict v) { return v == TwistVerdict::kNonFinite || v == TwistVerdict::kAbsurd; }

// Wheel speeds for a Twist on a planar differential drive: linear.x forward (m/s), angular.z counter-
// clockwise (rad/s); v_left = (v - w * track / 2) / r, v_right = (v + w * track / 2) / r. linear.y/z and
// angular.x/y cannot be driven and are ignored, as every differential-drive controller does (but must
// still be finite). `base` must have positive radius, track and limit.
WheelCommand wheels_from_twist(const Twist& twist, const DiffDrive& base);

}  // namespace picket::ros2_bridge
