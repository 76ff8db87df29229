// what the server does with fleet/robots (pure logic over the fleet registry): the announcements taken
// together are handled in robot-id order, each gets the registry's verdict turned into an action and the
// text of the event it causes
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "picket/scenario/scenario.hpp"
#include "picket/sim/fleet_registry.hpp"

namespace picket::sim {

// one presence sample as read, with the identity of the writer that sent it
struct Announcement {
  PresenceInfo info;                     // robot id, session, writer and participant
  std::uint32_t pid{0};                  // the process's pid (shown in events)
  std::optional<scenario::Pose2> asked;  // the spawn pose it asks for, if any
  std::string writer_text;               // the writer's GUID as text (shown in a refusal)
};

// Sorts announcements by robot id, one id's in arrival order: robots announced together spawn in the
// same order every run (determinism).
void in_robot_order(std::vector<Announcement>& announced);

// what one announcement asks of the server
enum class PresenceAction {
  kSpawn,     // a new robot: plan and place its body (the spawn's own event says how that went)
  kTakeOver,  // a process took an orphaned body over: clear its watchdog, say so
  kRefuse,    // a second process for an owned id: say so (the registry refused it)
  kNone,      // the owner again, or a writer refused before: nothing
};

struct PresenceStep {
  PresenceAction action{PresenceAction::kNone};
  std::string detail;  // the event's text, for kTakeOver and kRefuse
};

// Runs one announcement through `registry` (which records it) and says what the server must do.
PresenceStep on_announcement(FleetRegistry& registry, const Announcement& announced);

// the text of the event of a robot whose process is gone
std::string_view offline_text();

}  // namespace picket::sim
