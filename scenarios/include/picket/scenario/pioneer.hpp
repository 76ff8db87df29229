// where a Pioneer 3-DX's sonars sit on the robot: the one table the simulator's sonar casts from and the
// ROS 2 bridge publishes as static transforms (base_link -> robot_N/soK), so both always agree.
// Header-only (picket_thesis's include directory): no ODE, no scenario loader.
#pragma once

#include <array>
#include <cstddef>

namespace picket::scenario {

inline constexpr std::size_t kPioneerSonarCount = 8;

// where a sonar sits on the robot (robot frame: x forward, y left, origin mid-axle on the floor)
struct SonarMount {
  double x_m;        // position
  double y_m;        // position
  double angle_deg;  // beam axis, counter-clockwise from forward
};

// SEED.md: so0 on the left side (+90 deg) round the front to so7 on the right side (-90 deg)
inline constexpr std::array<SonarMount, kPioneerSonarCount> kPioneerSonars{{{0.061, 0.140, 90.0},
                                                                            {0.110, 0.121, 50.0},
                                                                            {0.146, 0.079, 30.0},
                                                                            {0.164, 0.028, 10.0},
                                                                            {0.164, -0.028, -10.0},
                                                                            {0.146, -0.079, -30.0},
                                                                            {0.110, -0.121, -50.0},
                                                                            {0.061, -0.140, -90.0}}};
// the sonar ring's height above the floor (SEED.md)
inline constexpr double kSonarHeight_m = 0.11;

}  // namespace picket::scenario
