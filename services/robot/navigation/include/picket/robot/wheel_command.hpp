// the command every behaviour produces and the motion constants behind it (the thesis's, from
// picket/thesis/constants.hpp)
#pragma once

#include "picket/thesis/constants.hpp"

namespace picket::robot {

// left and right wheel angular speeds
struct WheelCommand {
  double left_rad_s{0.0};   // left wheel, positive drives forward
  double right_rad_s{0.0};  // right wheel, positive drives forward
};

// the motion constants shared by navigation and following
struct DriveConfig {
  double max_wheel_speed_rad_s{thesis::kMaxSpeed_rad_s};  // MAX_SPEED; outputs are clamped to +-this
  double cruise_fraction{thesis::kCruiseFraction};          // cruise = fraction * MAX_SPEED on both wheels
  double turn_delta_rad_s{thesis::kTurnDelta_rad_s};        // added to one wheel, taken from the other

  // cruise wheel speed, rad/s (the thesis's: kCruiseFraction * kMaxSpeed_rad_s)
  double cruise_rad_s() const { return cruise_fraction * max_wheel_speed_rad_s; }
};

}  // namespace picket::robot
