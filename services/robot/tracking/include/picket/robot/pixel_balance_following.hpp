// the thesis's Algorithm 3 part two: follow the chosen intruder by balancing its pixels between
// the image halves, search when it is too small, stop when it is too big (its Fig. 12, Fig. 20)
#pragma once

#include <string_view>

#include "picket/robot/wheel_command.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::robot {

// Scales a pixel count given for a reference image to a width x height image:
// value * (width * height) / reference_pixels.
double scaled_pixel_threshold(double value, int width_px, int height_px,
                              double reference_pixels = thesis::kReferenceImagePixels);

// pixel thresholds of the following rule, given for a reference image size; the defaults are the
// thesis's own (picket/thesis/constants.hpp: Fig. 20's search and stop counts, Fig. 18's total_pixel)
struct FollowingConfig {
  double min_pixels{thesis::kSearchBelowPixels};                 // fewer (scaled): search turn
  double max_pixels{thesis::kStopAbovePixels};                   // more (scaled): stop
  double reference_image_pixels{thesis::kReferenceImagePixels};  // image size the two counts are for
};

// which rule of Fig. 20 set the wheels (the later rules override the earlier ones)
enum class FollowBranch {
  kSteerLeft,   // more pixels in the left half
  kSteerRight,  // more pixels in the right half
  kStraight,    // equal halves
  kSearch,      // total < min (scaled): pivot left on the left wheel (left 0, right cruise)
  kStop,        // total > max (scaled): close enough, stop
};

// short lowercase name of a branch, for logs and telemetry
std::string_view to_string(FollowBranch branch);

// the outcome of one following step
struct FollowResult {
  FollowBranch branch{FollowBranch::kSearch};  // which rule fired
  WheelCommand wheels;                         // the wheel speeds it asks for
  int total_pixels{0};                         // left + right
  double min_pixels{0.0};                      // scaled search threshold used
  double max_pixels{0.0};                      // scaled stop threshold used
};

// One step of Fig. 20. `base` is the speed the wheels already hold (the thesis adds its +-0.5 to
// whatever navigation left in left_speed/right_speed); `image_pixels` scales the thresholds.
FollowResult follow_pixel_balance(int pixels_left, int pixels_right, double image_pixels,
                                  const WheelCommand& base, const FollowingConfig& config,
                                  const DriveConfig& drive);

}  // namespace picket::robot
