// obstacle memory, clearance along a heading, VFH-like heading choice, diff-drive conversion
#include "picket/robot/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace picket::robot {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kHeadings = 36;  // candidate headings, 10 degrees apart
constexpr double kHeadingStep = 2.0 * kPi / kHeadings;
// headings beyond this from ahead look where no sensor looks (the sonars cover +-90 deg)
constexpr double kSensedHalfAngle = 0.5 * kPi + 0.2;
}  // namespace

double wrap_angle(double rad) {
  if (!std::isfinite(rad)) return 0.0;
  rad = std::fmod(rad + kPi, 2.0 * kPi);
  if (rad < 0.0) rad += 2.0 * kPi;
  return rad - kPi;
}

void ObstacleMemory::clear() {
  world_.clear();
  cells_.clear();
  local_.clear();
}

std::int64_t ObstacleMemory::cell_of(double x_m, double y_m) const {
  constexpr std::int64_t kSpan = 1 << 24;
  const auto cx = static_cast<std::int64_t>(std::floor(x_m / config_.memory_cell_m));
  const auto cy = static_cast<std::int64_t>(std::floor(y_m / config_.memory_cell_m));
  return (cx + kSpan / 2) * kSpan + (cy + kSpan / 2);
}

void ObstacleMemory::begin_frame(double sim_time_s, bool has_pose, const Pose& pose) {
  local_.clear();
  if (!has_pose || (has_pose_ && sim_time_s < now_s_)) {  // no frame, or the clock went back
    world_.clear();
    cells_.clear();
  }
  has_pose_ = has_pose;
  pose_ = pose;
  now_s_ = sim_time_s;
  if (!has_pose_) return;
  // drop what is too old or too far, bring the rest into the robot frame
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  std::erase_if(world_, [&](const Stamped& p) {
    return now_s_ - p.t_s > config_.memory_s ||
           std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m) > config_.memory_radius_m;
  });
  cells_.clear();
  for (std::size_t i = 0; i < world_.size(); ++i) cells_[cell_of(world_[i].x_m, world_[i].y_m)] = i;
  for (const Stamped& p : world_) {
    const double dx = p.x_m - pose.x_m;
    const double dy = p.y_m - pose.y_m;
    local_.push_back({c * dx + s * dy, -s * dx + c * dy});
  }
}

void ObstacleMemory::add_local(const LocalPoint& p) {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return;
  if (!has_pose_) {
    local_.push_back(p);
    return;
  }
  const double c = std::cos(pose_.yaw_rad);
  const double s = std::sin(pose_.yaw_rad);
  const Stamped w{pose_.x_m + c * p.x_m - s * p.y_m, pose_.y_m + s * p.x_m + c * p.y_m, now_s_};
  // a cell already remembered is refreshed in place (a static wall seen every frame stays one point)
  const auto [it, fresh] = cells_.try_emplace(cell_of(w.x_m, w.y_m), world_.size());
  if (fresh) {
    world_.push_back(w);
    local_.push_back(p);  // (a refreshed cell is already in local_, from begin_frame)
  } else {
    world_[it->second] = w;
  }
}

void ObstacleMemory::add_transient(const LocalPoint& p) {
  if (std::isfinite(p.x_m) && std::isfinite(p.y_m)) local_.push_back(p);
}

void ObstacleMemory::add_sonar(const SonarScan& scan) {
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    const double r = scan.range_m[i];
    if (!std::isfinite(r) || r < 0.0 || r > config_.sonar_horizon_m) continue;
    const double h = kSonarHeadingDeg[i] * kPi / 180.0;
    add_local({body_.sonar_xy_m[i][0] + r * std::cos(h), body_.sonar_xy_m[i][1] + r * std::sin(h)});
  }
}

double clearance_along(const std::vector<LocalPoint>& points, double heading_rad, const BodyGeometry& body,
                       const PlannerConfig& config, bool trust_memory) {
  const double ux = std::cos(heading_rad);
  const double uy = std::sin(heading_rad);
  const double lane = body.half_width_m + config.side_margin_m;
  // the body turns toward the heading first: the front face is at `front` along it only when ahead
  double best = config.sonar_horizon_m;
  for (const LocalPoint& p : points) {
    const double along = p.x_m * ux + p.y_m * uy;
    if (along <= 0.0) continue;
    const double lateral = std::abs(-p.x_m * uy + p.y_m * ux);
    if (lateral >= lane) continue;
    best = std::min(best, along - body.front_m);
  }
  if (!trust_memory && std::abs(heading_rad) > kSensedHalfAngle) best = std::min(best, config.unknown_clearance_m);
  return std::max(best, 0.0);
}

