#include "picket/monitor/claim_count_metric.hpp"

#include <algorithm>

namespace picket::monitor {

void ClaimCountMetric::add_claim(const ClaimSample& c) {
  Session& s = sessions_[c.robot_id][c.session];
  if (s.any && s.last_seq == c.seq) return;  // the same claim twice (a re-sent history sample)
  s.any = true;
  s.last_seq = c.seq;
  s.next_seq = std::max(s.next_seq, c.seq + 1);
  ++s.received;
}

void ClaimCountMetric::add_refused(std::uint32_t robot_id, const std::string& reason) {
  ++refused_by_reason_[reason];
  ++refused_by_robot_[robot_id];
}

std::map<std::uint32_t, ClaimCounts> ClaimCountMetric::per_robot() const {
  std::map<std::uint32_t, ClaimCounts> out;
  for (const auto& [id, sessions] : sessions_) {
    ClaimCounts& c = out[id];
    for (const auto& [session, s] : sessions) {
      c.published += s.next_seq;
      c.received += s.received;
    }
  }
  return out;
}

ClaimCounts ClaimCountMetric::total() const {
  ClaimCounts t;
  for (const auto& [id, c] : per_robot()) {
    t.published += c.published;
    t.received += c.received;
  }
  return t;
}

std::uint64_t ClaimCountMetric::refused_total() const {
  std::uint64_t n = 0;
  for (const auto& [reason, k] : refused_by_reason_) n += k;
  return n;
}

void ClaimCountMetric::to_json(nlohmann::json& out) const {
  const ClaimCounts t = total();
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& [id, c] : per_robot()) {
    robots[std::to_string(id)] = {{"published", c.published}, {"received", c.received}, {"missed", c.missed()}};
  }
  nlohmann::json refused = {{"total", refused_total()}, {"by_reason", refused_by_reason_},
                            {"by_robot", nlohmann::json::object()}};
  for (const auto& [id, n] : refused_by_robot_) refused["by_robot"][std::to_string(id)] = n;
  out["claims"] = {{"published", t.published}, {"received", t.received}, {"missed", t.missed()},
                   {"robots", robots}, {"refused", refused}};
}

}  // namespace picket::monitor
