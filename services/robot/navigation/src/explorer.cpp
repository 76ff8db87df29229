// visit grid and heading choice for exploration
#include "picket/robot/explorer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace picket::robot {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr std::int64_t kGridSpan = 1 << 20;  // cells per axis in the key
}  // namespace

std::int64_t Explorer::key(double x_m, double y_m) const {
  const auto cx = static_cast<std::int64_t>(std::floor(x_m / config_.cell_m));
  const auto cy = static_cast<std::int64_t>(std::floor(y_m / config_.cell_m));
  return (cx + kGridSpan / 2) * kGridSpan + (cy + kGridSpan / 2);
}

void Explorer::visit(const Pose& pose) {
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m)) return;
  visits_[key(pose.x_m, pose.y_m)] += 1.0 / 16.0;  // about one visit per second at 16 frames/s
}

double Explorer::visits_at(double x_m, double y_m) const {
  const auto it = visits_.find(key(x_m, y_m));
  return it == visits_.end() ? 0.0 : it->second;
}

double Explorer::goal_heading(double sim_time_s, bool has_pose, const Pose& pose,
                              const std::vector<LocalPoint>& points, const BodyGeometry& body,
                              const PlannerConfig& planner) {
  if (has_pose && committed_ && sim_time_s - committed_at_s_ < config_.commit_s) {
    const double h = wrap_angle(committed_yaw_ - pose.yaw_rad);
    if (clearance_along(points, h, body, planner) >= planner.free_clearance_m) return h;
  }
  double best = 0.0;
  double best_score = -1e300;
  for (int k = -6; k <= 6; ++k) {  // -90 .. +90 degrees, 15 apart
    const double h = k * kPi / 12.0;
    const double clear = std::min(clearance_along(points, h, body, planner), config_.look_ahead_m);
    double score = config_.clearance_weight * clear - config_.turn_weight * std::abs(h);
    if (has_pose) {
      const double wx = pose.x_m + config_.look_ahead_m * std::cos(pose.yaw_rad + h);
      const double wy = pose.y_m + config_.look_ahead_m * std::sin(pose.yaw_rad + h);
      score -= config_.visit_weight * std::min(visits_at(wx, wy), config_.max_visits);
    }
    if (score > best_score + 1e-9) {
      best_score = score;
      best = h;
    }
  }
  // everything ahead closed: look behind (the planner turns in place toward it)
  if (clearance_along(points, best, body, planner) < planner.free_clearance_m) best = kPi;
  if (has_pose) {
    committed_ = true;
    committed_yaw_ = wrap_angle(pose.yaw_rad + best);
    committed_at_s_ = sim_time_s;
  }
  return best;
}

}  // namespace picket::robot
