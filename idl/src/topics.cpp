#include "picket/wire/topics.hpp"

namespace picket::wire {

std::string sonar_topic(std::uint32_t robot_id) { return "robot/" + std::to_string(robot_id) + "/sonar"; }
std::string rgbd_topic(std::uint32_t robot_id) { return "robot/" + std::to_string(robot_id) + "/rgbd"; }
std::string wheels_topic(std::uint32_t robot_id) { return "robot/" + std::to_string(robot_id) + "/wheels"; }
std::string intruder_wheels_topic(std::string_view intruder) {
  return "intruder/" + std::string(intruder) + "/wheels";
}

std::string event_kind_name(picket_msg_EventKind kind) {
  switch (kind) {
    case picket_msg_EVENT_SIM_STARTED: return "sim_started";
    case picket_msg_EVENT_SIM_STOPPING: return "sim_stopping";
    case picket_msg_EVENT_SPAWNED: return "spawned";
    case picket_msg_EVENT_TAKEN_OVER: return "taken_over";
    case picket_msg_EVENT_OFFLINE: return "offline";
    case picket_msg_EVENT_DUPLICATE_REFUSED: return "duplicate_refused";
    case picket_msg_EVENT_SPAWN_FAILED: return "spawn_failed";
    case picket_msg_EVENT_COLLISION: return "collision";
    case picket_msg_EVENT_COMMAND_REJECTED: return "command_rejected";
    case picket_msg_EVENT_COMMAND_CLAMPED: return "command_clamped";
    case picket_msg_EVENT_WATCHDOG_STOP: return "watchdog_stop";
    case picket_msg_EVENT_WATCHDOG_RESUME: return "watchdog_resume";
    case picket_msg_EVENT_LATE: return "late";
    case picket_msg_EVENT_OVERRIDE: return "override";
    case picket_msg_EVENT_HEALTH: return "health";
    case picket_msg_EVENT_COMMAND_FOREIGN: return "command_foreign";
    case picket_msg_EVENT_FAULT: return "fault";
  }
  return "unknown_" + std::to_string(static_cast<int>(kind));
}

std::string claim_mode_name(picket_msg_ClaimMode mode) {
  switch (mode) {
    case picket_msg_MODE_NAVIGATE: return "navigate";
    case picket_msg_MODE_PURSUE: return "pursue";
    case picket_msg_MODE_SEARCH: return "search";
    case picket_msg_MODE_STOP: return "stop";
    case picket_msg_MODE_ESCAPE: return "escape";
    case picket_msg_MODE_FAILSAFE: return "failsafe";
  }
  return "unknown_" + std::to_string(static_cast<int>(mode));
}

}  // namespace picket::wire

// sensors.idl spells the RGB bound out (recording readers take no expressions there): it must stay 3 per pixel
static_assert(picket_msg_MAX_CAMERA_COLOR_BYTES == 3 * picket_msg_MAX_CAMERA_PIXELS,
              "sensors.idl: MAX_CAMERA_COLOR_BYTES must be 3 * MAX_CAMERA_PIXELS");
