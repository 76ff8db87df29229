#include "picket/sim/pacing.hpp"

namespace picket::sim {

namespace {
constexpr std::uint64_t kGoldenRatio64 = 0x9E3779B97F4A7C15ULL;  // 2^64 / golden ratio
}  // namespace

double RealtimePacer::resync(double sim_s, double wall_s) {
  const double overdue_s = -wait_s(sim_s, wall_s);
  if (overdue_s <= max_lag_s_) return 0.0;
  start(wall_s, sim_s);
  return overdue_s;
}

bool StallGuard::beat(double wall_s, double waited_s) {
  const bool stalled = started_ && wall_s - last_beat_s_ > waited_s + threshold_s_;
  if (stalled) {
    last_stall_s_ = wall_s - last_beat_s_ - waited_s;
    grace_until_s_ = wall_s + grace_s_;
    ++stalls_;
  }
  started_ = true;
  last_beat_s_ = wall_s;
  return stalled;
}

long FramePhases::phase_of(std::uint32_t robot_id) const {
  const std::uint64_t spread = static_cast<std::uint64_t>(robot_id) * kGoldenRatio64;
  // the top 32 bits as a fraction of the period
  return static_cast<long>(((spread >> 32) * static_cast<std::uint64_t>(steps_)) >> 32);
}

std::vector<std::uint32_t> FramePhases::due_at(const std::vector<std::uint32_t>& robot_ids, long step) const {
  std::vector<std::uint32_t> due;
  for (std::uint32_t id : robot_ids) {
    if (phase_of(id) == step) due.push_back(id);
  }
  return due;
}

}  // namespace picket::sim
