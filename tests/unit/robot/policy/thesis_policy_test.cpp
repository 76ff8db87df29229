// the thesis's main loop end to end on constructed sonar scans and frames
#include "picket/robot/thesis_policy.hpp"

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

using test::clear_scan;
using test::kBluePaint;
using test::kGreenPaint;
using test::scan_from_raw;
using test::TestFrame;

constexpr double kCruise = 2.62;

// an obstacle 1 m ahead-left (raw 819 on so3): pursuit is off
SonarScan obstacle_scan() { return scan_from_raw({0, 0, 0, 819, 0, 0, 0, 0}); }

TEST_CASE("blob on the left: pursue, steer left", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  TestFrame frame(160, 120);
  frame.fill(10, 50, 20, 20, kBluePaint, 2500);
  const Decision d = policy.decide(clear_scan(), frame.view());
  CHECK(d.mode == Mode::kPursue);
  CHECK(d.segmented);
  CHECK(d.target == "blue");
  CHECK(*d.target_distance_m == Approx(2.5));
  CHECK(d.wheels.left_rad_s == Approx(kCruise - 0.5));
  CHECK(d.wheels.right_rad_s == Approx(kCruise + 0.5));
  REQUIRE(d.sightings.size() == 2);
  CHECK(d.sightings[0].pixels_left == 400);
}

TEST_CASE("blob on the right: steer right; centred: straight", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  TestFrame right(160, 120);
  right.fill(120, 50, 20, 20, kGreenPaint, 2500);
  const Decision r = policy.decide(clear_scan(), right.view());
  CHECK(r.target == "green");
  CHECK(r.wheels.left_rad_s == Approx(kCruise + 0.5));
  CHECK(r.wheels.right_rad_s == Approx(kCruise - 0.5));

  TestFrame centred(160, 120);
  centred.fill(70, 50, 20, 20, kGreenPaint, 2500);
  const Decision c = policy.decide(clear_scan(), centred.view());
  CHECK(c.mode == Mode::kPursue);
  CHECK(c.following->branch == FollowBranch::kStraight);
  CHECK(c.wheels.left_rad_s == Approx(kCruise));
  CHECK(c.wheels.right_rad_s == Approx(kCruise));
}

TEST_CASE("both intruders: the nearer is followed, switch when the other comes nearer",
          "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  TestFrame frame(160, 120);
  frame.fill(10, 50, 20, 20, kBluePaint, 4000);    // blue on the left, 4 m
  frame.fill(130, 50, 20, 20, kGreenPaint, 3000);  // green on the right, 3 m
  Decision d = policy.decide(clear_scan(), frame.view());
  CHECK(d.target == "green");
  CHECK(*d.target_distance_m == Approx(3.0));
  CHECK(d.following->branch == FollowBranch::kSteerRight);

  frame.fill(10, 50, 20, 20, kBluePaint, 3000);  // blue at the same distance: no switch
  d = policy.decide(clear_scan(), frame.view());
  CHECK(d.target == "green");

  frame.fill(10, 50, 20, 20, kBluePaint, 2999);  // blue 1 mm nearer: switch
  d = policy.decide(clear_scan(), frame.view());
  CHECK(d.target == "blue");
  CHECK(d.following->branch == FollowBranch::kSteerLeft);
}

TEST_CASE("nothing in view: search turn", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  TestFrame frame(160, 120);
  const Decision d = policy.decide(clear_scan(), frame.view());
  CHECK(d.mode == Mode::kSearch);
  CHECK_FALSE(d.target);
  CHECK_FALSE(d.target_distance_m);
  CHECK(d.wheels.left_rad_s == 0.0);
  CHECK(d.wheels.right_rad_s == Approx(kCruise));
}

TEST_CASE("a blob filling 10 % of the image: stop", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  TestFrame frame(160, 120);
  frame.fill(40, 40, 48, 40, kBluePaint, 1000);  // 1920 px = 10 % > 1757.8 (3000 of 32768)
  const Decision d = policy.decide(clear_scan(), frame.view());
  CHECK(d.mode == Mode::kStop);
  CHECK(d.target == "blue");
  CHECK(d.wheels.left_rad_s == 0.0);
  CHECK(d.wheels.right_rad_s == 0.0);
}

TEST_CASE("obstacle mode excludes pursuit; the switch back is immediate", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  TestFrame frame(160, 120);
  frame.fill(10, 50, 20, 20, kBluePaint, 2500);

  const Decision nav = policy.decide(obstacle_scan(), frame.view());
  CHECK(nav.mode == Mode::kNavigate);
  CHECK_FALSE(nav.segmented);
  CHECK(nav.sightings.empty());
  CHECK_FALSE(nav.target);
  // so3 raw 819 alone: dL = 1.001, dR = 5, P = 3.0005 < 3.2 and left nearer: turn right
  CHECK(nav.navigation.branch == NavigationBranch::kTurnRight);
  CHECK(nav.wheels.left_rad_s == Approx(kCruise + 0.5));
  CHECK(nav.wheels.right_rad_s == Approx(kCruise - 0.5));

  const Decision pursue = policy.decide(clear_scan(), frame.view());
  CHECK(pursue.mode == Mode::kPursue);
  CHECK(pursue.target == "blue");

  const Decision again = policy.decide(obstacle_scan(), frame.view());
  CHECK(again.mode == Mode::kNavigate);
}

