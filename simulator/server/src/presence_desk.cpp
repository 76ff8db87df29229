#include "picket/sim/presence_desk.hpp"

#include <algorithm>

namespace picket::sim {

void in_robot_order(std::vector<Announcement>& announced) {
  std::stable_sort(announced.begin(), announced.end(), [](const Announcement& a, const Announcement& b) {
    return a.info.robot_id < b.info.robot_id;
  });
}

PresenceStep on_announcement(FleetRegistry& registry, const Announcement& a) {
  const std::uint32_t id = a.info.robot_id;
  switch (registry.on_presence(a.info)) {
    case PresenceVerdict::kNewRobot: return {PresenceAction::kSpawn, {}};
    case PresenceVerdict::kTakeOver:
      return {PresenceAction::kTakeOver, "pid " + std::to_string(a.pid) + " took the body over"};
    case PresenceVerdict::kDuplicateRefused:
      return {PresenceAction::kRefuse, "robot " + std::to_string(id) +
                                           " is already driven by a live process (session " +
                                           std::to_string(registry.find(id)->session) + "); pid " +
                                           std::to_string(a.pid) + " refused (writer " + a.writer_text + ")"};
    case PresenceVerdict::kRefreshed:
    case PresenceVerdict::kAlreadyRefused: break;
  }
  return {PresenceAction::kNone, {}};
}

std::string_view offline_text() { return "process gone (liveliness lost); body stopped and left in place"; }

}  // namespace picket::sim
