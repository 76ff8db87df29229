#include "picket/sim/spawn_planner.hpp"

#include <cmath>
#include <cstdio>

namespace picket::sim {

SpawnPlan SpawnPlanner::plan(std::uint32_t robot_id, const std::optional<scenario::Pose2>& asked,
                             const IsFree& is_free) const {
  SpawnPlan plan;
  const std::optional<scenario::RobotSpec> spec = scenario::find_robot(*scenario_, robot_id);
  if (spec && is_free(spec->start)) {
    plan.pose = spec->start;
    plan.source = SpawnSource::kScenarioPose;
    return plan;
  }
  if (asked && is_free(*asked)) {
    plan.pose = asked;
    plan.source = SpawnSource::kAskedPose;
    return plan;
  }
  for (const scenario::Pose2& point : scenario_->spawn_points) {
    if (is_free(point)) {
      plan.pose = point;
      plan.source = SpawnSource::kSpawnPoint;
      return plan;
    }
  }
  plan.failure = std::string("no free place: ") + (spec ? "its scenario pose is taken, " : "") +
                 (asked ? "the pose it asked for is taken, " : "no pose asked, ") + "and every spawn point is taken";
  return plan;
}

std::string_view spawn_source_text(SpawnSource source) {
  switch (source) {
    case SpawnSource::kScenarioPose: return "its scenario pose";
    case SpawnSource::kAskedPose: return "the pose it asked for";
    case SpawnSource::kSpawnPoint: return "a free spawn point";
  }
  return "a free place";
}

std::string spawn_text(const SpawnPlan& plan, std::uint32_t pid) {
  if (!plan.pose) return "not spawned: " + plan.failure;
  char buf[160];
  std::snprintf(buf, sizeof buf, "spawned at %s (%.2f, %.2f, %.0f deg) for pid %u",
                std::string(spawn_source_text(plan.source)).c_str(), plan.pose->x_m, plan.pose->y_m,
                plan.pose->yaw_rad * 180.0 / M_PI, pid);
  return buf;
}

}  // namespace picket::sim
