// wheel commands on their way into ODE: non-finite rejected, beyond the limit clamped, stale stopped
#pragma once

#include <cstdint>

namespace picket::sim {

enum class GateOutcome { kAccepted, kClamped, kRejected };

// the gate's answer for one command
struct GatedCommand {
  GateOutcome outcome{GateOutcome::kAccepted};  // what happened
  double left_rad_s{0.0};                        // speed to apply (only when not rejected)
  double right_rad_s{0.0};                       // speed to apply (only when not rejected)
};

// Checks one command against the wheel limit: NaN/inf -> rejected; |v| > limit -> clamped to +-limit.
GatedCommand gate_command(double left_rad_s, double right_rad_s, double max_wheel_speed_rad_s);

// the newest accepted command of one robot and the watchdog over it (times are sim time, as received)
class WheelWatchdog {
 public:
  explicit WheelWatchdog(double timeout_s) : timeout_s_(timeout_s) {}
  // Stores an accepted command received at sim time `received_s`.
  void accept(double left_rad_s, double right_rad_s, double received_s);
  // The speeds to apply at sim time `now_s`: the newest command, or zero once it is older than the
  // timeout (or none ever arrived).
  void speeds_at(double now_s, double& left_rad_s, double& right_rad_s) const;
  // True when the watchdog holds the wheels stopped at `now_s`.
  bool expired(double now_s) const;
  // Forgets the command (the process went offline): wheels stop at once.
  void clear();

 private:
  double timeout_s_;
  bool has_command_{false};
  double left_rad_s_{0.0};
  double right_rad_s_{0.0};
  double received_s_{0.0};
};

}  // namespace picket::sim
