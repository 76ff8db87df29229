#include "picket/monitor/claim_count_metric.hpp"

#include <algorithm>
#include <iterator>

namespace picket::monitor {

namespace {

// whether `seq` lies in one of the ranges [first, end)
bool covered(const std::map<std::uint64_t, std::uint64_t>& ranges, std::uint64_t seq) {
  auto it = ranges.upper_bound(seq);
  if (it == ranges.begin()) return false;
  --it;
  return seq < it->second;
}

// adds `seq` (not covered) to the ranges, merging neighbours: a run without losses stays one range
void insert(std::map<std::uint64_t, std::uint64_t>& ranges, std::uint64_t seq) {
  auto next = ranges.lower_bound(seq + 1);  // the first range starting after seq
  std::uint64_t first = seq;
  std::uint64_t end = seq + 1;
  if (next != ranges.begin()) {
    auto prev = std::prev(next);
    if (prev->second == seq) {  // seq extends the range before it
      first = prev->first;
      ranges.erase(prev);
    }
  }
  if (next != ranges.end() && next->first == end) {  // and joins the one after it
    end = next->second;
    ranges.erase(next);
  }
  ranges[first] = end;
}

}  // namespace

bool ClaimCountMetric::seen(const ClaimSample& c) const {
  const auto r = sessions_.find(c.robot_id);
  if (r == sessions_.end()) return false;
  const auto s = r->second.find(c.session);
  return s != r->second.end() && covered(s->second.seqs, c.seq);
}

void ClaimCountMetric::add_claim(const ClaimSample& c) {
  Session& s = sessions_[c.robot_id][c.session];
  if (covered(s.seqs, c.seq)) {  // the same claim again
    ++duplicates_;
    return;
  }
  insert(s.seqs, c.seq);
  // counts grow within a session: the largest seen is the newest (claims may arrive out of order)
  for (const auto& [reason, n] : c.robot_refused) {
    if (n == 0) continue;
    std::uint64_t& k = s.robot_refused[reason];
    k = std::max(k, n);
  }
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

std::map<std::uint32_t, std::map<std::string, std::uint64_t>> ClaimCountMetric::refused_by_robots() const {
  std::map<std::uint32_t, std::map<std::string, std::uint64_t>> out;
  for (const auto& [id, sessions] : sessions_) {
    for (const auto& [session, s] : sessions) {
      for (const auto& [reason, n] : s.robot_refused) out[id][reason] += n;
    }
  }
  return out;
}

std::map<std::string, std::uint64_t> ClaimCountMetric::refused_by_robots_by_reason() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [id, reasons] : refused_by_robots()) {
    for (const auto& [reason, n] : reasons) out[reason] += n;
  }
  return out;
}

std::uint64_t ClaimCountMetric::refused_by_robots_total() const {
  std::uint64_t n = 0;
  for (const auto& [reason, k] : refused_by_robots_by_reason()) n += k;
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
  // what the robots refused themselves (their own counts, carried in their claims)
  nlohmann::json by_robots = {{"total", refused_by_robots_total()}, {"by_reason", refused_by_robots_by_reason()},
                              {"by_robot", nlohmann::json::object()}};
  for (const auto& [id, reasons] : refused_by_robots()) by_robots["by_robot"][std::to_string(id)] = reasons;
  out["claims"] = {{"published", t.published}, {"received", t.received}, {"missed", t.missed()},
                   {"duplicates", duplicates_}, {"robots", robots}, {"refused", refused},
                   {"refused_by_robots", by_robots}};
}

}  // namespace picket::monitor
