// range rates per sonar beam against the robot's own motion, movers kept at constant velocity,
// and the one-axis velocity obstacle
#include "picket/robot/mover_watch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace picket::robot {
namespace {
constexpr double kPi = std::numbers::pi;
// a mover already nearer than the clearance must at least not come closer than this less than now
constexpr double kNoCloserSlackM = 0.02;
}  // namespace

void MoverWatch::update(double sim_time_s, bool has_pose, const Pose& pose, const SonarScan& scan,
                        const BodyGeometry& body) {
  if (!std::isfinite(sim_time_s)) return;
  if (started_ && sim_time_s < now_s_) {  // the clock went back (a new sim): forget
    for (auto& b : beams_) b.clear();
    poses_.clear();
    movers_.clear();
  }
  started_ = true;
  now_s_ = sim_time_s;
  std::erase_if(movers_, [&](const Mover& m) { return sim_time_s - m.t_s > config_.hold_s; });
  if (!has_pose || !std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.yaw_rad)) {
    // without odometry the robot's own motion is unknown: nothing can be judged
    for (auto& b : beams_) b.clear();
    poses_.clear();
    return;
  }
  poses_.push_back({sim_time_s, pose});
  while (!poses_.empty() && sim_time_s - poses_.front().t_s > config_.window_s + 1e-9) poses_.pop_front();
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    auto& beam = beams_[i];
    const double r = scan.range_m[i];
    if (!std::isfinite(r) || r < 0.0 || r > config_.max_range_m) {
      beam.clear();
      continue;
    }
    if (!beam.empty() && std::abs(r - beam.back().range_m) > config_.max_step_m) beam.clear();  // another surface
    beam.push_back({sim_time_s, r});
    while (!beam.empty() && sim_time_s - beam.front().t_s > config_.window_s + 1e-9) beam.pop_front();
  }
  if (poses_.size() < 2) return;
  // the robot's own motion over the window: forward speed along its mean heading, and how much it turned
  const PoseAt& p0 = poses_.front();
  const PoseAt& p1 = poses_.back();
  const double dt = p1.t_s - p0.t_s;
  if (dt < config_.min_span_s) return;
  double turned = 0.0;
  for (std::size_t k = 1; k < poses_.size(); ++k) {
    turned += std::abs(wrap_angle(poses_[k].pose.yaw_rad - poses_[k - 1].pose.yaw_rad));
  }
  if (turned > config_.max_turn_rad) return;  // a turn sweeps the beams over other surfaces
  const double omega = wrap_angle(p1.pose.yaw_rad - p0.pose.yaw_rad) / dt;  // mean turn rate, + = left
  const double turn_rate = turned / dt;                                       // and its magnitude, at least
  const double mid_yaw = p0.pose.yaw_rad + 0.5 * wrap_angle(p1.pose.yaw_rad - p0.pose.yaw_rad);
  const double speed = (std::cos(mid_yaw) * (p1.pose.x_m - p0.pose.x_m) + std::sin(mid_yaw) * (p1.pose.y_m - p0.pose.y_m)) / dt;
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    const auto& beam = beams_[i];
    if (beam.size() < 4 || beam.back().t_s - beam.front().t_s < config_.min_span_s) continue;
    // least-squares range rate over the window
    double tm = 0.0;
    double rm = 0.0;
    for (const Range& x : beam) {
      tm += x.t_s;
      rm += x.range_m;
    }
    tm /= static_cast<double>(beam.size());
    rm /= static_cast<double>(beam.size());
    double num = 0.0;
    double den = 0.0;
    for (const Range& x : beam) {
      num += (x.t_s - tm) * (x.range_m - rm);
      den += (x.t_s - tm) * (x.t_s - tm);
    }
    if (den <= 0.0) continue;
    const double rate = num / den;  // m/s, negative: closing
    const double h = kSonarHeadingDeg[i] * kPi / 180.0;
    const double mx = body.sonar_xy_m[i][0];
    const double my = body.sonar_xy_m[i][1];
    // a static point on the beam closes at the sonar's own speed along the beam (the robot's
    // forward speed, and the mount swung round by the turn); anything faster moves toward the robot
    const double excess = -rate - (speed * std::cos(h) + omega * (mx * std::sin(h) - my * std::cos(h)));
    // a flat static surface met at angle a from its normal closes faster than a point by tan(a) x
    // (the sonar's speed across the beam + range x turn rate), a within the echo limit
    const double across = std::abs(speed * std::sin(h)) + (rm + std::hypot(mx, my)) * turn_rate;
    if (excess <= config_.min_closing_m_s || excess <= config_.wall_ratio * across) continue;
    // constant bearing, decreasing range: relative to the robot it comes straight along the beam
    const double r = beam.back().range_m + config_.body_radius_m;
    const double qx = body.sonar_xy_m[i][0] + r * std::cos(h);
    const double qy = body.sonar_xy_m[i][1] + r * std::sin(h);
    const double lvx = rate * std::cos(h) + speed;  // over the ground, robot frame
    const double lvy = rate * std::sin(h);
    Mover m{pose.x_m + c * qx - s * qy, pose.y_m + s * qx + c * qy, c * lvx - s * lvy, s * lvx + c * lvy, sim_time_s};
    // the same body measured again: its velocity smoothed (one window's estimate moves with the
    // robot's own speed changes), its place the newest
    for (const Mover& o : movers_) {
      const double age = sim_time_s - o.t_s;
      if (std::hypot(o.x_m + o.vx_m_s * age - m.x_m, o.y_m + o.vy_m_s * age - m.y_m) > config_.merge_m) continue;
      m.vx_m_s = o.vx_m_s + config_.velocity_gain * (m.vx_m_s - o.vx_m_s);
      m.vy_m_s = o.vy_m_s + config_.velocity_gain * (m.vy_m_s - o.vy_m_s);
      break;
    }
    std::erase_if(movers_, [&](const Mover& o) {
      const double age = sim_time_s - o.t_s;
      return std::hypot(o.x_m + o.vx_m_s * age - m.x_m, o.y_m + o.vy_m_s * age - m.y_m) <= config_.merge_m;
    });
    movers_.push_back(m);
    ++detections_;
  }
}

