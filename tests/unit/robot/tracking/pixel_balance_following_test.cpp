// Algorithm 3's following rule (thesis Fig. 20): steer, equal, search, stop, and threshold scaling
#include "picket/robot/pixel_balance_following.hpp"

#include <catch2/catch.hpp>

namespace picket::robot {
namespace {

constexpr double kCruise = 2.62;
constexpr WheelCommand kCruising{kCruise, kCruise};
constexpr double kSmall = 160.0 * 120.0;  // 19200 pixels: min 5.859, max 1757.8
constexpr double kLarge = 320.0 * 240.0;  // 76800 pixels: min 23.4375, max 7031.25

FollowResult follow(int left, int right, double image_pixels = kSmall,
                    WheelCommand base = kCruising) {
  return follow_pixel_balance(left, right, image_pixels, base, FollowingConfig{}, DriveConfig{});
}

TEST_CASE("thresholds scale with the image: value * w * h / 32768", "[tracking]") {
  CHECK(scaled_pixel_threshold(thesis::kSearchBelowPixels, 256, 128) == 10.0);
  CHECK(scaled_pixel_threshold(thesis::kStopAbovePixels, 256, 128) == 3000.0);
  CHECK(scaled_pixel_threshold(thesis::kSearchBelowPixels, 160, 120) == Approx(5.859375));
  CHECK(scaled_pixel_threshold(thesis::kStopAbovePixels, 160, 120) == Approx(1757.8125));
  CHECK(scaled_pixel_threshold(thesis::kSearchBelowPixels, 320, 240) == 23.4375);
  CHECK(scaled_pixel_threshold(thesis::kStopAbovePixels, 320, 240) == 7031.25);
}

TEST_CASE("more pixels on the left: steer left by +-0.5 around the base", "[tracking]") {
  const FollowResult r = follow(30, 10);
  CHECK(r.branch == FollowBranch::kSteerLeft);
  CHECK(r.wheels.left_rad_s == Approx(kCruise - 0.5));
  CHECK(r.wheels.right_rad_s == Approx(kCruise + 0.5));
}

TEST_CASE("more pixels on the right: steer right", "[tracking]") {
  const FollowResult r = follow(10, 30);
  CHECK(r.branch == FollowBranch::kSteerRight);
  CHECK(r.wheels.left_rad_s == Approx(kCruise + 0.5));
  CHECK(r.wheels.right_rad_s == Approx(kCruise - 0.5));
}

TEST_CASE("the +-0.5 is added to navigation's speeds, as in the thesis", "[tracking]") {
  const WheelCommand turning_right{kCruise + 0.5, kCruise - 0.5};
  const FollowResult left = follow(30, 10, kSmall, turning_right);
  CHECK(left.wheels.left_rad_s == Approx(kCruise));
  CHECK(left.wheels.right_rad_s == Approx(kCruise));
  const FollowResult right = follow(10, 30, kSmall, turning_right);
  CHECK(right.wheels.left_rad_s == Approx(kCruise + 1.0));
  CHECK(right.wheels.right_rad_s == Approx(kCruise - 1.0));
  // equal halves *set* cruise, whatever the base was
  const FollowResult equal = follow(20, 20, kSmall, turning_right);
  CHECK(equal.branch == FollowBranch::kStraight);
  CHECK(equal.wheels.left_rad_s == Approx(kCruise));
  CHECK(equal.wheels.right_rad_s == Approx(kCruise));
}

TEST_CASE("too few pixels (or none): search turn, left 0 and right cruise", "[tracking]") {
  for (const auto& [left, right] : {std::pair{0, 0}, std::pair{5, 0}, std::pair{2, 3}}) {
    const FollowResult r = follow(left, right);
    CHECK(r.branch == FollowBranch::kSearch);
    CHECK(r.wheels.left_rad_s == 0.0);
    CHECK(r.wheels.right_rad_s == Approx(kCruise));
  }
  CHECK(follow(6, 0).branch == FollowBranch::kSteerLeft);  // 6 > 5.86: no longer searching
}

TEST_CASE("too many pixels: stop", "[tracking]") {
  const FollowResult r = follow(1000, 758);  // 1758 > 1757.8
  CHECK(r.branch == FollowBranch::kStop);
  CHECK(r.wheels.left_rad_s == 0.0);
  CHECK(r.wheels.right_rad_s == 0.0);
  CHECK(follow(1000, 757).branch == FollowBranch::kSteerLeft);  // 1757 < 1757.8
}

TEST_CASE("thresholds at 320x240 are 23.4375 and 7031.25 pixels", "[tracking]") {
  CHECK(follow(23, 0, kLarge).branch == FollowBranch::kSearch);
  CHECK(follow(24, 0, kLarge).branch == FollowBranch::kSteerLeft);
  CHECK(follow(3516, 3515, kLarge).branch == FollowBranch::kSteerLeft);  // 7031
  CHECK(follow(3516, 3516, kLarge).branch == FollowBranch::kStop);       // 7032
  CHECK(to_string(FollowBranch::kStop) == "stop");
}

}  // namespace
}  // namespace picket::robot