TEST_CASE("with P < 3.2 but no raw >= 700, following corrects navigation's speeds",
          "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  // left 690 x4, right 100 x4: dL = 1.631, dR = 4.512, P = 3.071 < 3.2, turn right; all < 700
  const SonarScan scan = scan_from_raw({690, 690, 690, 690, 100, 100, 100, 100});
  TestFrame left(160, 120);
  left.fill(10, 50, 20, 20, kBluePaint, 2500);
  const Decision d = policy.decide(scan, left.view());
  CHECK(d.navigation.branch == NavigationBranch::kTurnRight);
  CHECK_FALSE(d.navigation.obstacle_mode);
  CHECK(d.mode == Mode::kPursue);
  // (2.62 + 0.5, 2.62 - 0.5) from navigation, then (-0.5, +0.5) toward the blob
  CHECK(d.wheels.left_rad_s == Approx(kCruise));
  CHECK(d.wheels.right_rad_s == Approx(kCruise));

  TestFrame right(160, 120);
  right.fill(130, 50, 20, 20, kBluePaint, 2500);
  const Decision r = policy.decide(scan, right.view());
  CHECK(r.wheels.left_rad_s == Approx(kCruise + 1.0));
  CHECK(r.wheels.right_rad_s == Approx(kCruise - 1.0));
}

TEST_CASE("a bad image is counted and answered with the search turn", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  const Decision d = policy.decide(clear_scan(), ImageView{});
  CHECK_FALSE(d.image_valid);
  CHECK(d.mode == Mode::kSearch);
  CHECK(d.wheels.left_rad_s == 0.0);
  CHECK(d.wheels.right_rad_s == Approx(kCruise));
  CHECK(policy.bad_frames() == 1);
}

TEST_CASE("the decision echoes the frame and sim time it answers", "[policy]") {
  ThesisPolicy policy{PolicyConfig{}};
  SonarScan scan = clear_scan();
  scan.frame = 42;
  scan.sim_time_s = 2.688;
  TestFrame frame(160, 120);
  const Decision d = policy.decide(scan, frame.view());
  CHECK(d.frame == 42);
  CHECK(d.sim_time_s == 2.688);
}

TEST_CASE("wheel speeds are clamped to the maximum wheel speed", "[policy]") {
  PolicyConfig config;
  config.drive.turn_delta_rad_s = 3.0;  // 2.62 + 3 + 3 would exceed 5.24
  ThesisPolicy policy{config};
  const SonarScan scan = scan_from_raw({690, 690, 690, 690, 100, 100, 100, 100});
  TestFrame right(160, 120);
  right.fill(130, 50, 20, 20, kBluePaint, 2500);
  const Decision d = policy.decide(scan, right.view());
  CHECK(d.wheels.left_rad_s == Approx(5.24));
  CHECK(d.wheels.right_rad_s == Approx(-3.38));
}

TEST_CASE("an HSV policy follows under dim light where the thesis policy searches",
          "[policy][lighting]") {
  TestFrame frame(160, 120, shade(test::kFloorGrey, 0.1125, {1, 1, 1}, 0.1625));
  frame.fill(10, 50, 20, 20, shade(kBluePaint, 0.1125, {1, 1, 1}, 0.1625), 2500);  // 25 %
  ThesisPolicy thesis{PolicyConfig{}};
  CHECK(thesis.decide(clear_scan(), frame.view()).mode == Mode::kSearch);
  PolicyConfig hsv;
  hsv.perception.colour_classes = {preset_colour_class("blue", ColourMethod::kHsv),
                                   preset_colour_class("green", ColourMethod::kHsv)};
  ThesisPolicy robust{hsv};
  const Decision d = robust.decide(clear_scan(), frame.view());
  CHECK(d.mode == Mode::kPursue);
  CHECK(d.target == "blue");
}

TEST_CASE("masks are exposed through the policy when asked for", "[policy]") {
  PolicyConfig config;
  config.perception.produce_masks = true;
  const auto policy = make_policy("thesis", config);
  TestFrame frame(160, 120);
  frame.fill(10, 50, 20, 20, kBluePaint, 2500);
  policy->decide(clear_scan(), frame.view());
  REQUIRE(policy->masks().size() == 2);
  CHECK(cv::countNonZero(policy->masks()[0]) == 400);
}

TEST_CASE("make_policy knows 'thesis' and lists the valid names otherwise", "[policy]") {
  const auto policy = make_policy("thesis", PolicyConfig{});
  CHECK(policy->name() == "thesis");
  CHECK(policy_names() == std::vector<std::string>{"picket", "braitenberg", "thesis"});
  CHECK_THROWS_WITH(make_policy("nope", PolicyConfig{}),
                    Catch::Contains("unknown policy 'nope'") && Catch::Contains("thesis"));
  PolicyConfig bad;
  bad.navigation.balance_band_m = -1.0;
  CHECK_THROWS_AS(make_policy("thesis", bad), PolicyConfigError);
  CHECK(to_string(Mode::kSearch) == "search");
}

}  // namespace
}  // namespace picket::robot
