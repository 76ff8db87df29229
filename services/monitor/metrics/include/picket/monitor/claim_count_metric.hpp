// claims published (from each session's sequence numbers) against claims received, per robot, and
// the claims refused (forged or out of bounds) per reason; and what the robots themselves refused
// (frames, events and teammates' claims not from their owner), as their credited claims report it
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "picket/monitor/metric.hpp"

namespace picket::monitor {

struct ClaimCounts {
  std::uint64_t published{0};  // sum over sessions of (highest seq + 1)
  std::uint64_t received{0};   // distinct claims received
  std::uint64_t missed() const { return published > received ? published - received : 0; }
};

class ClaimCountMetric : public Metric {
 public:
  void add_claim(const ClaimSample& claim) override;
  // Whether this claim (robot, session, seq) was received before: DDS hands a transient-local claim over
  // again when a participant is rediscovered (a lease that ran out under load); add_claim counts such a
  // claim as a duplicate, not as received (it would hide a missed one), and RunMetrics hands it to no
  // other metric.
  bool seen(const ClaimSample& claim) const;
  std::uint64_t duplicates() const { return duplicates_; }
  // Counts one claim the monitor refused to credit, by reason ("not_owner", "too_many_sightings", ...).
  void add_refused(std::uint32_t robot_id, const std::string& reason);
  void to_json(nlohmann::json& out) const override;

  // per robot
  std::map<std::uint32_t, ClaimCounts> per_robot() const;
  // over all robots
  ClaimCounts total() const;
  // refused claims: reason -> count, and robot id -> count
  const std::map<std::string, std::uint64_t>& refused_by_reason() const { return refused_by_reason_; }
  const std::map<std::uint32_t, std::uint64_t>& refused_by_robot() const { return refused_by_robot_; }
  std::uint64_t refused_total() const;
  // what each robot refused itself (summed over its sessions, each session's newest count): robot id ->
  // reason -> count, only reasons with a non-zero count
  std::map<std::uint32_t, std::map<std::string, std::uint64_t>> refused_by_robots() const;
  // the same summed over robots, per reason, and in all
  std::map<std::string, std::uint64_t> refused_by_robots_by_reason() const;
  std::uint64_t refused_by_robots_total() const;

 private:
  struct Session {
    std::uint64_t next_seq{0};  // highest seq seen + 1
    std::uint64_t received{0};  // distinct claims received
    std::map<std::uint64_t, std::uint64_t> seqs;  // the seq numbers received, as ranges [first, end)
    std::map<std::string, std::uint64_t> robot_refused;  // the newest (largest) count per reason
  };
  std::map<std::uint32_t, std::map<std::uint64_t, Session>> sessions_;  // robot -> session -> counts
  std::map<std::string, std::uint64_t> refused_by_reason_;
  std::map<std::uint32_t, std::uint64_t> refused_by_robot_;
  std::uint64_t duplicates_{0};
};

}  // namespace picket::monitor