std::vector<LocalMover> MoverWatch::movers(const Pose& pose) const {
  std::vector<LocalMover> out;
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  for (const Mover& m : movers_) {
    const double age = now_s_ - m.t_s;
    const double dx = m.x_m + m.vx_m_s * age - pose.x_m;
    const double dy = m.y_m + m.vy_m_s * age - pose.y_m;
    out.push_back({{c * dx + s * dy, -s * dx + c * dy}, c * m.vx_m_s + s * m.vy_m_s, -s * m.vx_m_s + c * m.vy_m_s});
  }
  return out;
}

void MoverWatch::forget_near(double x_m, double y_m, double radius_m) {
  std::erase_if(movers_, [&](const Mover& m) {
    const double age = now_s_ - m.t_s;
    return std::hypot(m.x_m + m.vx_m_s * age - x_m, m.y_m + m.vy_m_s * age - y_m) <= radius_m;
  });
}

double yield_speed(const std::vector<LocalMover>& movers, double planned_m_s, double min_speed_m_s,
                   double max_speed_m_s, const MoverConfig& config, int prefer) {
  if (movers.empty() || !std::isfinite(planned_m_s)) return planned_m_s;
  // how much room the nearest approach leaves over what each mover needs (negative: too near)
  auto margin = [&](double speed) {
    double worst = std::numeric_limits<double>::infinity();
    for (const LocalMover& m : movers) {
      const double wx = m.vx_m_s - speed;  // relative velocity: the robot drives along its x axis
      const double wy = m.vy_m_s;
      const double w2 = wx * wx + wy * wy;
      double t = 0.0;
      if (w2 > 1e-12) t = std::clamp(-(m.at.x_m * wx + m.at.y_m * wy) / w2, 0.0, config.horizon_s);
      const double nearest = std::hypot(m.at.x_m + wx * t, m.at.y_m + wy * t);
      const double need = std::min(config.clearance_m, std::hypot(m.at.x_m, m.at.y_m) - kNoCloserSlackM);
      worst = std::min(worst, nearest - need);
    }
    return worst;
  };
  if (margin(planned_m_s) >= 0.0) return planned_m_s;
  if (!(max_speed_m_s >= min_speed_m_s)) return planned_m_s;
  const double step = std::max(config.speed_step_m_s, 1e-3);
  double best = planned_m_s;
  double best_margin = margin(planned_m_s);
  bool best_safe = false;
  // from the fastest down: of two speeds equally near the planned one, forward wins (the sonars and
  // the camera look ahead; behind only memory does)
  const int n = static_cast<int>(std::floor((max_speed_m_s - min_speed_m_s) / step + 1e-9));
  for (int k = -1; k <= n; ++k) {
    const double v = k < 0 ? max_speed_m_s : max_speed_m_s - step * k;
    const double mv = margin(v);
    const bool safe = mv >= 0.0;
    const bool nearer = std::abs(v - planned_m_s) < std::abs(best - planned_m_s) - 1e-9;
    // on the side chosen before (ahead of the body or behind it), while one is safe there
    auto side_ok = [&](double x) { return prefer == 0 || (x - planned_m_s) * prefer > 0.0; };
    if (safe) {
      const bool switch_side = best_safe && side_ok(v) && !side_ok(best);
      if (!best_safe || switch_side || (nearer && (side_ok(v) || !side_ok(best)))) {
        best = v;
        best_safe = true;
      }
    } else if (!best_safe && (mv > best_margin + 1e-9 || (std::abs(mv - best_margin) <= 1e-9 && nearer))) {
      best = v;
      best_margin = mv;
    }
  }
  return best;
}

}  // namespace picket::robot
