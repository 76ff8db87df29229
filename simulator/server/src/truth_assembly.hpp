// the server's state as a truth frame, before wire_convert puts it on the wire: which bodies a frame
// carries, whose collision a contact is, and each robot's status
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "picket/sim/command_gate.hpp"
#include "picket/sim/fleet_registry.hpp"
#include "picket/sim/sensor_faults.hpp"
#include "robot_link.hpp"
#include "wire_convert.hpp"

namespace picket::sim {

// the bodies one truth frame carries, and which robot each robot body is
struct TruthBodies {
  std::vector<BodyState> carried;                 // robots, intruders, moving obstacles; at frame 0 all
  std::map<std::string, std::uint32_t> robot_of;  // robot body name -> robot id (every robot body)
  // The robot a contact pair involves (the first body's, else the second's); 0 when neither is a robot.
  std::uint32_t robot_in(const BodyPair& pair) const;
};

// Sorts the world's bodies for frame `frame`: what does not move is sent once, at frame 0.
TruthBodies truth_bodies(std::vector<BodyState> bodies, const std::set<std::string>& moving_obstacles,
                         std::uint64_t frame);

// Robot `link.robot_id`'s status as sim/truth carries it (`record`: its registry record, if any).
RobotStatus robot_status(const RobotLink& link, const RobotRecord* record, const IssueTotals& issues,
                         const SensorFault& fault);

}  // namespace picket::sim
