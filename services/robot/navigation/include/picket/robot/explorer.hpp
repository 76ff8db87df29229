// exploring with nothing to follow: head for open space that the robot has not visited yet
// (a coarse grid of visits kept from odometry), committing to a heading for a while
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "picket/robot/local_planner.hpp"

namespace picket::robot {

// how the explorer scores headings
struct ExplorerConfig {
  double cell_m{1.0};             // visit grid cell size
  double look_ahead_m{2.0};       // a heading is judged by the cell this far along it
  double visit_weight{0.35};      // cost per visit (capped) of that cell
  double max_visits{5.0};         // visits counted at most
  double clearance_weight{0.5};   // reward per metre of clearance (capped at look_ahead_m)
  double turn_weight{0.3};        // cost per radian away from ahead
  double commit_s{2.0};           // a chosen heading (in the odometry frame) is kept this long
  double speed_m_s{0.3};          // exploring speed
};

// Remembers where the robot has been and proposes where to go next.
class Explorer {
 public:
  explicit Explorer(ExplorerConfig config = {}) : config_(config) {}

  // counts the robot's cell as visited (once per frame spent there)
  void visit(const Pose& pose);
  // The goal heading in the robot frame for this frame (points: the planner's obstacle points).
  // Without a pose it heads for the most open direction.
  double goal_heading(double sim_time_s, bool has_pose, const Pose& pose, const std::vector<LocalPoint>& points,
                      const BodyGeometry& body, const PlannerConfig& planner);
  // visits counted in the cell holding (x, y)
  double visits_at(double x_m, double y_m) const;
  // drops the commitment (e.g. after an escape)
  void reset_commitment() { committed_ = false; }
  const ExplorerConfig& config() const { return config_; }

 private:
  std::int64_t key(double x_m, double y_m) const;
  ExplorerConfig config_;
  std::unordered_map<std::int64_t, double> visits_;
  bool committed_{false};
  double committed_yaw_{0.0};
  double committed_at_s_{0.0};
};

}  // namespace picket::robot
