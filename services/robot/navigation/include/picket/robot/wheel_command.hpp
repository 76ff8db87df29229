// the thesis's wheel-speed constants and the command every behaviour produces
#pragma once

namespace picket::robot {

// thesis Fig. 14 line 21: `#define MAX_SPEED 5.24`
inline constexpr double kThesisMaxWheelSpeedRadS = 5.24;
// thesis Fig. 16 line 69: both wheels start every step at `0.5 * MAX_SPEED`
inline constexpr double kThesisCruiseFraction = 0.5;
// thesis Fig. 17 lines 134-138 and Fig. 20: every steering correction is +-0.5 rad/s on the wheels
inline constexpr double kThesisTurnDeltaRadS = 0.5;

// left and right wheel angular speeds
struct WheelCommand {
  double left_rad_s{0.0};   // left wheel, positive drives forward
  double right_rad_s{0.0};  // right wheel, positive drives forward
};

// the motion constants shared by navigation and following
struct DriveConfig {
  double max_wheel_speed_rad_s{kThesisMaxWheelSpeedRadS};  // MAX_SPEED; outputs are clamped to +-this
  double cruise_fraction{kThesisCruiseFraction};           // cruise = fraction * MAX_SPEED on both wheels
  double turn_delta_rad_s{kThesisTurnDeltaRadS};           // added to one wheel, taken from the other

  // cruise wheel speed, rad/s (thesis: 0.5 * 5.24 = 2.62)
  double cruise_rad_s() const { return cruise_fraction * max_wheel_speed_rad_s; }
};

}  // namespace picket::robot
