// the picket policy's local planner: obstacle points from sonar, depth and teammates, kept for a
// moment in the odometry frame, and a VFH-like choice of heading that blends the goal with the
// clearance (no mode switch between avoiding and pursuing); and the differential-drive conversion
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "picket/robot/sonar_scan.hpp"
#include "picket/robot/wheel_command.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::robot {

// the Pioneer's sonar mounts (x, y) in the robot frame, so0..so7 (picket/thesis/constants.hpp)
constexpr std::array<std::array<double, 2>, kSonarCount> pioneer_sonar_xy() {
  static_assert(thesis::kPioneerSonars.size() == kSonarCount);
  std::array<std::array<double, 2>, kSonarCount> xy{};
  for (std::size_t i = 0; i < kSonarCount; ++i) xy[i] = {thesis::kPioneerSonars[i].x_m, thesis::kPioneerSonars[i].y_m};
  return xy;
}

// Pioneer 3-DX body and sonar geometry (the thesis's numbers: picket/thesis/constants.hpp)
struct BodyGeometry {
  double wheel_radius_m{thesis::kPioneerWheelRadius_m};  // drive wheel radius
  double axle_track_m{thesis::kPioneerAxleTrack_m};      // distance between the wheels
  double front_m{thesis::kPioneerLength_m / 2};          // robot origin (mid-axle) to the front face
  double rear_m{thesis::kPioneerLength_m / 2};           // robot origin to the rear face
  double half_width_m{thesis::kPioneerWidth_m / 2};      // half the body width
  double turn_radius_m{0.294};    // the corners' circle when it turns in place: hypot(front, half width), to the mm
  std::array<std::array<double, 2>, kSonarCount> sonar_xy_m{pioneer_sonar_xy()};  // sonar mounts (x, y), so0..so7
};

// a point in the robot frame (x ahead, y left), metres
struct LocalPoint {
  double x_m{0.0};
  double y_m{0.0};
};

// a pose in the odometry (arena) frame
struct Pose {
  double x_m{0.0};
  double y_m{0.0};
  double yaw_rad{0.0};
};

// how the planner weighs goal, clearance and smoothness
struct PlannerConfig {
  double side_margin_m{0.10};      // free lane beside the body a heading needs
  double sonar_horizon_m{3.0};     // sonar echoes farther than this are ignored
  double memory_s{1.5};            // obstacle points are kept this long (odometry frame)
  double memory_radius_m{2.5};     // and only within this distance
  double memory_cell_m{0.1};       // one remembered point per cell of this size (the newest)
  double stop_clearance_m{0.12};   // forward speed is 0 at this clearance ahead of the front face
  double slow_clearance_m{0.9};    // and full above this
  double free_clearance_m{0.55};   // a heading with less clearance is blocked
  double unknown_clearance_m{0.4}; // clearance assumed where no sensor looks (behind)
  double goal_weight{1.0};         // cost per radian away from the goal heading
  double turn_weight{0.25};        // cost per radian away from straight ahead
  double smooth_weight{0.35};      // cost per radian away from the last chosen heading
  double clearance_weight{1.2};    // cost per metre of clearance missing below `wanted_clearance_m`
  double wanted_clearance_m{1.5};  // clearance a heading needs to cost nothing extra
  double turn_gain{1.6};           // rad/s of turn per radian of heading error
  double max_turn_rad_s{1.4};      // turn-rate limit
  double max_speed_m_s{0.45};      // forward speed limit
  double max_reverse_m_s{0.2};     // reverse speed limit
  double turn_in_place_rad{1.0};   // headings farther than this from ahead: turn without driving
};

// What the planner chose this frame.
struct PlannedMotion {
  double heading_rad{0.0};        // chosen heading in the robot frame (+ = left)
  double clearance_m{0.0};        // free distance along it, beyond the front face
  double ahead_clearance_m{0.0};  // free distance straight ahead
  bool blocked{false};            // no heading was free: turning in place toward the most open side
  double speed_m_s{0.0};          // forward speed (negative = reverse)
  double turn_rad_s{0.0};         // turn rate (+ = left)
};

// Obstacle points in the odometry frame, from this frame's sensors and the last `memory_s`.
class ObstacleMemory {
 public:
  ObstacleMemory(PlannerConfig config, BodyGeometry body) : config_(config), body_(body) {}

  // Starts a frame at `pose` (odometry; `has_pose` false: no memory, only this frame's points).
  void begin_frame(double sim_time_s, bool has_pose, const Pose& pose);
  // adds the sonar echoes of this frame
  void add_sonar(const SonarScan& scan);
  // adds a static obstacle point seen this frame in the robot frame (depth image); remembered
  void add_local(const LocalPoint& p);
  // adds a point for this frame only (a teammate's body: it moves, so it is not remembered)
  void add_transient(const LocalPoint& p);
  // this frame's points and the remembered ones, in the robot frame
  const std::vector<LocalPoint>& points() const { return local_; }
  // forgets everything (a jump of the odometry or the clock)
  void clear();

 private:
  struct Stamped {
    double x_m;
    double y_m;
    double t_s;
  };
  PlannerConfig config_;
  BodyGeometry body_;
  bool has_pose_{false};
  Pose pose_;
  double now_s_{0.0};
  std::int64_t cell_of(double x_m, double y_m) const;
  std::vector<Stamped> world_;
  std::unordered_map<std::int64_t, std::size_t> cells_;  // cell -> index in world_
  std::vector<LocalPoint> local_;
};

// Free distance beyond the front face along `heading_rad` for a body of width 2*(half_width+margin);
// where no sensor looks (behind) at most unknown_clearance_m unless `trust_memory` (then the
// remembered points alone decide: the robot came from there).
double clearance_along(const std::vector<LocalPoint>& points, double heading_rad, const BodyGeometry& body,
                       const PlannerConfig& config, bool trust_memory = false);

// Chooses the heading and speed: the free heading nearest the goal (weighed with clearance,
// straightness and the last choice), a speed of at most `wanted_speed_m_s` that drops to 0 as the
// clearance ahead of the chosen heading runs out. A negative wanted speed reverses (goal behind
// the standoff). `last_heading_rad` smooths the choice.
PlannedMotion plan_motion(const std::vector<LocalPoint>& points, double goal_heading_rad, double wanted_speed_m_s,
                          double last_heading_rad, const BodyGeometry& body, const PlannerConfig& config);

// Wheel speeds for a forward speed and a turn rate, scaled down together so neither wheel
// exceeds `max_wheel_rad_s`.
WheelCommand wheels_for(double speed_m_s, double turn_rad_s, const BodyGeometry& body, double max_wheel_rad_s);

// Angle wrapped to (-pi, pi].
double wrap_angle(double rad);

}  // namespace picket::robot
