// progress window, touch timer, and the two-phase escape (back off turning, then turn in place)
#include "picket/robot/wedge_escape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace picket::robot {
namespace {
constexpr double kPi = std::numbers::pi;

// +1 when the left side is more open, -1 for the right; ties go toward the goal, then left
int open_side(const std::vector<LocalPoint>& points, double goal_heading_rad, const BodyGeometry& body,
              const PlannerConfig& planner) {
  double left = 0.0;
  double right = 0.0;
  for (double a : {0.5, 1.0, 1.5}) {
    left += std::min(clearance_along(points, a, body, planner), 2.0);
    right += std::min(clearance_along(points, -a, body, planner), 2.0);
  }
  if (std::abs(left - right) > 0.05) return left > right ? 1 : -1;
  return goal_heading_rad < -1e-6 ? -1 : 1;
}
}  // namespace

void WedgeEscape::commanded(double speed_m_s, double turn_rad_s) {
  history_.push_back({now_s_, has_pose_, pose_, speed_m_s, turn_rad_s});
}

bool WedgeEscape::wedged() const {
  if (history_.size() < 2) return false;
  const Sample& first = history_.front();
  const Sample& last = history_.back();
  // a full window less the frame or two the sampling loses at its ends
  if (last.t_s - first.t_s < config_.window_s * 0.8) return false;
  if (!first.has_pose || !last.has_pose) return false;
  double speed = 0.0;
  double turn = 0.0;
  for (const Sample& s : history_) {
    speed += std::abs(s.speed_m_s);
    turn += std::abs(s.turn_rad_s);
  }
  speed /= static_cast<double>(history_.size());
  turn /= static_cast<double>(history_.size());
  const double moved = std::hypot(last.pose.x_m - first.pose.x_m, last.pose.y_m - first.pose.y_m);
  double turned = 0.0;
  for (std::size_t i = 1; i < history_.size(); ++i) {
    turned += std::abs(wrap_angle(history_[i].pose.yaw_rad - history_[i - 1].pose.yaw_rad));
  }
  const bool asked = speed > config_.asked_speed_m_s || turn > config_.asked_turn_rad_s;
  return asked && moved < config_.min_progress_m && turned < config_.min_turn_rad;
}

int WedgeEscape::pushed() const {
  if (config_.push_speed_m_s <= 0.0 || history_.size() < 2) return 0;
  const Sample& last = history_.back();
  double sideways = 0.0;  // metres, + = to the robot's left, summed frame by frame
  double span = 0.0;
  for (std::size_t i = history_.size() - 1; i > 0; --i) {
    const Sample& a = history_[i - 1];
    const Sample& b = history_[i];
    if (last.t_s - a.t_s > config_.push_window_s + 1e-9) break;
    if (!a.has_pose || !b.has_pose) return 0;
    // the heading halfway through the step: an arc's chord is along it
    const double yaw = a.pose.yaw_rad + 0.5 * wrap_angle(b.pose.yaw_rad - a.pose.yaw_rad);
    sideways += -std::sin(yaw) * (b.pose.x_m - a.pose.x_m) + std::cos(yaw) * (b.pose.y_m - a.pose.y_m);
    span = last.t_s - a.t_s;
  }
  if (span < 0.5 * config_.push_window_s) return 0;
  const double speed = sideways / span;
  if (std::abs(speed) <= config_.push_speed_m_s) return 0;
  return speed > 0.0 ? 1 : -1;
}

std::optional<EscapeCommand> WedgeEscape::update(double sim_time_s, bool has_pose, const Pose& pose,
                                                 const SonarScan& scan, const std::vector<LocalPoint>& points,
                                                 double goal_heading_rad, const BodyGeometry& body,
                                                 const PlannerConfig& planner) {
  if (sim_time_s < now_s_) {  // the clock went back (a new sim): forget
    history_.clear();
    phase_ = Phase::kNone;
    touching_since_s_ = -1.0;
  }
  now_s_ = sim_time_s;
  has_pose_ = has_pose;
  pose_ = pose;
  while (!history_.empty() && sim_time_s - history_.front().t_s > config_.window_s) history_.pop_front();

  double nearest = std::numeric_limits<double>::infinity();
  for (double r : scan.range_m) {
    if (std::isfinite(r)) nearest = std::min(nearest, r);
  }
  if (nearest <= config_.touch_range_m) {
    if (touching_since_s_ < 0.0) touching_since_s_ = sim_time_s;
  } else {
    touching_since_s_ = -1.0;
  }

  if (phase_ == Phase::kNone) {
    const bool touching = touching_since_s_ >= 0.0 && sim_time_s - touching_since_s_ >= config_.touch_s;
    // the pose this frame is not in the history yet (commanded() adds it): judge with it
    history_.push_back({sim_time_s, has_pose, pose, 0.0, 0.0});
    const int push = pushed();
    history_.pop_back();
    if (!touching && push == 0 && !wedged()) return std::nullopt;
    // pushed: the body is on the other side, whatever the sensors say is open
    side_ = push != 0 ? push : open_side(points, goal_heading_rad, body, planner);
    phase_ = Phase::kBackOff;
    phase_start_s_ = sim_time_s;
    ++escapes_;
    history_.clear();
    touching_since_s_ = -1.0;
  }
  if (phase_ == Phase::kBackOff) {
    if (sim_time_s - phase_start_s_ < config_.back_off_s) {
      const double behind = clearance_along(points, kPi, body, planner, true);
      EscapeCommand c;
      // reversing turns the front toward the open side when the turn has the same sign
      c.turn_rad_s = side_ * config_.back_off_turn_rad_s;
      c.speed_m_s = behind > config_.rear_stop_m ? -config_.back_off_speed_m_s : 0.0;
      return c;
    }
    phase_ = Phase::kTurn;
    phase_start_s_ = sim_time_s;
  }
  // phase kTurn
  const double ahead = clearance_along(points, 0.0, body, planner);
  if (sim_time_s - phase_start_s_ >= config_.turn_s || ahead >= config_.done_clearance_m) {
    phase_ = Phase::kNone;
    history_.clear();
    return std::nullopt;
  }
  return EscapeCommand{0.0, side_ * config_.turn_rad_s};
}

}  // namespace picket::robot
