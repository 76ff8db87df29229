#include "picket/monitor/clearance_metric.hpp"

#include <cmath>
#include <limits>

namespace picket::monitor {

ClearanceMetric::ClearanceMetric(const FloorMap& floor, double footprint_radius_m, RunSeries* series)
    : floor_(floor), radius_m_(footprint_radius_m), series_(series) {}

void ClearanceMetric::add_truth(const TruthFrame& t) {
  ids_.add(t);
  // moving obstacles where the truth puts them now
  std::vector<Footprint> moving;
  for (const auto& f : floor_.moving_bodies) {
    for (const auto& b : t.bodies) {
      if (b.name != f.name) continue;
      Footprint now = f;
      now.x_m = b.x_m;
      now.y_m = b.y_m;
      now.yaw_rad = b.yaw_rad;
      moving.push_back(std::move(now));
      break;
    }
  }
  const double r = radius_m_;
  for (const auto& robot : t.bodies) {
    if (robot.kind != BodyKind::kRobot) continue;
    double best = std::numeric_limits<double>::infinity();
    std::string nearest;
    auto consider = [&](double d, const std::string& name) {
      if (d < best) {
        best = d;
        nearest = name;
      }
    };
    for (const auto& f : floor_.static_bodies) consider(distance_to_footprint(f, robot.x_m, robot.y_m) - r, f.name);
    for (const auto& f : moving) consider(distance_to_footprint(f, robot.x_m, robot.y_m) - r, f.name);
    for (const auto& other : t.bodies) {
      if (other.kind != BodyKind::kRobot || other.robot_id == robot.robot_id) continue;
      consider(std::hypot(other.x_m - robot.x_m, other.y_m - robot.y_m) - 2.0 * r, other.name);
    }
    series_->robots[robot.robot_id].clearance_m.push_back(std::isfinite(best) ? best : kNaN);
    auto& c = clearance_[robot.robot_id];
    if (best < c.min_m) {
      c.min_m = best;
      c.nearest = nearest;
      c.at_s = t.t_s;
    }
  }
}

void ClearanceMetric::summarise(RunSummary& into) const {
  for (const auto& [id, c] : clearance_) into.robots[id].clearance = c;
}

void ClearanceMetric::to_json(nlohmann::json& out) const {
  nlohmann::json all = nlohmann::json::object();
  for (const std::uint32_t id : ids_.ids()) {
    nlohmann::json cl = nlohmann::json::object();
    if (const auto it = clearance_.find(id); it != clearance_.end() && std::isfinite(it->second.min_m)) {
      cl["min_m"] = it->second.min_m;
      cl["nearest"] = it->second.nearest;
      if (std::isfinite(it->second.at_s)) cl["at_s"] = it->second.at_s;
    }
    all[std::to_string(id)] = cl;
  }
  out["min_clearance_m"] = all;
}

}  // namespace picket::monitor
