// pure motion logic: paths of moving obstacles, intruder scripts (still, straight, waypoints,
// wander) and the steering controller that turns a desired velocity into wheel speeds
#pragma once

#include <picket/scenario/scenario.hpp>
#include <picket/scenario/footprint.hpp>
#include <picket/sim/random.hpp>

#include <cstddef>
#include <vector>

namespace picket::sim {

// the floor geometry's types and angle wrap, under the simulator's names
using scenario::Footprint;
using scenario::Rect;
using scenario::wrap_angle;

// a desired velocity on the floor, world frame
struct Velocity2 {
  double vx_m_s{0.0};  // along x
  double vy_m_s{0.0};  // along y
};

// wheel angular speeds of a differential-drive base (positive drives forward)
struct WheelSpeeds {
  double left_rad_s{0.0};   // left wheel
  double right_rad_s{0.0};  // right wheel
};

// what the steering controller needs to know about a base
struct DiffDriveGeometry {
  double wheel_radius_m{scenario::kPioneerWheelRadius_m};  // wheel radius
  double track_m{scenario::kPioneerAxleTrack_m};           // distance between the wheels
  double max_wheel_speed_rad_s{thesis::kMaxSpeed_rad_s};   // wheel speed limit (the thesis MAX_SPEED)
};

// gains of the steering controller
struct SteeringGains {
  double heading_gain_1_s{2.0};     // yaw rate per radian of heading error
  double max_yaw_rate_rad_s{1.5};   // yaw rate limit
};

// Wheel speeds that turn the base toward `desired` and drive at its speed, slowed by the cosine of
// the heading error (turning in place beyond 90 degrees); both wheels are scaled into the limit.
WheelSpeeds steer(const Velocity2& desired, double yaw_rad, const DiffDriveGeometry& geometry,
                  const SteeringGains& gains = {});

// A polyline walked at constant speed: start, waypoints[0], ..., the last waypoint, then (when
// looping) back to waypoints[0] and round again; without looping it stops at the last waypoint.
class PolylinePath {
 public:
  // Builds the path; no waypoints means it never moves.
  PolylinePath(scenario::Vec2 start, std::vector<scenario::Vec2> waypoints, bool loop);
  // Walks `distance_m` further along the path and returns the new position.
  scenario::Vec2 advance(double distance_m);
  // The current position.
  scenario::Vec2 position() const { return position_; }
  // True once a non-looping path has reached its last waypoint.
  bool finished() const { return finished_; }

 private:
  std::vector<scenario::Vec2> points_;  // start, then the waypoints
  bool loop_;
  std::size_t target_{1};  // index in points_ of the point being walked to
  scenario::Vec2 position_;
  bool finished_{false};
};

// tuning of the intruder scripts (values chosen for a Pioneer-sized body at 0.1-0.5 m/s)
struct ScriptTuning {
  double waypoint_tolerance_m{0.15};  // a waypoint counts as reached within this distance
  double arrival_gain_1_s{1.0};       // slow down toward a final waypoint: speed <= gain * distance
  double edge_lookahead_m{0.3};       // straight: stop when this far ahead would leave the free area
  double wall_margin_m{1.0};          // wander: turn away from an edge closer than this
  double max_turn_rad{2.0};           // wander: a random heading change is within +-this
  double centre_spread_rad{0.5};      // wander: turning away from a wall aims at the centre +-this
  double stall_speed_fraction{0.3};   // wander: slower than this fraction of its speed ...
  double stall_time_s{1.5};           // ... for this long while aligned counts as stuck
};

// The scripted motion of one intruder: a desired velocity each physics step.
class IntruderScript {
 public:
  // `free_area` is where the intruder's origin may go (the arena inside its walls, less its size).
  IntruderScript(const scenario::IntruderMotion& motion, const scenario::Pose2& start,
                 const Rect& free_area, const ScriptTuning& tuning = {});
  // The desired velocity at sim time `time_s` for an intruder at `pose` moving at
  // `ground_speed_m_s`; advances the script by one step of `dt_s` (call exactly once per step).
  Velocity2 update(double time_s, const scenario::Pose2& pose, double ground_speed_m_s, double dt_s);
  // The heading the script currently wants (straight and wander).
  double heading_rad() const { return heading_rad_; }
  // The index of the waypoint being walked to (waypoints).
  std::size_t waypoint_index() const { return waypoint_index_; }

 private:
  Velocity2 straight(const scenario::Pose2& pose) const;
  Velocity2 waypoints(const scenario::Pose2& pose);
  Velocity2 wander(double time_s, const scenario::Pose2& pose, double ground_speed_m_s, double dt_s);
  bool heading_into_edge(const scenario::Pose2& pose, double heading_rad) const;

  scenario::IntruderMotion motion_;
  Rect free_area_;
  ScriptTuning tuning_;
  RandomStream random_;
  double heading_rad_;
  std::size_t waypoint_index_{0};
  bool finished_{false};
  bool wander_started_{false};
  double next_turn_time_s_{0.0};
  double stall_time_s_{0.0};
};

}  // namespace picket::sim
