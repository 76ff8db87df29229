#include "picket/sim/fleet_registry.hpp"

#include <algorithm>

namespace picket::sim {

PresenceVerdict FleetRegistry::on_presence(const PresenceInfo& presence) {
  auto it = records_.find(presence.robot_id);
  if (refused_writers_.count(presence.writer) != 0) {
    if (it != records_.end()) ++it->second.presence_refused;
    return PresenceVerdict::kAlreadyRefused;
  }
  auto take = [&presence](RobotRecord& r) {
    r.online = true;
    r.session = presence.session;
    r.owner_writer = presence.writer;
    r.owner_participant = presence.participant;
  };
  if (it == records_.end() || (!it->second.online && !it->second.has_body)) {
    RobotRecord& r = records_[presence.robot_id];
    r.robot_id = presence.robot_id;
    take(r);
    return PresenceVerdict::kNewRobot;
  }
  RobotRecord& r = it->second;
  if (r.online) {
    if (r.owner_writer == presence.writer) return PresenceVerdict::kRefreshed;
    refused_writers_.insert(presence.writer);
    ++r.presence_refused;
    return PresenceVerdict::kDuplicateRefused;
  }
  take(r);
  return PresenceVerdict::kTakeOver;
}

void FleetRegistry::set_body(std::uint32_t robot_id) { records_[robot_id].has_body = true; }

void FleetRegistry::drop(std::uint32_t robot_id) {
  auto it = records_.find(robot_id);
  if (it != records_.end() && !it->second.has_body) records_.erase(it);
}

std::vector<std::uint32_t> FleetRegistry::on_live_writers(const std::vector<Guid>& live_writers) {
  std::vector<std::uint32_t> gone;
  for (auto& [id, r] : records_) {
    if (!r.online) continue;
    if (std::find(live_writers.begin(), live_writers.end(), r.owner_writer) == live_writers.end()) {
      r.online = false;
      gone.push_back(id);
    }
  }
  return gone;
}

const RobotRecord* FleetRegistry::find(std::uint32_t robot_id) const {
  auto it = records_.find(robot_id);
  return it == records_.end() ? nullptr : &it->second;
}

std::vector<std::uint32_t> FleetRegistry::online_ids() const {
  std::vector<std::uint32_t> ids;
  for (const auto& [id, r] : records_) {
    if (r.online && r.has_body) ids.push_back(id);
  }
  return ids;
}

}  // namespace picket::sim
