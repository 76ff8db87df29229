// which process drives which robot body: spawn, take-over, duplicate refusal, offline (pure logic)
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace picket::sim {

// what a presence sample from fleet/robots carries that matters here
struct PresenceInfo {
  std::uint32_t robot_id{0};           // robot the process drives
  std::uint64_t session{0};            // random per process start
  std::uint64_t publication_handle{0}; // the writer that sent it (identifies the live process)
};

enum class PresenceVerdict {
  kNewRobot,          // no body yet: spawn one
  kTakeOver,          // a body without a live process: this process takes it over
  kRefreshed,         // the current owner again: nothing to do
  kDuplicateRefused,  // another live process already owns the id: refuse (once per session)
  kAlreadyRefused,    // a session refused before: stay silent
};

// the registry's view of one robot id
struct RobotRecord {
  std::uint32_t robot_id{0};           // id
  bool online{false};                  // a live process owns it
  bool has_body{false};                // a body exists in the world
  std::uint64_t session{0};            // owner's session (last owner when offline)
  std::uint64_t publication_handle{0}; // owner's presence writer
};

class FleetRegistry {
 public:
  // Decides what a presence sample means and updates the records (a refusal changes nothing).
  PresenceVerdict on_presence(const PresenceInfo& presence);
  // Records that the robot's body now exists (after a successful spawn).
  void set_body(std::uint32_t robot_id);
  // Forgets an owner whose spawn failed, so a later announcement may try again.
  void drop(std::uint32_t robot_id);
  // Given the presence writers still matched, marks robots whose owner is gone as offline and
  // returns their ids (each id once, when it goes offline).
  std::vector<std::uint32_t> on_live_writers(const std::vector<std::uint64_t>& live_handles);
  // The record for an id, if any process ever announced it.
  const RobotRecord* find(std::uint32_t robot_id) const;
  // Ids of robots with a live owner and a body, ascending.
  std::vector<std::uint32_t> online_ids() const;
  // Every record, ascending by id.
  const std::map<std::uint32_t, RobotRecord>& records() const { return records_; }

 private:
  std::map<std::uint32_t, RobotRecord> records_;
  std::set<std::uint64_t> refused_sessions_;
};

}  // namespace picket::sim
