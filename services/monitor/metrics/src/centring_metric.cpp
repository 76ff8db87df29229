#include "picket/monitor/centring_metric.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "picket/monitor/running_stat.hpp"

namespace picket::monitor {

CentringMetric::CentringMetric(const FloorMap& floor, double passage_range_m, RunSeries* series)
    : floor_(floor), range_m_(passage_range_m), series_(series) {}

void CentringMetric::add_truth(const TruthFrame& t) {
  ids_.add(t);
  const double half_pi = 0.5 * std::numbers::pi;
  for (const auto& robot : t.bodies) {
    if (robot.kind != BodyKind::kRobot) continue;
    // the nearest static surface square to the heading on each side
    std::optional<double> left;
    std::optional<double> right;
    for (const auto& f : floor_.static_bodies) {
      const auto l = ray_distance(f, robot.x_m, robot.y_m, robot.yaw_rad + half_pi, range_m_);
      if (l && (!left || *l < *left)) left = l;
      const auto rr = ray_distance(f, robot.x_m, robot.y_m, robot.yaw_rad - half_pi, range_m_);
      if (rr && (!right || *rr < *right)) right = rr;
    }
    if (left && right) {
      auto& s = series_->robots[robot.robot_id];
      s.passage_t_s.push_back(t.t_s);
      s.left_m.push_back(*left);
      s.right_m.push_back(*right);
    }
  }
}

CentringStats CentringMetric::stats_of(const RobotSeries& series) {
  CentringStats c;
  RunningStat offset;
  RunningStat gap;
  for (std::size_t i = 0; i < series.passage_t_s.size(); ++i) {
    offset.add(std::abs(series.left_m[i] - series.right_m[i]) / 2.0);
    gap.add(series.left_m[i] + series.right_m[i]);
  }
  c.samples = series.passage_t_s.size();
  if (!series.passage_t_s.empty()) {
    c.first_s = series.passage_t_s.front();
    c.last_s = series.passage_t_s.back();
  }
  c.mean_abs_offset_m = offset.mean();
  c.max_abs_offset_m = offset.max;
  c.mean_gap_m = gap.mean();
  c.min_gap_m = gap.min;
  c.max_gap_m = gap.max;
  return c;
}

void CentringMetric::summarise(RunSummary& into) const {
  for (const auto& [id, s] : series_->robots) into.robots[id].centring = stats_of(s);
}

void CentringMetric::to_json(nlohmann::json& out) const {
  auto put = [](nlohmann::json& o, const char* key, double v) {
    if (std::isfinite(v)) o[key] = v;
  };
  nlohmann::json all = nlohmann::json::object();
  for (const std::uint32_t id : ids_.ids()) {
    const auto s = series_->robots.find(id);
    const CentringStats c = s == series_->robots.end() ? CentringStats{} : stats_of(s->second);
    nlohmann::json o = {{"samples", c.samples}};
    put(o, "first_s", c.first_s);
    put(o, "last_s", c.last_s);
    put(o, "mean_abs_offset_m", c.mean_abs_offset_m);
    put(o, "max_abs_offset_m", c.max_abs_offset_m);
    put(o, "mean_gap_m", c.mean_gap_m);
    put(o, "min_gap_m", c.min_gap_m);
    put(o, "max_gap_m", c.max_gap_m);
    all[std::to_string(id)] = o;
  }
  out["centering"] = all;
}

}  // namespace picket::monitor
