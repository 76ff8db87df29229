#include "picket/monitor/process_metric.hpp"

#include <algorithm>
#include <cmath>

#include "picket/monitor/percentile.hpp"

namespace picket::monitor {
namespace {

nlohmann::json latency_json(const LatencyStats& l) {
  nlohmann::json o = {{"samples", l.samples}};
  if (std::isfinite(l.p50_ms)) o["p50"] = l.p50_ms;
  if (std::isfinite(l.p99_ms)) o["p99"] = l.p99_ms;
  if (std::isfinite(l.max_ms)) o["max"] = l.max_ms;
  return o;
}

}  // namespace

LatencyStats ProcessMetric::latency_of(const std::vector<double>& samples) {
  LatencyStats s;
  s.samples = samples.size();
  if (samples.empty()) return s;
  s.p50_ms = percentile(samples, 50.0);
  s.p99_ms = percentile(samples, 99.0);
  s.max_ms = *std::max_element(samples.begin(), samples.end());
  return s;
}

void ProcessMetric::add_truth(const TruthFrame& t) {
  ids_.add(t);
  for (const auto& r : t.robots) {
    latest_[r.robot_id] = r;
    if (r.session != 0) sessions_[r.robot_id].insert(r.session);
    if (r.watchdog_stopped) ++watchdog_frames_[r.robot_id];
    // one latency sample per answered frame (the sim repeats the last one until the next answer)
    if (r.frames_answered == 0 || !std::isfinite(r.last_latency_ms)) continue;
    const auto last = latency_last_frame_.find(r.robot_id);
    if (last != latency_last_frame_.end() && last->second == r.last_answered_frame) continue;
    latency_last_frame_[r.robot_id] = r.last_answered_frame;
    latency_samples_[r.robot_id].push_back(r.last_latency_ms);
  }
}

void ProcessMetric::add_claim(const ClaimSample& c) {
  ids_.add(c);
  ++claims_[c.robot_id];
  ++modes_[c.robot_id][c.mode];
  if (std::isfinite(c.decision_us)) decision_us_.push_back(c.decision_us);
}

RobotSummary ProcessMetric::robot(std::uint32_t id) const {
  RobotSummary r;
  if (const auto l = latency_samples_.find(id); l != latency_samples_.end()) r.latency = latency_of(l->second);
  if (const auto p = latest_.find(id); p != latest_.end()) {
    const RobotSample& s = p->second;
    r.process.online = s.online;
    r.process.frames_published = s.frames_published;
    r.process.frames_answered = s.frames_answered;
    r.process.frames_dropped = s.frames_published > s.frames_answered ? s.frames_published - s.frames_answered : 0;
    r.process.frames_late = s.frames_late;
    r.process.commands_rejected = s.commands_rejected;
    r.process.commands_clamped = s.commands_clamped;
  }
  if (const auto s = sessions_.find(id); s != sessions_.end()) r.process.sessions = s->second.size();
  if (const auto w = watchdog_frames_.find(id); w != watchdog_frames_.end()) r.process.watchdog_frames = w->second;
  if (const auto c = claims_.find(id); c != claims_.end()) r.claims = c->second;
  if (const auto m = modes_.find(id); m != modes_.end()) r.modes = m->second;
  return r;
}

void ProcessMetric::summarise(RunSummary& into) const {
  std::vector<double> all;
  for (const std::uint32_t id : ids_.ids()) {
    const RobotSummary r = robot(id);
    RobotSummary& out = into.robots[id];
    out.latency = r.latency;
    out.process = r.process;
    out.claims = r.claims;
    out.modes = r.modes;
    if (const auto l = latency_samples_.find(id); l != latency_samples_.end()) {
      all.insert(all.end(), l->second.begin(), l->second.end());
    }
  }
  into.latency = latency_of(all);
  into.decision_us = latency_of(decision_us_);
}

void ProcessMetric::to_json(nlohmann::json& out) const {
  RunSummary s;
  summarise(s);
  nlohmann::json lat = latency_json(s.latency);
  lat["robots"] = nlohmann::json::object();
  nlohmann::json dropped = nlohmann::json::object();
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& [id, r] : s.robots) {
    const std::string k = std::to_string(id);
    lat["robots"][k] = latency_json(r.latency);
    dropped[k] = r.process.frames_dropped;
    robots[k] = {{"online", r.process.online},
                 {"frames_published", r.process.frames_published},
                 {"frames_answered", r.process.frames_answered},
                 {"frames_dropped", r.process.frames_dropped},
                 {"frames_late", r.process.frames_late},
                 {"commands_rejected", r.process.commands_rejected},
                 {"commands_clamped", r.process.commands_clamped},
                 {"watchdog_frames", r.process.watchdog_frames},
                 {"sessions", r.process.sessions},
                 {"claims", r.claims},
                 {"modes", r.modes}};
  }
  out["latency_ms"] = lat;
  out["decision_us"] = latency_json(s.decision_us);
  out["frames_dropped"] = dropped;
  out["robots"] = robots;
}

}  // namespace picket::monitor
