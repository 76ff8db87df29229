// the thesis's Algorithm 1: arithmetic-mean navigation between obstacles (its 3.3, Fig. 16-17),
// computed on Webots-style raw sonar values exactly as its C code does
#pragma once

#include <array>
#include <string_view>

#include "picket/robot/sonar_scan.hpp"
#include "picket/robot/wheel_command.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::robot {

// thresholds of Algorithm 1; the defaults are the thesis's own (picket/thesis/constants.hpp cites each:
// MAX_SENSOR_VALUE, the range of its raw-to-metres line 124, the trigger of line 130, the band of lines
// 133/136, the "no obstacle" bound of lines 141-149)
struct NavigationConfig {
  double sonar_max_value{thesis::kSonarMaxValue};        // raw value of a sonar at 0 m
  double sonar_max_range_m{thesis::kSonarRange_m};       // range at which the raw value reaches 0
  double obstacle_trigger_m{thesis::kObstacleTrigger_m}; // steer only when the set point P is nearer
  double balance_band_m{thesis::kBalanceBand_m};         // |P - dL| within this: go straight
  double no_obstacle_raw{thesis::kNoObstacleRaw};        // "no obstacle" iff every raw value is below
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
