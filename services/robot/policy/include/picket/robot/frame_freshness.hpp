// frames too old to act on: each frame's sim time against the newest sim time heard from the sim
// (sonar and camera stamps, events, teammates' claims); a stale frame slows the robot, then stops it
#pragma once

#include <cstdint>

namespace picket::robot {

// when a frame is stale and what is done about it
struct FreshnessConfig {
  double limit_s{0.25};        // a frame older than this (behind the newest sim time heard) is stale
  double stop_after_s{0.5};    // from limit_s to this age the speed falls linearly to zero
  double new_clock_s{2.0};     // a frame this far behind means the sim clock restarted: start over
};

// the verdict on one frame
struct Freshness {
  double age_s{0.0};     // newest sim time heard minus the frame's
  bool stale{false};     // older than the limit
  double speed_scale{1.0};  // 1 = drive as decided, 0 = stop
};

// Keeps the newest sim time heard and judges frames against it.
class FrameFreshness {
 public:
  explicit FrameFreshness(FreshnessConfig config = {}) : config_(config) {}

  // a sim time heard from any source (non-finite values are ignored)
  void heard(double sim_time_s);
  // Judges the frame stamped `sim_time_s` (also hearing it); counts it when stale.
  Freshness judge(double sim_time_s);
  // stale frames judged so far
  std::uint32_t stale_frames() const { return stale_frames_; }
  // the newest sim time heard
  double newest_s() const { return newest_s_; }
  const FreshnessConfig& config() const { return config_; }

 private:
  FreshnessConfig config_;
  bool any_{false};
  double newest_s_{0.0};
  std::uint32_t stale_frames_{0};
};

}  // namespace picket::robot
