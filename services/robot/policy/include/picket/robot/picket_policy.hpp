// the picket policy: every robot deciding alone on its own sensors and its teammates' claims.
// Robust colour (HSV blobs), world tracks of intruders, the shared assignment rule, pursuit at the
// standoff blended with obstacle avoidance, wedge escape, memory and directed search, exploration.
// The braitenberg baseline shares everything but the avoidance (Webots' Pioneer 3-DX sample).
#pragma once

#include <optional>
#include <vector>

#include "picket/robot/assignment.hpp"
#include "picket/robot/blob_detector.hpp"
#include "picket/robot/depth_obstacles.hpp"
#include "picket/robot/explorer.hpp"
#include "picket/robot/footsteps.hpp"
#include "picket/robot/local_planner.hpp"
#include "picket/robot/mover_watch.hpp"
#include "picket/robot/picket_params.hpp"
#include "picket/robot/policy.hpp"
#include "picket/robot/target_board.hpp"
#include "picket/robot/wedge_escape.hpp"

namespace picket::robot {

// how the wheels avoid obstacles
enum class Avoidance {
  kPlanner,      // picket: VFH-like heading choice, teammates as obstacles, wedge escape
  kBraitenberg,  // baseline: Webots' Pioneer 3-DX sample (weights 150, 200, 300, 600, mirrored)
};

// Colour classes for HSV: a thesis_rgb class with an HSV preset of its name becomes that preset
// (picket always judges by hue); HSV classes and classes without a preset stay as given. The
// default classes (the thesis's blue and green) get yellow as well.
std::vector<ColourClass> hsv_colour_classes(const std::vector<ColourClass>& classes);

class PicketPolicy : public Policy {
 public:
  // `config`: colours, wheel limit and masks come from it (validated); `params`: the rest
  PicketPolicy(const PolicyConfig& config, PicketParams params = {}, Avoidance avoidance = Avoidance::kPlanner);

  std::string_view name() const override { return avoidance_ == Avoidance::kPlanner ? "picket" : "braitenberg"; }
  void observe_fleet(std::uint32_t self_id, std::span<const PeerClaim> claims) override;
  Decision decide(const SonarScan& sonar, const ImageView& image) override;
  std::span<const cv::Mat> masks() const override { return detector_.masks(); }
  std::span<const ColourClass> mask_classes() const override { return detector_.classes(); }
  Segmentation segment(const ImageView& image) const override;  // policy_segment.cpp
  std::uint64_t bad_frames() const override { return bad_frames_; }

  // the intruder tracks this robot knows of (after the last decide)
  const std::vector<Track>& tracks() const { return board_.tracks(); }
  // id of the track it is assigned to (0: none)
  std::uint32_t assigned_track() const { return assigned_id_; }
  // its role in the last decide (target indices into tracks())
  const Role& role() const { return role_; }
  // escapes started so far
  unsigned escapes() const { return escape_.escapes(); }
  // frames in which the speed was changed to let a moving body pass (MoverWatch, yield_speed)
  unsigned yields() const { return yields_; }
  // true when the last decide headed along a teammate's footsteps (a stalled search or drive)
  bool on_footsteps() const { return route_.on_footsteps(); }
  // moving bodies it knows of now (robot frame of the last decide)
  const std::vector<LocalMover>& movers() const { return movers_now_; }
  const PicketParams& params() const { return params_; }

 private:
  struct Goal {
    double heading_rad{0.0};
    double speed_m_s{0.0};
  };
  std::vector<PeerClaim> live_peers(double now_s) const;
  // a restarted sim (its clock far behind the last frame's): forget everything of the old world
  void start_over();
  WheelCommand braitenberg(const SonarScan& sonar, const Goal& goal, Mode& mode);

  PolicyConfig config_;
  PicketParams params_;
  Avoidance avoidance_;
  BlobDetector detector_;
  TargetBoard board_;
  ObstacleMemory obstacles_;
  WedgeEscape escape_;
  Explorer explorer_;
  MoverWatch mover_watch_;
  Footsteps footsteps_;    // where each teammate has driven (from its claims)
  FootstepRoute route_;    // a search or a backup's drive to its stand: straight, or along footsteps
  std::vector<LocalMover> movers_now_;
  unsigned yields_{0};
  int yield_side_{0};          // +1: the last yield passed ahead of a body (faster), -1: let it pass
  double yield_at_s_{-1e9};    // when
  std::uint32_t self_id_{0};
  std::vector<PeerClaim> claims_;
  std::vector<DepthPoint> depth_points_;
  std::uint64_t bad_frames_{0};
  std::uint32_t assigned_id_{0};
  Role role_;
  double last_heading_rad_{0.0};
  double lost_side_{1.0};            // +1: the target was last seen on the left
  double last_bearing_rad_{0.0};
  // the last unexplained far blob this robot saw: its world bearing, half width, colour, when
  struct FarLead {
    std::string colour;
    double world_bearing_rad{0.0};
    double half_width_rad{0.0};
    double t_s{0.0};
  };
  std::optional<FarLead> far_lead_;
  bool holding_watch_{false};        // a backup at its stand (hysteresis between arrive_m and leave_m)
  std::optional<double> last_now_s_;  // the previous frame's sim time
  enum class BraitenbergState { kForward, kLeft, kRight } braitenberg_state_{BraitenbergState::kForward};
};

}  // namespace picket::robot
