// topic names and the type descriptor of each generated type
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "control.h"
#include "fleet.h"
#include "sensors.h"
#include "sim.h"

namespace picket::wire {

inline constexpr std::string_view kFleetRobotsTopic = "fleet/robots";
// teammates' coordination: each robot's claim on every few frames and at once when it changes (robots read it)
inline constexpr std::string_view kFleetClaimsTopic = "fleet/claims";
// the same claims, one per frame decided: the record of every decision (the monitor, recorder and probe
// read it; robots do not, so its cost grows with the fleet, not with its square)
inline constexpr std::string_view kFleetTelemetryTopic = "fleet/telemetry";
inline constexpr std::string_view kSimTruthTopic = "sim/truth";
inline constexpr std::string_view kSimEventsTopic = "sim/events";

// "robot/<id>/sonar"
std::string sonar_topic(std::uint32_t robot_id);
// "robot/<id>/rgbd"
std::string rgbd_topic(std::uint32_t robot_id);
// "robot/<id>/wheels"
std::string wheels_topic(std::uint32_t robot_id);
// "intruder/<name>/wheels"
std::string intruder_wheels_topic(std::string_view intruder);

// The snake_case name of an event kind ("duplicate_refused"), for logs and reports.
std::string event_kind_name(picket_msg_EventKind kind);
// The lowercase name of a claim mode ("pursue"), for logs and reports.
std::string claim_mode_name(picket_msg_ClaimMode mode);

// maps a generated C type to its idlc descriptor
template <class T>
struct TypeSupport;

#define PICKET_WIRE_TYPE(T)                                               \
  template <>                                                             \
  struct TypeSupport<T> {                                                 \
    static const dds_topic_descriptor_t* descriptor() { return &T##_desc; } \
  }
PICKET_WIRE_TYPE(picket_msg_SonarScan);
PICKET_WIRE_TYPE(picket_msg_RgbdFrame);
PICKET_WIRE_TYPE(picket_msg_WheelCommand);
PICKET_WIRE_TYPE(picket_msg_IntruderOverride);
PICKET_WIRE_TYPE(picket_msg_RobotPresence);
PICKET_WIRE_TYPE(picket_msg_Claim);
PICKET_WIRE_TYPE(picket_msg_WorldTruth);
PICKET_WIRE_TYPE(picket_msg_SimEvent);
#undef PICKET_WIRE_TYPE

}  // namespace picket::wire
