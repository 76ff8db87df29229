// which process drives which robot body: spawn, take-over, duplicate refusal, offline (pure logic).
// A process is known by the DDS identity of its presence writer (GUID), never by a number it sends.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace picket::sim {

// a DDS GUID as 16 bytes (the wire library's wire::Guid is the same type)
using Guid = std::array<std::uint8_t, 16>;

// what a presence sample from fleet/robots carries that matters here
struct PresenceInfo {
  std::uint32_t robot_id{0};  // robot the process drives
  std::uint64_t session{0};   // random per process start (shown in events; not a credential)
  Guid writer{};              // the presence writer that sent it
  Guid participant{};         // the participant that owns that writer (the process)
};

enum class PresenceVerdict {
  kNewRobot,          // no body yet: spawn one
  kTakeOver,          // a body without a live process: this process takes it over
  kRefreshed,         // the current owner's writer again: nothing to do
  kDuplicateRefused,  // another writer while the id is owned: refuse (once per writer), whatever session
  kAlreadyRefused,    // a writer refused before: stay silent (counted)
};

// the registry's view of one robot id
struct RobotRecord {
  std::uint32_t robot_id{0};           // id
  bool online{false};                  // a live process owns it
  bool has_body{false};                // a body exists in the world
  std::uint64_t session{0};            // owner's session (last owner when offline)
  Guid owner_writer{};                 // owner's presence writer
  Guid owner_participant{};            // owner's participant: the only one whose wheel commands count
  std::uint32_t presence_refused{0};   // presence samples for this id refused from other writers
};

class FleetRegistry {
 public:
  // Decides what a presence sample means and updates the records (a refusal only counts).
  PresenceVerdict on_presence(const PresenceInfo& presence);
  // Records that the robot's body now exists (after a successful spawn).
  void set_body(std::uint32_t robot_id);
  // Forgets an owner whose spawn failed, so a later announcement may try again.
  void drop(std::uint32_t robot_id);
  // Given the presence writers still matched, marks robots whose owner's writer is gone as offline and
  // returns their ids (each id once, when it goes offline).
  std::vector<std::uint32_t> on_live_writers(const std::vector<Guid>& live_writers);
  // The record for an id, if any process ever announced it.
  const RobotRecord* find(std::uint32_t robot_id) const;
  // Ids of robots with a live owner and a body, ascending.
  std::vector<std::uint32_t> online_ids() const;
  // Every record, ascending by id.
  const std::map<std::uint32_t, RobotRecord>& records() const { return records_; }

 private:
  std::map<std::uint32_t, RobotRecord> records_;
  std::set<Guid> refused_writers_;
};

}  // namespace picket::sim
