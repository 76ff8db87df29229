// the deterministic assignment rule every robot runs on the claims it has: each known intruder
// gets one follower before any gets a second, by cost = distance (hysteresis for the current
// follower), ties to the lower robot id; spare robots back up (watch) intruders so that a dead
// follower's intruder is already in a teammate's view, or explore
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
  double backup_max_m{30.0};     // a spare robot backs up a target only this near it (farther: explores)
  int max_followers{2};          // at most this many robots per target (its follower and backups)
  double watch_span_m{5.5};      // a backup also watches unbacked targets within this of every target it watches
};

// one robot as the rule sees it
struct Agent {
  std::uint32_t id{0};                  // robot id (ties go to the lower)
  WorldPoint at;                        // its position
  std::optional<WorldPoint> following;  // where its current target is, when it has one
  std::vector<std::size_t> sees;        // indices of the targets it sees now
};

// what the rule gives one robot
struct Role {
  std::optional<std::size_t> target;  // its target: followed, or backed up when `backup`; nullopt: explore
  bool backup{false};                 // a spare robot watching `target` (and `watch`) from a distance
  // backup only: every target it keeps in view, `target` first; the others are targets nobody else
  // backs up (so a kill of their only follower is taken over by a robot that already sees them)
  std::vector<std::size_t> watch;
};

// Assigns targets (given by their positions, in a shared order) to agents; returns one role per
// agent. Round 1 gives every target one follower (greedy over (cost, robot id, target)); rounds 2..
// max_followers give spare robots one target each to back up (within backup_max_m); then every
// target left with a follower only is watched by the nearest backup whose watched targets all lie
// within watch_span_m of it. Deterministic: the same input gives the same output on every robot,
// whatever the order of `agents`.
std::vector<Role> assign_roles(std::span<const Agent> agents, std::span<const WorldPoint> targets,
                               const AssignmentConfig& config);

// The targets of assign_roles (followed or backed up), per agent.
std::vector<std::optional<std::size_t>> assign_targets(std::span<const Agent> agents,
                                                        std::span<const WorldPoint> targets,
                                                        const AssignmentConfig& config);

// where a backup stands to keep its watched targets in view
struct WatchConfig {
  double distance_m{2.8};          // from the nearest watched target (beyond the 1.8 m standoff)
  double max_distance_m{7.5};      // never farther than this from the watched targets' centre
  double half_view_rad{0.36};      // watched targets within +-this of the view centre (camera +-28.5 deg)
  double min_separation_rad{0.8};  // angle at a lone watched target between the backup and its follower
  double arrive_m{0.5};            // this near its stand a backup holds (turns to face, mode stop)
  double leave_m{1.0};             // and drives again once the stand has moved this far away
  double speed_m_s{0.4};           // driving to the stand
};

struct WatchGoal {
  WorldPoint stand;    // where to stand
  WorldPoint look_at;  // what to face
};

// The watch position of a robot at `self` for `watched` (at least one point): one target is
// watched from distance_m on the robot's side, turned at least min_separation_rad away from its
// follower at `follower` (so the backup neither blocks nor hides behind it); several are watched
// across their longest axis from the robot's side, far enough that all fit in +-half_view_rad.
WatchGoal watch_goal(const WorldPoint& self, std::span<const WorldPoint> watched, std::optional<WorldPoint> follower,
                     const WatchConfig& config);

}  // namespace picket::robot
