#include "picket/sim/command_gate.hpp"

#include <algorithm>
#include <cmath>

namespace picket::sim {

GatedCommand gate_command(double left_rad_s, double right_rad_s, double max_wheel_speed_rad_s) {
  GatedCommand g;
  if (!std::isfinite(left_rad_s) || !std::isfinite(right_rad_s)) {
    g.outcome = GateOutcome::kRejected;
    return g;
  }
  g.left_rad_s = std::clamp(left_rad_s, -max_wheel_speed_rad_s, max_wheel_speed_rad_s);
  g.right_rad_s = std::clamp(right_rad_s, -max_wheel_speed_rad_s, max_wheel_speed_rad_s);
  const bool clamped = g.left_rad_s != left_rad_s || g.right_rad_s != right_rad_s;
  g.outcome = clamped ? GateOutcome::kClamped : GateOutcome::kAccepted;
  return g;
}

void WheelWatchdog::accept(double left_rad_s, double right_rad_s, double received_s) {
  has_command_ = true;
  left_rad_s_ = left_rad_s;
  right_rad_s_ = right_rad_s;
  received_s_ = received_s;
}

bool WheelWatchdog::expired(double now_s) const { return !has_command_ || now_s - received_s_ > timeout_s_; }

void WheelWatchdog::speeds_at(double now_s, double& left_rad_s, double& right_rad_s) const {
  if (expired(now_s)) {
    left_rad_s = 0.0;
    right_rad_s = 0.0;
    return;
  }
  left_rad_s = left_rad_s_;
  right_rad_s = right_rad_s_;
}

void WheelWatchdog::clear() { has_command_ = false; }

}  // namespace picket::sim
