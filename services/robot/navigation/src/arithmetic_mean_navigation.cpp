// Algorithm 1, line by line after the thesis's Fig. 16-17 (line numbers are the thesis's)
#include "picket/robot/arithmetic_mean_navigation.hpp"

#include <algorithm>
#include <cmath>

namespace picket::robot {
namespace {

// keeps the cast to int defined for any input (the thesis's values are 0..1024)
constexpr double kRawCastLimit = 1.0e9;

// lines 64, 75, 100-103: the raw values are stored in `int leftobsmatrix[4]` / `rightobsmatrix[4]`
// before averaging, so the C code truncates them toward zero; a non-finite value reads as 0
int thesis_int_raw(double raw) {
  if (!std::isfinite(raw)) {
    return 0;
  }
  return static_cast<int>(std::clamp(raw, -kRawCastLimit, kRawCastLimit));
}

// lines 77-92 and 107-119: sum the values > 0, divide by how many; none -> the sum, i.e. 0
double side_mean_raw(const std::array<double, kSonarCount>& raw, std::size_t first) {
  double sum = 0.0;
  double count = 0.0;
  for (std::size_t i = first; i < first + kLeftSonarCount; ++i) {
    const int value = thesis_int_raw(raw[i]);
    if (value > 0) {
      sum += value;
      count += 1.0;
    }
  }
  return count > 0.0 ? sum / count : sum;
}

}  // namespace

std::string_view to_string(NavigationBranch branch) {
  switch (branch) {
    case NavigationBranch::kClear:
      return "clear";
    case NavigationBranch::kStraight:
      return "straight";
    case NavigationBranch::kTurnRight:
      return "turn_right";
    case NavigationBranch::kTurnLeft:
      return "turn_left";
  }
  return "unknown";
}

double sonar_raw_value(double range_m, const NavigationConfig& config) {
  if (std::isnan(range_m) || range_m >= config.sonar_max_range_m) {
    return 0.0;
  }
  const double range = std::max(range_m, 0.0);
  return config.sonar_max_value * (1.0 - range / config.sonar_max_range_m);
}

NavigationResult navigate_raw(const std::array<double, kSonarCount>& raw,
                              const NavigationConfig& config, const DriveConfig& drive) {
  NavigationResult out;
  out.raw = raw;
  const double cruise = drive.cruise_rad_s();
  // line 69: every step starts at cruise on both wheels
  out.wheels = {cruise, cruise};

  out.mean_raw_left = side_mean_raw(raw, 0);
  out.mean_raw_right = side_mean_raw(raw, kLeftSonarCount);
  // lines 124-128
  out.distance_left_m =
      config.sonar_max_range_m * (1.0 - out.mean_raw_left / config.sonar_max_value);
  out.distance_right_m =
      config.sonar_max_range_m * (1.0 - out.mean_raw_right / config.sonar_max_value);
  out.set_point_m = (out.distance_left_m + out.distance_right_m) / 2.0;

  // lines 130-140. As printed, line 137 closes the `else if` after `left_speed -= 0.5;`, which
  // would make `right_speed += 0.5` unconditional and leave one `}` too many at line 140 (it would
  // close the while loop before line 141). The brace count only balances if that `}` belongs after
  // line 138, which is also what the text of 3.3 describes: so the mirror branch is left -= 0.5,
  // right += 0.5; the inner `else` (line 139) is "inside the band: straight"; and when P >= 3.2
  // no branch runs and the wheels keep line 69's cruise speed.
  if (out.set_point_m < config.obstacle_trigger_m) {
    const double balance = out.set_point_m - out.distance_left_m;
    if (balance > config.balance_band_m) {
      out.branch = NavigationBranch::kTurnRight;
      out.wheels = {cruise + drive.turn_delta_rad_s, cruise - drive.turn_delta_rad_s};
    } else if (balance < -config.balance_band_m) {
      out.branch = NavigationBranch::kTurnLeft;
      out.wheels = {cruise - drive.turn_delta_rad_s, cruise + drive.turn_delta_rad_s};
    } else {
      out.branch = NavigationBranch::kStraight;
    }
  } else {
    out.branch = NavigationBranch::kClear;
  }

  // lines 141-149: the test is on the double values (not the truncated ints), strictly below 700.
  // When P >= 3.2 but some raw value >= 700 (one near echo on one side, nothing on the other), the
  // thesis neither steers (line 130 fails) nor pursues (line 151 fails): it keeps cruising straight
  // with line 69's speeds, and so do we.
  out.obstacle_mode = !std::all_of(raw.begin(), raw.end(), [&](double value) {
    return value < config.no_obstacle_raw;
  });
  return out;
}

NavigationResult navigate(const SonarScan& scan, const NavigationConfig& config,
                          const DriveConfig& drive) {
  std::array<double, kSonarCount> raw{};
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    raw[i] = sonar_raw_value(scan.range_m[i], config);
  }
  return navigate_raw(raw, config, drive);
}

}  // namespace picket::robot
