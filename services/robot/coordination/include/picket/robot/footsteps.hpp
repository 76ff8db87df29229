// where teammates have driven: a robot that must reach a place it cannot head for in a straight
// line (an intruder a teammate saw round a bend, behind a wall that stops the straight approach)
// follows the footsteps of the teammate that saw it, up to where that teammate stood when it saw
// it. The teammate drove that way, so the way is passable, and from its end the intruder was in view.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "picket/robot/fleet_view.hpp"

namespace picket::robot {

struct FootstepsConfig {
  double spacing_m{0.25};        // a new footstep once a robot is this far from its last one
  int max_steps{800};            // kept per robot (the oldest are dropped): 200 m at the spacing
  double look_ahead_m{0.8};      // the goal on a trail lies this far along it beyond the robot's place
  double window_m{4.0};          // progress along a trail is looked for this far ahead of the last place
  double arrive_m{1.2};          // this near a trail's end: arrived (the guide may still stand there)
  double stall_s{3.0};           // a straight search that got no nearer its goal for this long is stalled
  double stall_progress_m{0.3};  // "nearer": by at least this
  double min_distance_m{4.0};    // a stall this near the place is a crowd (teammates, the target), not a
                                 // wall across the way: no footsteps
};

// one footstep: where a robot was, and when (sim time)
struct Step {
  WorldPoint at;
  double t_s{0.0};
};

// every teammate's footsteps, from their claims' poses
class Footsteps {
 public:
  explicit Footsteps(FootstepsConfig config = {}) : config_(config) {}

  // a robot's pose at `t_s`; kept when it moved spacing_m from its last footstep (or is its first).
  // A time before the robot's last footstep (another run of the sim) starts its trail over.
  void record(std::uint32_t robot, double t_s, const WorldPoint& at);
  // the robot's footsteps, oldest first (empty when unknown)
  std::span<const Step> trail(std::uint32_t robot) const;
  // how many of them were taken at or before `t_s` (the trail up to that time is trail()[0, n))
  std::size_t steps_until(std::uint32_t robot, double t_s) const;
  void clear() { trails_.clear(); }
  const FootstepsConfig& config() const { return config_; }

 private:
  FootstepsConfig config_;
  std::map<std::uint32_t, std::vector<Step>> trails_;
};

// where to head on a trail
struct TrailGoal {
  std::size_t index{0};  // the footstep the robot has got to (nearest it, never behind `from_index`)
  WorldPoint goal;       // the point to head for: look_ahead_m along the trail beyond that footstep
  bool arrived{false};   // within arrive_m of the trail's last footstep
};

// Progress along `trail` (its first `end` footsteps) of a robot at `self`. `from_index` nullopt:
// the robot joins the trail at its footstep nearest `self`; else it has got to footstep
// `*from_index` and moves on to the nearest footstep within window_m further along the trail (never
// back). nullopt when the trail is empty.
std::optional<TrailGoal> trail_goal(std::span<const Step> trail, std::size_t end, const WorldPoint& self,
                                    std::optional<std::size_t> from_index, const FootstepsConfig& config);

// The way to a place for one robot: straight at it while that gets it nearer; once it got no nearer
// for stall_s while still farther than min_distance_m (a wall across the straight way), along a
// guide's footsteps to their end, then straight again. One errand at a time: a new `errand` (another place to go to) starts over.
class FootstepRoute {
 public:
  explicit FootstepRoute(FootstepsConfig config = {}) : config_(config) {}

  // The point to head for this frame. `guide`: the footsteps that lead to `goal` (a teammate's
  // trail up to where it saw the place, its first `guide_end` steps); `guide_id` names whose they
  // are (a new guide joins its trail afresh). Empty: straight only.
  WorldPoint update(double t_s, std::uint64_t errand, const WorldPoint& self, const WorldPoint& goal,
                    std::uint32_t guide_id, std::span<const Step> guide, std::size_t guide_end);
  // true while the last update led along footsteps
  bool on_footsteps() const { return on_trail_; }
  // forgets the errand (the robot has something else to do)
  void reset() { errand_.reset(); }

 private:
  FootstepsConfig config_;
  std::optional<std::uint64_t> errand_;
  double best_m_{0.0};
  double best_t_s_{0.0};
  bool on_trail_{false};
  std::uint32_t guide_id_{0};
  std::optional<std::size_t> index_;
};

}  // namespace picket::robot
