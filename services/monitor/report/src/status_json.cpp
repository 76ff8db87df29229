#include "picket/monitor/status_json.hpp"

#include <cmath>
#include <set>
#include <string>

namespace picket::monitor {

nlohmann::json status_json(const RunMetrics& m, const std::map<std::uint32_t, double>& claim_age_s,
                           double written_unix, bool finished, const nlohmann::json& writes) {
  nlohmann::json out = {{"written_unix", written_unix}, {"frames", m.frames()}, {"finished", finished}};
  auto put = [](nlohmann::json& o, const char* key, double v) {
    if (std::isfinite(v)) o[key] = v;
  };
  put(out, "sim_time_s", m.sim_time_s());
  put(out, "rtf", m.rtf());
  // so far, over the frames settled (a few frames behind the newest, when their claims are in): what robots
  // detected and followed, beside what their cameras merely showed
  const CoverageSummary cov = m.coverage().summary();
  nlohmann::json coverage = {{"frames", cov.frames}};
  put(coverage, "in_view", cov.mean_in_view());
  put(coverage, "detected", cov.mean_detected());
  put(coverage, "followed", cov.mean_followed());
  put(coverage, "all_followed", cov.all_followed());
  out["coverage"] = coverage;
  std::set<std::uint32_t> ids;
  for (const auto& [id, r] : m.latest_robots()) ids.insert(id);
  for (const auto& [id, c] : m.latest_claims()) ids.insert(id);
  nlohmann::json robots = nlohmann::json::object();
  const auto robot_refused = m.claim_counts().refused_by_robots();
  for (const std::uint32_t id : ids) {
    nlohmann::json r = nlohmann::json::object();
    // what this robot refused itself (frames, events, teammates' claims not from their owner), by reason
    if (const auto rr = robot_refused.find(id); rr != robot_refused.end()) r["refused"] = rr->second;
    if (const auto s = m.latest_robots().find(id); s != m.latest_robots().end()) {
      r["online"] = s->second.online;
      r["frames_answered"] = s->second.frames_answered;
      put(r, "latency_ms", s->second.last_latency_ms);
    } else {
      r["online"] = false;
    }
    if (const auto c = m.latest_claims().find(id); c != m.latest_claims().end()) {
      r["mode"] = c->second.mode;
      r["target"] = c->second.target;
    }
    if (const auto a = claim_age_s.find(id); a != claim_age_s.end()) put(r, "last_frame_age_s", a->second);
    robots[std::to_string(id)] = r;
  }
  out["robots"] = robots;
  out["refused_by_robots"] = m.claim_counts().refused_by_robots_total();
  if (!writes.is_null()) out["writes"] = writes;
  return out;
}

}  // namespace picket::monitor
