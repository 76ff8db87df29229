// the thesis's while loop (its lines 66-249), one call per control step
#include "picket/robot/thesis_policy.hpp"

#include <algorithm>

namespace picket::robot {
namespace {

const PolicyConfig& validated(const PolicyConfig& config) {
  validate(config);
  return config;
}

// the thesis never exceeds MAX_SPEED (at most 2.62 + 0.5 + 0.5); a custom config could
WheelCommand clamped(const WheelCommand& wheels, double max_rad_s) {
  return {std::clamp(wheels.left_rad_s, -max_rad_s, max_rad_s),
          std::clamp(wheels.right_rad_s, -max_rad_s, max_rad_s)};
}

Mode mode_of(FollowBranch branch) {
  switch (branch) {
    case FollowBranch::kSearch:
      return Mode::kSearch;
    case FollowBranch::kStop:
      return Mode::kStop;
    case FollowBranch::kSteerLeft:
    case FollowBranch::kSteerRight:
    case FollowBranch::kStraight:
      return Mode::kPursue;
  }
  return Mode::kPursue;
}

}  // namespace

ThesisPolicy::ThesisPolicy(const PolicyConfig& config)
    : config_(validated(config)), segmenter_(config_.perception) {}

Decision ThesisPolicy::decide(const SonarScan& sonar, const ImageView& image) {
  Decision out;
  out.frame = sonar.frame;
  out.sim_time_s = sonar.sim_time_s;
  const double max_speed = config_.drive.max_wheel_speed_rad_s;

  // lines 68-149: navigation runs every step and leaves its speeds in left/right_speed
  out.navigation = navigate(sonar, config_.navigation, config_.drive);
  if (out.navigation.obstacle_mode) {
    // line 151 `if (find_target)` fails: the camera is not looked at, navigation's speeds stand
    // (the selector is not updated, so its target survives the obstacle; the thesis has no memory
    // at all, and ours only matters on exact ties)
    out.mode = Mode::kNavigate;
    out.wheels = clamped(out.navigation.wheels, max_speed);
    return out;
  }

  // lines 152-226: segmentation of both halves, nearest depth per colour
  out.segmented = true;
  out.image_valid = segmenter_.segment(image, out.sightings);
  double image_pixels = static_cast<double>(image.pixel_count());
  if (!out.image_valid) {
    // a bad frame sees nothing: with the unscaled thresholds the step below becomes the search turn
    ++bad_frames_;
    image_pixels = config_.following.reference_image_pixels;
  }

  // Fig. 20 first half: probability of danger
  out.target = selector_.update(out.sightings);
  int pixels_left = 0;
  int pixels_right = 0;
  if (out.target) {
    for (const ColourSighting& s : out.sightings) {
      if (s.name == *out.target) {
        pixels_left = s.pixels_left;
        pixels_right = s.pixels_right;
        out.target_distance_m = s.distance_m;
        if (s.visible() && image.has_intrinsics()) out.target_bearing_rad = image.bearing_of_column(s.centroid_x_px);
        break;
      }
    }
  }

  // Fig. 20 second half: pixel balance on top of navigation's speeds
  const FollowResult follow = follow_pixel_balance(pixels_left, pixels_right, image_pixels,
                                                   out.navigation.wheels, config_.following,
                                                   config_.drive);
  out.following = follow;
  out.mode = mode_of(follow.branch);
  out.wheels = clamped(follow.wheels, max_speed);
  return out;
}

}  // namespace picket::robot
