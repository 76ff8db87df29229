// where a newly announced robot's body goes (pure logic)
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "picket/scenario/scenario.hpp"

namespace picket::sim {

// which rule gave a robot its place
enum class SpawnSource {
  kScenarioPose,  // the scenario names the id and its start pose is free
  kAskedPose,     // the process asked for a pose and it is free
  kSpawnPoint,    // the first free spawn point of the scenario
};

// the planner's answer: a pose, or why there is none
struct SpawnPlan {
  std::optional<scenario::Pose2> pose;            // none: nowhere to put it
  SpawnSource source{SpawnSource::kScenarioPose};  // when a pose: the rule that gave it
  std::string failure;                            // when no pose: every place tried, and why it was not taken
};

// Picks the places a robot may spawn at, in order: its scenario pose, the pose it asked for, the
// scenario's spawn points; `is_free` says whether a Pioneer (kPioneerFootprintRadius_m) fits at a pose.
class SpawnPlanner {
 public:
  using IsFree = std::function<bool(const scenario::Pose2&)>;
  explicit SpawnPlanner(const scenario::Scenario& scenario) : scenario_(&scenario) {}
  // The plan for robot `robot_id`, which asked for `asked` (if any), in the world as it is now.
  SpawnPlan plan(std::uint32_t robot_id, const std::optional<scenario::Pose2>& asked, const IsFree& is_free) const;

 private:
  const scenario::Scenario* scenario_;
};

// "its scenario pose", "the pose it asked for", "a free spawn point" (for events)
std::string_view spawn_source_text(SpawnSource source);

// "spawned at a free spawn point (1.00, 2.00, 90 deg) for pid 42" (the event of a plan with a pose)
std::string spawn_text(const SpawnPlan& plan, std::uint32_t pid);

}  // namespace picket::sim
