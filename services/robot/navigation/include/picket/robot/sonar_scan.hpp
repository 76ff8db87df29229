// one frame of the Pioneer 3-DX's eight front sonars, as the robot receives it
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "picket/thesis/constants.hpp"

namespace picket::robot {

// so0..so7: so0..so3 are the left side, so4..so7 the right side (thesis Fig. 16-17 lines 73-104)
inline constexpr std::size_t kSonarCount = 8;
inline constexpr std::size_t kLeftSonarCount = 4;

// sonar headings, degrees, positive to the left (so0 on the left ... so7 on the right): the Pioneer's
// ring (picket/thesis/constants.hpp)
inline constexpr std::array<double, kSonarCount> kSonarHeadingDeg = [] {
  static_assert(thesis::kPioneerSonars.size() == kSonarCount);
  std::array<double, kSonarCount> deg{};
  for (std::size_t i = 0; i < kSonarCount; ++i) deg[i] = thesis::kPioneerSonars[i].angle_deg;
  return deg;
}();

// ranges in metres, +inf when a sonar hears no echo
struct SonarScan {
  std::array<double, kSonarCount> range_m{};  // so0..so7; +inf = no echo
  std::uint64_t frame{0};                     // simulator frame number
  double sim_time_s{0.0};                     // simulator time of the frame
  bool has_odom{false};                       // the pose below is valid
  double odom_x_m{0.0};                       // wheel odometry: pose in the arena frame
  double odom_y_m{0.0};
  double odom_yaw_rad{0.0};
};

}  // namespace picket::robot
