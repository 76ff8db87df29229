#include "truth_assembly.hpp"

namespace picket::sim {

std::uint32_t TruthBodies::robot_in(const BodyPair& pair) const {
  const auto a = robot_of.find(pair.first), b = robot_of.find(pair.second);
  return a != robot_of.end() ? a->second : (b != robot_of.end() ? b->second : 0);
}

TruthBodies truth_bodies(std::vector<BodyState> bodies, const std::set<std::string>& moving_obstacles,
                         std::uint64_t frame) {
  TruthBodies t;
  for (BodyState& b : bodies) {
    if (b.kind == BodyKind::kRobot) t.robot_of[b.name] = b.robot_id;
    const bool moving =
        b.kind == BodyKind::kRobot || b.kind == BodyKind::kIntruder || moving_obstacles.count(b.name) != 0;
    if (moving || frame == 0) t.carried.push_back(std::move(b));
  }
  return t;
}

RobotStatus robot_status(const RobotLink& l, const RobotRecord* rec, const IssueTotals& issues,
                         const SensorFault& fault) {
  RobotStatus r;
  r.robot_id = l.robot_id;
  r.online = rec != nullptr && rec->online;
  r.session = rec != nullptr ? rec->session : 0;
  r.frames_published = l.ledger.frames_published();
  r.frames_answered = l.ledger.frames_answered();
  r.frames_late = l.ledger.frames_late();
  r.last_answered_frame = l.ledger.last_answered_frame();
  r.last_latency_ms = l.ledger.last_latency_ms();
  r.commands_rejected = static_cast<std::uint32_t>(issues.rejected);
  r.commands_clamped = static_cast<std::uint32_t>(issues.clamped);
  r.commands_foreign = static_cast<std::uint32_t>(issues.foreign);
  r.presence_refused = rec != nullptr ? rec->presence_refused : 0;
  r.watchdog_stopped = l.watchdog_stopped;
  r.left_rad_s = l.applied_left;
  r.right_rad_s = l.applied_right;
  r.frames_dropped = l.frames_dropped;
  r.injected_latency_ms = static_cast<float>(fault.latency_ms);
  return r;
}

}  // namespace picket::sim
