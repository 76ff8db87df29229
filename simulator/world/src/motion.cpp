#include "picket/sim/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace picket::sim {
namespace {

constexpr double kStopSpeed_m_s = 1e-6;  // below this a desired velocity means "stand still"

double distance(scenario::Vec2 a, scenario::Vec2 b) { return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m); }

}  // namespace

WheelSpeeds steer(const Velocity2& desired, double yaw_rad, const DiffDriveGeometry& geometry,
                  const SteeringGains& gains) {
  const double speed = std::hypot(desired.vx_m_s, desired.vy_m_s);
  if (speed < kStopSpeed_m_s) return {};
  const double error = wrap_angle(std::atan2(desired.vy_m_s, desired.vx_m_s) - yaw_rad);
  const double yaw_rate = std::clamp(gains.heading_gain_1_s * error, -gains.max_yaw_rate_rad_s,
                                     gains.max_yaw_rate_rad_s);
  const double forward = speed * std::max(0.0, std::cos(error));
  const double half_track = 0.5 * geometry.track_m;
  WheelSpeeds wheels{(forward - yaw_rate * half_track) / geometry.wheel_radius_m,
                     (forward + yaw_rate * half_track) / geometry.wheel_radius_m};
  const double largest = std::max(std::abs(wheels.left_rad_s), std::abs(wheels.right_rad_s));
  if (largest > geometry.max_wheel_speed_rad_s && largest > 0.0) {
    const double scale = geometry.max_wheel_speed_rad_s / largest;
    wheels.left_rad_s *= scale;
    wheels.right_rad_s *= scale;
  }
  return wheels;
}

PolylinePath::PolylinePath(scenario::Vec2 start, std::vector<scenario::Vec2> waypoints, bool loop)
    : loop_(loop), position_(start) {
  points_.reserve(waypoints.size() + 1);
  points_.push_back(start);
  points_.insert(points_.end(), waypoints.begin(), waypoints.end());
  if (points_.size() < 2) {
    finished_ = true;
    return;
  }
  // a loop of zero length would never use up any distance
  double cycle_m = 0.0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    cycle_m += distance(points_[i], points_[i + 1 < points_.size() ? i + 1 : 1]);
  }
  if (cycle_m < 1e-9) loop_ = false;
}

scenario::Vec2 PolylinePath::advance(double distance_m) {
  double left_m = std::max(0.0, distance_m);
  while (!finished_ && left_m > 0.0) {
    const scenario::Vec2 target = points_[target_];
    const double to_target_m = distance(position_, target);
    if (left_m < to_target_m) {
      const double f = left_m / to_target_m;
      position_.x_m += (target.x_m - position_.x_m) * f;
      position_.y_m += (target.y_m - position_.y_m) * f;
      break;
    }
    position_ = target;
    left_m -= to_target_m;
    if (target_ + 1 < points_.size()) {
      ++target_;
    } else if (loop_) {
      target_ = 1;
    } else {
      finished_ = true;
    }
  }
  return position_;
}

IntruderScript::IntruderScript(const scenario::IntruderMotion& motion, const scenario::Pose2& start,
                               const Rect& free_area, const ScriptTuning& tuning)
    : motion_(motion),
      free_area_(free_area),
      tuning_(tuning),
      random_(motion.seed),
      heading_rad_(motion.kind == scenario::MotionKind::kStraight ? motion.heading_rad
                                                                  : start.yaw_rad) {}

Velocity2 IntruderScript::update(double time_s, const scenario::Pose2& pose, double ground_speed_m_s,
                                 double dt_s) {
  if (time_s < motion_.start_time_s) return {};
  switch (motion_.kind) {
    case scenario::MotionKind::kStill:
      return {};
    case scenario::MotionKind::kStraight:
      return straight(pose);
    case scenario::MotionKind::kWaypoints:
      return waypoints(pose);
    case scenario::MotionKind::kWander:
      return wander(time_s, pose, ground_speed_m_s, dt_s);
  }
  return {};
}