PlannedMotion plan_motion(const std::vector<LocalPoint>& points, double goal_heading_rad, double wanted_speed_m_s,
                          double last_heading_rad, const BodyGeometry& body, const PlannerConfig& config) {
  PlannedMotion out;
  out.ahead_clearance_m = clearance_along(points, 0.0, body, config);
  goal_heading_rad = wrap_angle(goal_heading_rad);
  last_heading_rad = wrap_angle(last_heading_rad);

  // reversing (the goal is closer than the standoff): straight back, steering to face the goal
  if (wanted_speed_m_s < 0.0) {
    // the rear face is where the front face would be: the body is symmetric about the axle
    const double behind = clearance_along(points, kPi, body, config, true);
    out.heading_rad = goal_heading_rad;
    out.clearance_m = behind;
    const double room = std::clamp((behind - config.stop_clearance_m) /
                                       (config.slow_clearance_m - config.stop_clearance_m), 0.0, 1.0);
    out.speed_m_s = std::max(wanted_speed_m_s, -config.max_reverse_m_s) * room;
    out.turn_rad_s = std::clamp(config.turn_gain * goal_heading_rad, -config.max_turn_rad_s, config.max_turn_rad_s);
    return out;
  }

  double best_cost = 0.0;
  bool found = false;
  double open_heading = 0.0;
  double open_clear = -1.0;
  // the candidates: every 10 degrees, and the goal heading itself
  for (int k = 0; k <= kHeadings; ++k) {
    const double h = k < kHeadings ? wrap_angle(-kPi + kHeadingStep * k + kHeadingStep) : goal_heading_rad;
    const double clear = clearance_along(points, h, body, config);
    // the most open heading, nearest ahead on ties (for the blocked case)
    if (clear > open_clear + 1e-9 || (std::abs(clear - open_clear) <= 1e-9 && std::abs(h) < std::abs(open_heading))) {
      open_clear = clear;
      open_heading = h;
    }
    if (clear < config.free_clearance_m) continue;
    const double cost = config.goal_weight * std::abs(wrap_angle(h - goal_heading_rad)) +
                        config.turn_weight * std::abs(h) +
                        config.smooth_weight * std::abs(wrap_angle(h - last_heading_rad)) +
                        config.clearance_weight * std::max(0.0, config.wanted_clearance_m - clear);
    if (!found || cost < best_cost - 1e-9) {
      best_cost = cost;
      out.heading_rad = h;
      out.clearance_m = clear;
      found = true;
    }
  }
  if (!found) {
    // nothing free: turn in place toward the most open side (never straight into a wall)
    out.blocked = true;
    out.heading_rad = std::abs(open_heading) < 1e-9 ? (goal_heading_rad >= 0.0 ? 0.5 * kPi : -0.5 * kPi) : open_heading;
    out.clearance_m = open_clear;
    out.speed_m_s = 0.0;
    out.turn_rad_s = std::copysign(config.max_turn_rad_s, out.heading_rad);
    return out;
  }
  out.turn_rad_s = std::clamp(config.turn_gain * out.heading_rad, -config.max_turn_rad_s, config.max_turn_rad_s);
  // speed: limited by the clearance ahead along the heading, and by how far the body must still turn
  // (the body moves along its current heading while it turns: the clearance straight ahead counts too)
  const double ahead = std::min(out.clearance_m, out.ahead_clearance_m);
  const double room = std::clamp((ahead - config.stop_clearance_m) / (config.slow_clearance_m - config.stop_clearance_m),
                                 0.0, 1.0);
  const double alignment = std::clamp(1.0 - std::abs(out.heading_rad) / config.turn_in_place_rad, 0.0, 1.0);
  out.speed_m_s = std::min(wanted_speed_m_s, config.max_speed_m_s) * room * alignment;
  return out;
}

WheelCommand wheels_for(double speed_m_s, double turn_rad_s, const BodyGeometry& body, double max_wheel_rad_s) {
  if (!std::isfinite(speed_m_s)) speed_m_s = 0.0;
  if (!std::isfinite(turn_rad_s)) turn_rad_s = 0.0;
  double left = (speed_m_s - 0.5 * turn_rad_s * body.axle_track_m) / body.wheel_radius_m;
  double right = (speed_m_s + 0.5 * turn_rad_s * body.axle_track_m) / body.wheel_radius_m;
  const double peak = std::max(std::abs(left), std::abs(right));
  if (peak > max_wheel_rad_s && peak > 0.0) {
    left *= max_wheel_rad_s / peak;
    right *= max_wheel_rad_s / peak;
  }
  return {left, right};
}

}  // namespace picket::robot
