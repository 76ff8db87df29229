// moving obstacles seen by the sonars, and the speed along the robot's axis that keeps clear of them.
// A static point seen by a sonar closes at the robot's own speed times cos(beam); a surface that
// closes faster than any static one could (a point or a wall within the sonar's echo angle) is a
// body moving toward the robot. The planner treats every obstacle as static, so it slows down as a
// crossing body comes near and stops in its way (the moving family's contacts: a patrolling body
// arriving at the robot's side while it slows). With the body's motion known -- by "constant
// bearing, decreasing range": it stays in the same beam, so relative to the robot it comes straight
// along the beam -- the robot picks the speed along its own axis that lets the body pass: on, slower,
// stopped or backing, whichever is nearest the planned speed and keeps it clear over a few seconds
// (a velocity obstacle on the one axis a differential drive moves along).
#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <vector>

#include "picket/robot/local_planner.hpp"
#include "picket/robot/sonar_scan.hpp"

namespace picket::robot {

// when a sonar's range means a moving body, and how far to keep from one
struct MoverConfig {
  double window_s{0.6};          // a beam's range rate is judged over this much sim time
  double min_span_s{0.35};       // with at least this much history of one surface
  double max_range_m{2.5};       // echoes farther than this are not judged (nothing to yield to yet)
  double max_step_m{0.12};       // a range step larger than this between frames: another surface, start over
  double max_turn_rad{0.25};     // the robot turned more than this over the window: not judged (a turn sweeps the beam)
  double min_closing_m_s{0.1};   // closing faster than a static point explains by more than this ...
  // ... and by more than this times (the sonar's speed across the beam + range x the turn rate): a
  // static flat surface at the echo limit (22.5 deg incidence + the 7.5 deg half cone) closes at
  // most tan(30 deg) = 0.58 times that faster than a point does
  double wall_ratio{0.65};
  double hold_s{1.5};            // a mover is predicted this long after it was last measured (it passes the side, out of the fan)
  double body_radius_m{0.35};    // the body's centre lies this far beyond its echo
  // centre distance kept from a mover's centre (robot 0.3 + body 0.4 + margin: 0.8 was tried); 0 =
  // no yielding, the default: measured on the moving family, yielding gave more contacts, not fewer
  // (docs/decisions/policy.md, "Yielding to movers")
  double clearance_m{0.0};
  double horizon_s{3.0};         // its motion is predicted this far ahead
  double speed_step_m_s{0.05};   // candidate speeds along the axis are this far apart
  double merge_m{0.7};           // a mover measured this near a known one is that one
  double velocity_gain{0.3};     // and its velocity moves this share toward the new measurement
  double commit_s{1.0};          // a yield keeps its side (pass ahead of the body or let it pass) this long
  double exclude_m{0.6};         // a mover this near a teammate or an intruder track is that body (kept clear of by other rules)
};

// a moving body in the robot frame: centre and velocity over the ground (not relative to the robot)
struct LocalMover {
  LocalPoint at;
  double vx_m_s{0.0};
  double vy_m_s{0.0};
};

// Watches the sonars' range rates against the robot's own motion (odometry) and keeps the moving
// bodies found, in the odometry frame, predicted at constant velocity.
class MoverWatch {
 public:
  explicit MoverWatch(MoverConfig config = {}) : config_(config) {}

  // One frame. `has_pose` false: nothing is judged (no own motion to compare with); a clock that
  // went back forgets everything.
  void update(double sim_time_s, bool has_pose, const Pose& pose, const SonarScan& scan, const BodyGeometry& body);
  // the movers now (measured within hold_s), in the robot frame of `pose`, predicted to now
  std::vector<LocalMover> movers(const Pose& pose) const;
  // movers measured so far (frames with a new measurement, for tests and logs)
  unsigned detections() const { return detections_; }
  // forgets every mover near `at` (odometry frame, within `radius_m`): a teammate or an intruder
  // whose position is known otherwise, avoided by other rules
  void forget_near(double x_m, double y_m, double radius_m);

 private:
  struct Range {
    double t_s;
    double range_m;
  };
  struct PoseAt {
    double t_s;
    Pose pose;
  };
  struct Mover {
    double x_m, y_m, vx_m_s, vy_m_s, t_s;
  };
  MoverConfig config_;
  std::array<std::deque<Range>, kSonarCount> beams_;
  std::deque<PoseAt> poses_;
  std::vector<Mover> movers_;
  double now_s_{0.0};
  bool started_{false};
  unsigned detections_{0};
};

// The speed along the robot's axis in [min_speed, max_speed] (m/s, negative: reverse) that keeps
// every mover at least clearance_m away over horizon_s (a mover already nearer: not closer than now),
// with the robot driving straight at that speed: `planned` itself when it does, else the one nearest
// it that does, else the one that keeps the nearest approach largest. `prefer` +1 / -1: a safe speed
// faster / slower than planned wins over a nearer one on the other side (the side chosen a moment
// ago: switching between passing ahead and letting pass is how one ends up in the body's way).
double yield_speed(const std::vector<LocalMover>& movers, double planned_m_s, double min_speed_m_s,
                   double max_speed_m_s, const MoverConfig& config, int prefer = 0);

}  // namespace picket::robot
