#include "picket/monitor/follow_metric.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "picket/monitor/floor_geometry.hpp"
#include "picket/monitor/running_stat.hpp"

namespace picket::monitor {
namespace {

const BodySample* find_robot_body(const TruthFrame& t, std::uint32_t id) {
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kRobot && b.robot_id == id) return &b;
  }
  return nullptr;
}

const BodySample* find_body(const TruthFrame& t, const std::string& name) {
  for (const auto& b : t.bodies) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

// the value of a series at time t: its last sample at or before t (the first sample before it)
double value_at(const std::vector<double>& t_s, const std::vector<double>& v, double t) {
  if (t_s.empty()) return kNaN;
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const std::size_t i = it == t_s.begin() ? 0 : static_cast<std::size_t>(it - t_s.begin()) - 1;
  return v[i];
}

void put(nlohmann::json& o, const std::string& key, double v) {
  if (std::isfinite(v)) o[key] = v;
}

}  // namespace

FollowMetric::FollowMetric(const scenario::Scenario& sc, const FollowSettings& settings, RunSeries* series)
    : scenario_(sc), settings_(settings), series_(series) {
  for (const auto& i : sc.intruders) names_.push_back(i.name);
}

void FollowMetric::add_truth(const TruthFrame& t) {
  ids_.add(t);
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kIntruder && std::find(names_.begin(), names_.end(), b.name) == names_.end()) {
      names_.push_back(b.name);
    }
  }
}

void FollowMetric::add_matched_claim(const ClaimSample& c, const TruthFrame& t, const AttributedClaim& attributed) {
  // the body the claim means, by geometry against this frame's truth
  const std::string target_body = attributed.target ? *attributed.target : std::string();
  FollowPoint p;
  p.t_s = t.t_s;
  p.frame = c.frame;
  p.mode = c.mode;
  // an unattributed target keeps the claim's own word for the plots; without a body it has no true
  // distance, so it is credited nowhere
  p.target = target_body.empty() ? c.target : target_body;
  p.following = !c.target.empty() && (c.mode == "pursue" || c.mode == "stop");
  p.claimed_distance_m = c.target_distance_m;
  const BodySample* robot = find_robot_body(t, c.robot_id);
  const BodySample* target = target_body.empty() ? nullptr : find_body(t, target_body);
  if (robot != nullptr && target != nullptr) {
    p.centre_distance_m = std::hypot(target->x_m - robot->x_m, target->y_m - robot->y_m);
    Footprint body;
    body.shape = FootprintShape::kBox;
    body.x_m = target->x_m;
    body.y_m = target->y_m;
    body.yaw_rad = target->yaw_rad;
    // the body's own size (not that of the body named like the claim's colour class)
    body.half_x_m = 0.5 * scenario::kPioneerLength_m;
    body.half_y_m = 0.5 * scenario::kPioneerWidth_m;
    for (const auto& i : scenario_.intruders) {
      if (i.name != target_body) continue;
      body.half_x_m = 0.5 * i.length_m;
      body.half_y_m = 0.5 * i.width_m;
    }
    const double cam_x = robot->x_m + settings_.camera_forward_m * std::cos(robot->yaw_rad);
    const double cam_y = robot->y_m + settings_.camera_forward_m * std::sin(robot->yaw_rad);
    p.camera_gap_m = distance_to_footprint(body, cam_x, cam_y);
  }
  series_->robots[c.robot_id].follow.push_back(p);
}

FollowStats FollowMetric::stats_of(const RobotSeries& series) const {
  FollowStats f;
  RunningStat centre;
  RunningStat cam;
  RunningStat error;
  for (const auto& p : series.follow) {
    if (!p.following || !std::isfinite(p.centre_distance_m)) continue;
    ++f.samples;
    ++f.samples_by_target[p.target];
    centre.add(p.centre_distance_m);
    cam.add(p.camera_gap_m);
    if (std::isfinite(p.claimed_distance_m)) error.add(std::abs(p.claimed_distance_m - p.camera_gap_m));
  }
  f.mean_centre_m = centre.mean();
  f.min_centre_m = centre.min;
  f.max_centre_m = centre.max;
  f.mean_gap_m = cam.mean();
  f.min_gap_m = cam.min;
  f.max_gap_m = cam.max;
  f.mean_abs_estimate_error_m = error.mean();
  return f;
}