Velocity2 IntruderScript::straight(const scenario::Pose2& pose) const {
  const double c = std::cos(heading_rad_);
  const double s = std::sin(heading_rad_);
  // stop at the arena's edge instead of grinding into the wall
  const double ahead_x = pose.x_m + c * tuning_.edge_lookahead_m;
  const double ahead_y = pose.y_m + s * tuning_.edge_lookahead_m;
  if (!scenario::contains(free_area_, {ahead_x, ahead_y})) return {};
  return {motion_.speed_m_s * c, motion_.speed_m_s * s};
}

Velocity2 IntruderScript::waypoints(const scenario::Pose2& pose) {
  const std::vector<scenario::Vec2>& path = motion_.waypoints;
  if (path.empty() || finished_) return {};
  const scenario::Vec2 here{pose.x_m, pose.y_m};
  if (distance(here, path[waypoint_index_]) < tuning_.waypoint_tolerance_m) {
    if (waypoint_index_ + 1 < path.size()) {
      ++waypoint_index_;
    } else if (motion_.loop && path.size() > 1) {
      waypoint_index_ = 0;
    } else {
      finished_ = true;
      return {};
    }
  }
  const scenario::Vec2 target = path[waypoint_index_];
  const double to_target_m = distance(here, target);
  if (to_target_m < 1e-9) return {};
  double speed = motion_.speed_m_s;
  if (!motion_.loop && waypoint_index_ + 1 == path.size()) {
    speed = std::min(speed, tuning_.arrival_gain_1_s * to_target_m);
  }
  return {speed * (target.x_m - here.x_m) / to_target_m, speed * (target.y_m - here.y_m) / to_target_m};
}

bool IntruderScript::heading_into_edge(const scenario::Pose2& pose, double heading_rad) const {
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  const double margin = tuning_.wall_margin_m;
  return (pose.x_m - free_area_.lower.x_m < margin && c < 0.0) ||
         (free_area_.upper.x_m - pose.x_m < margin && c > 0.0) ||
         (pose.y_m - free_area_.lower.y_m < margin && s < 0.0) ||
         (free_area_.upper.y_m - pose.y_m < margin && s > 0.0);
}

Velocity2 IntruderScript::wander(double time_s, const scenario::Pose2& pose, double ground_speed_m_s,
                                 double dt_s) {
  const double mean_period_s = std::max(motion_.turn_period_s, 1e-3);
  if (!wander_started_) {
    wander_started_ = true;
    next_turn_time_s_ = time_s + random_.exponential(mean_period_s);
  }
  if (time_s >= next_turn_time_s_) {
    heading_rad_ = wrap_angle(heading_rad_ + random_.uniform(-tuning_.max_turn_rad, tuning_.max_turn_rad));
    next_turn_time_s_ = time_s + random_.exponential(mean_period_s);
  }
  if (heading_into_edge(pose, heading_rad_)) {
    const double to_centre = std::atan2(0.5 * (free_area_.lower.y_m + free_area_.upper.y_m) - pose.y_m,
                                        0.5 * (free_area_.lower.x_m + free_area_.upper.x_m) - pose.x_m);
    heading_rad_ = wrap_angle(to_centre + random_.uniform(-tuning_.centre_spread_rad, tuning_.centre_spread_rad));
  }
  // pushing against an obstacle: turn round
  const bool aligned = std::abs(wrap_angle(heading_rad_ - pose.yaw_rad)) < 0.5;
  if (aligned && ground_speed_m_s < tuning_.stall_speed_fraction * motion_.speed_m_s) {
    stall_time_s_ += dt_s;
  } else {
    stall_time_s_ = 0.0;
  }
  if (stall_time_s_ > tuning_.stall_time_s) {
    heading_rad_ = wrap_angle(pose.yaw_rad + std::numbers::pi +
                              random_.uniform(-0.25 * std::numbers::pi, 0.25 * std::numbers::pi));
    stall_time_s_ = 0.0;
  }
  return {motion_.speed_m_s * std::cos(heading_rad_), motion_.speed_m_s * std::sin(heading_rad_)};
}

}  // namespace picket::sim
