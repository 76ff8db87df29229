// Fig. 20 of the thesis, in its order: steer, equal, search, stop
#include "picket/robot/pixel_balance_following.hpp"

namespace picket::robot {

double scaled_pixel_threshold(double value, int width_px, int height_px, double reference_pixels) {
  return value * (static_cast<double>(width_px) * height_px) / reference_pixels;
}

std::string_view to_string(FollowBranch branch) {
  switch (branch) {
    case FollowBranch::kSteerLeft:
      return "steer_left";
    case FollowBranch::kSteerRight:
      return "steer_right";
    case FollowBranch::kStraight:
      return "straight";
    case FollowBranch::kSearch:
      return "search";
    case FollowBranch::kStop:
      return "stop";
  }
  return "unknown";
}

FollowResult follow_pixel_balance(int pixels_left, int pixels_right, double image_pixels,
                                  const WheelCommand& base, const FollowingConfig& config,
                                  const DriveConfig& drive) {
  FollowResult out;
  out.total_pixels = pixels_left + pixels_right;
  out.min_pixels = config.min_pixels * image_pixels / config.reference_image_pixels;
  out.max_pixels = config.max_pixels * image_pixels / config.reference_image_pixels;
  const double cruise = drive.cruise_rad_s();
  const double delta = drive.turn_delta_rad_s;

  // `detected_pixel_right < detected_pixel_left`: left_speed -= 0.5, right_speed += 0.5 (on top of
  // what navigation left there), i.e. turn toward the left half
  if (pixels_right < pixels_left) {
    out.branch = FollowBranch::kSteerLeft;
    out.wheels = {base.left_rad_s - delta, base.right_rad_s + delta};
  } else if (pixels_right > pixels_left) {
    out.branch = FollowBranch::kSteerRight;
    out.wheels = {base.left_rad_s + delta, base.right_rad_s - delta};
  } else {
    // equal: both wheels are *set* to cruise, whatever navigation did
    out.branch = FollowBranch::kStraight;
    out.wheels = {cruise, cruise};
  }
  // `detected_pixel < 10`: left 0, right 0.5 MAX_SPEED. This also fires when no intruder is chosen
  // at all (the thesis then leaves both counts at 0), so "nothing in view" is a search turn.
  if (out.total_pixels < out.min_pixels) {
    out.branch = FollowBranch::kSearch;
    out.wheels = {0.0, cruise};
  }
  // `detected_pixel > 3000`: stop
  if (out.total_pixels > out.max_pixels) {
    out.branch = FollowBranch::kStop;
    out.wheels = {0.0, 0.0};
  }
  return out;
}

}  // namespace picket::robot