std::vector<FollowTable> FollowMetric::tables() const {
  std::vector<FollowTable> out;
  // per intruder, from when it starts moving, or else from when some robot first follows that body
  for (const auto& name : names_) {
    const auto b = series_->bodies.find(name);
    if (b == series_->bodies.end() || b->second.t_s.empty()) continue;
    const BodySeries& body = b->second;
    std::optional<double> start = body.moving_since_s;
    if (!start) {
      for (const auto& [id, series] : series_->robots) {
        for (const auto& p : series.follow) {
          if (!p.following || p.target != name || !std::isfinite(p.centre_distance_m)) continue;
          if (!start || p.t_s < *start) start = p.t_s;
        }
      }
    }
    if (!start) continue;
    FollowTable table;
    table.intruder = name;
    table.start_s = *start;
    const double path0 = value_at(body.t_s, body.path_m, *start);
    const double tolerance_s = 0.25 * settings_.table_step_s;
    std::set<std::uint32_t> followers;
    for (std::size_t k = 0; k < settings_.table_rows; ++k) {
      const double t = *start + static_cast<double>(k) * settings_.table_step_s;
      if (t > body.t_s.back() + 1e-9) break;
      FollowTableRow row;
      row.t_s = t;
      row.moved_m = value_at(body.t_s, body.path_m, t) - path0;
      for (const auto& [id, series] : series_->robots) {
        const FollowPoint* best = nullptr;
        for (const auto& p : series.follow) {
          if (!p.following || p.target != name || !std::isfinite(p.centre_distance_m)) continue;
          if (std::abs(p.t_s - t) > tolerance_s) continue;
          if (best == nullptr || std::abs(p.t_s - t) < std::abs(best->t_s - t)) best = &p;
        }
        if (best == nullptr) continue;
        row.gap_m[id] = best->camera_gap_m;
        row.centre_m[id] = best->centre_distance_m;
        followers.insert(id);
      }
      table.rows.push_back(std::move(row));
    }
    if (followers.empty()) continue;
    table.robots.assign(followers.begin(), followers.end());
    out.push_back(std::move(table));
  }
  return out;
}

void FollowMetric::summarise(RunSummary& into) const {
  for (const auto& [id, s] : series_->robots) into.robots[id].follow = stats_of(s);
  into.follow_tables = tables();
}

void FollowMetric::to_json(nlohmann::json& out) const {
  nlohmann::json follow = nlohmann::json::object();
  for (const std::uint32_t id : ids_.ids()) {
    const auto s = series_->robots.find(id);
    const FollowStats f = s == series_->robots.end() ? FollowStats{} : stats_of(s->second);
    nlohmann::json o = {{"samples", f.samples}, {"by_target", f.samples_by_target}};
    put(o, "mean_gap_m", f.mean_gap_m);
    put(o, "min_gap_m", f.min_gap_m);
    put(o, "max_gap_m", f.max_gap_m);
    put(o, "mean_centre_m", f.mean_centre_m);
    put(o, "min_centre_m", f.min_centre_m);
    put(o, "max_centre_m", f.max_centre_m);
    put(o, "mean_abs_estimate_error_m", f.mean_abs_estimate_error_m);
    follow[std::to_string(id)] = o;
  }
  out["follow"] = follow;
  nlohmann::json tables_json = nlohmann::json::array();
  for (const auto& t : tables()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : t.rows) {
      nlohmann::json gap = nlohmann::json::object();
      nlohmann::json centre = nlohmann::json::object();
      for (const auto& [id, d] : row.gap_m) put(gap, std::to_string(id), d);
      for (const auto& [id, d] : row.centre_m) put(centre, std::to_string(id), d);
      rows.push_back({{"t_s", row.t_s}, {"moved_m", row.moved_m}, {"gap_m", gap}, {"centre_m", centre}});
    }
    tables_json.push_back(
        {{"intruder", t.intruder}, {"start_s", t.start_s}, {"robots", t.robots}, {"rows", rows}});
  }
  out["follow_tables"] = tables_json;
}

}  // namespace picket::monitor
