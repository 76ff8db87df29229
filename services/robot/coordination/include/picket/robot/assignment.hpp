// the deterministic assignment rule every robot runs on the claims it has: each known intruder
// gets one follower before any gets a second, by cost = distance (hysteresis for the current
// follower), ties to the lower robot id; spare robots back up the nearest or explore
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "picket/robot/fleet_view.hpp"

namespace picket::robot {

// the rule's parameters (every robot must use the same ones)
struct AssignmentConfig {
  double hysteresis_m{1.2};      // a robot already following a target costs this much less for it
  double same_target_m{1.2};     // a claimed target this near a track's position is that track
  double unseen_penalty_m{1.0};  // a robot that does not see a target costs this much more for it
  double backup_max_m{5.0};      // a spare robot backs up a target only this near it
  int max_followers{2};          // at most this many followers per target
};

// one robot as the rule sees it
struct Agent {
  std::uint32_t id{0};                  // robot id (ties go to the lower)
  WorldPoint at;                        // its position
  std::optional<WorldPoint> following;  // where its current target is, when it has one
  std::vector<std::size_t> sees;        // indices of the targets it sees now
};

// Assigns targets (given by their positions, in a shared order) to agents; returns, per agent,
// the index of its target or nullopt (explore). Deterministic: the same input gives the same
// output on every robot, whatever the order of `agents`.
std::vector<std::optional<std::size_t>> assign_targets(std::span<const Agent> agents,
                                                        std::span<const WorldPoint> targets,
                                                        const AssignmentConfig& config);

}  // namespace picket::robot
