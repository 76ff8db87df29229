#include "picket/monitor/stuck_metric.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace picket::monitor {

StuckMetric::StuckMetric(const StuckSettings& settings,
                         std::function<std::size_t(const std::string&, const std::string&)> classify,
                         std::vector<std::string> type_names)
    : settings_(settings),
      classify_(std::move(classify)),
      type_names_(std::move(type_names)),
      contact_s_(type_names_.size(), 0.0) {}

void StuckMetric::add_claim(const ClaimSample& c) {
  auto& latest = latest_[c.robot_id];
  if (latest.session != c.session || c.frame >= latest.frame || latest.mode.empty()) latest = c;
}

void StuckMetric::add_truth(const TruthFrame& t) {
  const double dt = last_t_s_ ? std::max(t.t_s - *last_t_s_, 0.0) : 0.0;
  last_t_s_ = t.t_s;
  // contact time: every distinct touching pair adds the frame's duration to its type
  std::set<std::pair<std::string, std::string>> pairs;
  for (const auto& c : t.contacts) {
    if (c.a.empty() || c.b.empty() || c.a == c.b) continue;
    pairs.insert(c.a < c.b ? std::make_pair(c.a, c.b) : std::make_pair(c.b, c.a));
  }
  for (const auto& [a, b] : pairs) {
    const std::size_t type = classify_(a, b);
    if (type < contact_s_.size()) contact_s_[type] += dt;
  }

  std::set<std::uint32_t> offline;
  for (const auto& r : t.robots) {
    if (!r.online) offline.insert(r.robot_id);
  }
  for (const auto& b : t.bodies) {
    if (b.kind != BodyKind::kRobot) continue;
    const auto c = latest_.find(b.robot_id);
    const bool standoff = c != latest_.end() && c->second.mode == "stop" && !c->second.target.empty();
    Track& track = tracks_[b.robot_id];
    track.window.push_back({t.t_s, b.x_m, b.y_m, standoff || offline.contains(b.robot_id)});
    while (track.window.size() > 1 && t.t_s - track.window[1].t_s >= settings_.window_s) track.window.pop_front();
    RobotStuck& r = robots_[b.robot_id];
    bool wedged = false;
    if (t.t_s - track.window.front().t_s >= settings_.window_s - 1e-9) {
      double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
      bool excused = false;
      for (const auto& s : track.window) {
        min_x = std::min(min_x, s.x_m);
        max_x = std::max(max_x, s.x_m);
        min_y = std::min(min_y, s.y_m);
        max_y = std::max(max_y, s.y_m);
        excused = excused || s.excused;
      }
      wedged = !excused && std::hypot(max_x - min_x, max_y - min_y) < settings_.min_motion_m;
    }
    if (wedged) {
      // the whole window counts, once: from where counting stopped (or the window's start) to now
      const double from = std::max(track.counted_until_s, track.window.front().t_s);
      r.wedged_s += std::max(t.t_s - from, 0.0);
      track.counted_until_s = t.t_s;
      if (!track.wedged) {
        ++r.episodes;
        if (!std::isfinite(r.first_wedged_s)) r.first_wedged_s = track.window.front().t_s;
      }
    }
    if (wedged != track.wedged || !series_.contains(b.robot_id)) {
      series_[b.robot_id].push_back({wedged ? track.window.front().t_s : t.t_s, wedged ? 1.0 : 0.0});
    }
    track.wedged = wedged;
  }
}

std::size_t StuckMetric::wedged_robots() const {
  return static_cast<std::size_t>(
      std::count_if(robots_.begin(), robots_.end(), [](const auto& r) { return r.second.wedged_s > 0.0; }));
}

void StuckMetric::to_json(nlohmann::json& out) const {
  nlohmann::json robots = nlohmann::json::object();
  double total = 0.0;
  for (const auto& [id, r] : robots_) {
    nlohmann::json o = {{"wedged_s", r.wedged_s}, {"episodes", r.episodes}};
    if (std::isfinite(r.first_wedged_s)) o["first_wedged_s"] = r.first_wedged_s;
    robots[std::to_string(id)] = o;
    total += r.wedged_s;
  }
  nlohmann::json contact = nlohmann::json::object();
  for (std::size_t i = 0; i < type_names_.size(); ++i) contact[type_names_[i]] = contact_s_[i];
  out["collisions"]["contact_s"] = contact;
  out["stuck"] = {{"window_s", settings_.window_s}, {"min_motion_m", settings_.min_motion_m},
                  {"wedged_robots", wedged_robots()}, {"wedged_s_total", total}, {"robots", robots}};
}

}  // namespace picket::monitor
