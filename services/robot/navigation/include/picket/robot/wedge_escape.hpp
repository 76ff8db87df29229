// never wedged: a robot that asks to move but makes no progress (or whose sonar says it touches
// something, or that is pushed sideways) for about a second backs off and turns toward the open side
#pragma once

#include <deque>
#include <optional>

#include "picket/robot/local_planner.hpp"
#include "picket/robot/sonar_scan.hpp"

namespace picket::robot {

// thresholds of the wedge detector and the escape manoeuvre
struct EscapeConfig {
  double window_s{1.0};            // progress is judged over this much sim time
  double min_progress_m{0.04};     // moving less than this while asking to move ...
  double min_turn_rad{0.12};       // ... and turning less than this counts as no progress
  double asked_speed_m_s{0.05};    // "asking to move": mean |forward speed| command above this
  double asked_turn_rad_s{0.25};   // or mean |turn rate| command above this
  double touch_range_m{0.13};      // a sonar reading at most this: touching
  double touch_s{0.5};             // touching this long starts an escape
  double back_off_s{0.9};          // escape: reverse this long ...
  double back_off_speed_m_s{0.15}; // ... at this speed ...
  double back_off_turn_rad_s{0.6}; // ... turning toward the open side
  double turn_s{1.2};              // then turn in place toward the open side for at most this long
  double turn_rad_s{1.0};          // at this rate
  double done_clearance_m{0.8};    // the turn ends early once this much is free ahead
  double rear_stop_m{0.1};         // no reversing when remembered obstacles are this near behind
  // pushed: a differential-drive robot cannot move sideways by itself, so sideways motion of its
  // measured pose means a body touches it (a moving obstacle, a teammate), even one no sonar
  // echoes (met at a grazing angle) and the camera is too near to range; the robot escapes to
  // the side it is pushed toward, away from the body. 0 turns the detector off.
  double push_speed_m_s{0.06};     // mean sideways speed above this ...
  double push_window_s{0.3};       // ... over this much sim time: pushed
};

// The escape command for one frame, when one is running.
struct EscapeCommand {
  double speed_m_s{0.0};  // forward speed (negative: backing off)
  double turn_rad_s{0.0}; // turn rate, + = left
};

// Watches progress from odometry and the commands sent; runs the escape manoeuvre when wedged.
class WedgeEscape {
 public:
  explicit WedgeEscape(EscapeConfig config = {}) : config_(config) {}

  // One frame: the pose (has_pose false: only touch is judged), the scan, the points the planner
  // sees and the goal heading (ties of the open side go toward it). Returns the escape command
  // while an escape runs (then the caller must not drive otherwise), else nullopt.
  std::optional<EscapeCommand> update(double sim_time_s, bool has_pose, const Pose& pose, const SonarScan& scan,
                                      const std::vector<LocalPoint>& points, double goal_heading_rad,
                                      const BodyGeometry& body, const PlannerConfig& planner);
  // records the motion actually commanded this frame (for the progress judgement)
  void commanded(double speed_m_s, double turn_rad_s);
  // escapes started so far
  unsigned escapes() const { return escapes_; }
  // +1 when the last escape turned left, -1 right
  int last_side() const { return side_; }

 private:
  struct Sample {
    double t_s;
    bool has_pose;
    Pose pose;
    double speed_m_s;
    double turn_rad_s;
  };
  bool wedged() const;
  // +1 pushed toward the left, -1 toward the right, 0 not pushed (over the last push_window_s)
  int pushed() const;
  EscapeConfig config_;
  std::deque<Sample> history_;
  double touching_since_s_{-1.0};
  double now_s_{0.0};
  bool has_pose_{false};
  Pose pose_;
  enum class Phase { kNone, kBackOff, kTurn } phase_{Phase::kNone};
  double phase_start_s_{0.0};
  int side_{1};
  unsigned escapes_{0};
};

}  // namespace picket::robot
