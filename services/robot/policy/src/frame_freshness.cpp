// newest sim time heard, age of a frame, slow-then-stop scale
#include "picket/robot/frame_freshness.hpp"

#include <algorithm>
#include <cmath>

namespace picket::robot {

void FrameFreshness::heard(double sim_time_s) {
  if (!std::isfinite(sim_time_s)) return;
  if (!any_ || sim_time_s > newest_s_) newest_s_ = sim_time_s;
  any_ = true;
}

Freshness FrameFreshness::judge(double sim_time_s) {
  Freshness f;
  if (!std::isfinite(sim_time_s)) {
    f.stale = true;
    f.speed_scale = 0.0;
    ++stale_frames_;
    return f;
  }
  if (any_ && newest_s_ - sim_time_s > config_.new_clock_s) {
    newest_s_ = sim_time_s;  // a restarted sim counts from its own clock
  }
  heard(sim_time_s);
  f.age_s = newest_s_ - sim_time_s;
  if (f.age_s > config_.limit_s) {
    f.stale = true;
    ++stale_frames_;
    const double span = config_.stop_after_s - config_.limit_s;
    f.speed_scale = span > 0.0 ? std::clamp(1.0 - (f.age_s - config_.limit_s) / span, 0.0, 1.0) : 0.0;
  }
  return f;
}

}  // namespace picket::robot
