// the thesis's Algorithm 1: arithmetic-mean navigation between obstacles (its 3.3, Fig. 16-17),
// computed on Webots-style raw sonar values exactly as its C code does
#pragma once

#include <array>
#include <string_view>

#include "picket/robot/sonar_scan.hpp"
#include "picket/robot/wheel_command.hpp"

namespace picket::robot {

// thesis Fig. 14 line 18: `#define MAX_SENSOR_VALUE 1024` (raw value at 0 m)
inline constexpr double kThesisSonarMaxValue = 1024.0;
// thesis line 124: `distance = 5.0 * (1.0 - average / MAX_SENSOR_VALUE)` (raw value 0 at 5 m)
inline constexpr double kThesisSonarMaxRangeM = 5.0;
// thesis line 130: `if (robot_set_value < 3.2)`: obstacles are around, steer
inline constexpr double kThesisObstacleTriggerM = 3.2;
// thesis lines 133, 136: `robot_set_value - distance_left > 0.015` / `< -0.015`
inline constexpr double kThesisBalanceBandM = 0.015;
// thesis lines 141-149: `find_target` iff every raw value `< 700.0`
inline constexpr double kThesisNoObstacleRaw = 700.0;

// thresholds of Algorithm 1
struct NavigationConfig {
  double sonar_max_value{kThesisSonarMaxValue};       // raw value of a sonar at 0 m
  double sonar_max_range_m{kThesisSonarMaxRangeM};    // range at which the raw value reaches 0
  double obstacle_trigger_m{kThesisObstacleTriggerM}; // steer only when the set point P is nearer
  double balance_band_m{kThesisBalanceBandM};         // |P - dL| within this: go straight
  double no_obstacle_raw{kThesisNoObstacleRaw};       // "no obstacle" iff every raw value is below
};

// which branch of thesis lines 130-140 produced the wheel speeds
enum class NavigationBranch {
  kClear,      // P >= trigger: the wheels keep the cruise speed of line 69
  kStraight,   // P < trigger and |P - dL| <= band
  kTurnRight,  // P - dL > band: the left obstacle is nearer
  kTurnLeft,   // P - dL < -band: the right obstacle is nearer
};

// short lowercase name of a branch, for logs and telemetry
std::string_view to_string(NavigationBranch branch);

// everything one step of Algorithm 1 computed
struct NavigationResult {
  std::array<double, kSonarCount> raw{};  // Webots-style raw value per sonar
  double mean_raw_left{0.0};              // mean of the left raw values > 0 (0 if none)
  double mean_raw_right{0.0};             // mean of the right raw values > 0 (0 if none)
  double distance_left_m{0.0};            // dL = 5 (1 - mean_raw_left / 1024)
  double distance_right_m{0.0};           // dR = 5 (1 - mean_raw_right / 1024)
  double set_point_m{0.0};                // P = (dL + dR) / 2
  bool obstacle_mode{false};              // some raw value >= no_obstacle_raw: pursuit is off
  NavigationBranch branch{NavigationBranch::kClear};  // which rule fired
  WheelCommand wheels;                    // the wheel speeds Algorithm 1 asks for
};

// Webots raw value of a sonar reading `range_m`: max_value * (1 - d / max_range) for 0 <= d <
// max_range, 0 for no echo (+inf, NaN) or d >= max_range; negative ranges read as 0 m.
double sonar_raw_value(double range_m, const NavigationConfig& config);

// One step of Algorithm 1 on raw sonar values (so0..so7); never throws.
NavigationResult navigate_raw(const std::array<double, kSonarCount>& raw,
                              const NavigationConfig& config, const DriveConfig& drive);

// One step of Algorithm 1 on a scan of ranges, converted with sonar_raw_value; never throws.
NavigationResult navigate(const SonarScan& scan, const NavigationConfig& config,
                          const DriveConfig& drive);

}  // namespace picket::robot
