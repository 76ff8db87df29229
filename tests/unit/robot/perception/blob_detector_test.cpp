// the picket policy's blob detector: one sighting per blob, specks ignored, depth percentile, and
// the HSV classes holding from 25 % to 200 % of the default light and under coloured light
#include <catch2/catch.hpp>

#include "picket/robot/blob_detector.hpp"
#include "picket/robot/depth_obstacles.hpp"
#include "picket/robot/lighting_model.hpp"

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

using test::TestFrame;

std::vector<ColourClass> hsv_classes() {
  return {preset_colour_class("blue", ColourMethod::kHsv), preset_colour_class("green", ColourMethod::kHsv)};
}

std::vector<ColourSighting> detect(const TestFrame& frame, BlobDetectorConfig config = {}) {
  BlobDetector detector(hsv_classes(), config);
  std::vector<ColourSighting> out;
  REQUIRE(detector.detect(frame.view(), out));
  return out;
}

}  // namespace

TEST_CASE("blobs: two intruders of one colour are two sightings, each with its own centroid and depth",
          "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(10, 40, 20, 30, test::kBluePaint, 2500);
  frame.fill(110, 45, 16, 24, test::kBluePaint, 4000);
  frame.fill(60, 50, 12, 20, test::kGreenPaint, 3000);
  const auto out = detect(frame);
  REQUIRE(out.size() == 3);
  CHECK(out[0].name == "blue");
  CHECK(out[1].name == "blue");
  CHECK(out[2].name == "green");
  CHECK(out[0].centroid_x_px == Approx(19.5));  // left to right within a class
  CHECK(out[1].centroid_x_px == Approx(117.5));
  CHECK(out[0].total_pixels() == 600);
  CHECK(*out[0].distance_m == Approx(2.5));
  CHECK(*out[1].distance_m == Approx(4.0));
  CHECK(out[1].pixels_left == 0);
  CHECK(out[1].box.width == 16);
}

TEST_CASE("blobs: specks are ignored and the depth is a low percentile, robust to stray pixels", "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(20, 20, 2, 2, test::kBluePaint, 1000);  // a 4-pixel speck
  frame.fill(80, 40, 20, 20, test::kBluePaint, 3000);
  frame.set_depth(85, 45, 500);  // one stray near reading inside the blob
  frame.set_depth(86, 45, 0);    // and a hole
  const auto out = detect(frame);
  REQUIRE(out.size() == 1);
  CHECK(*out[0].distance_m == Approx(3.0));  // the thesis's minimum would say 0.5 m
  CHECK(out[0].box.x == 80);
}

TEST_CASE("blobs: HSV finds every blob, whole, from 25 % to 200 % of the default light and under tints",
          "[perception]") {
  // the renderer's default light: ambient 0.45, directional 0.65 (lighting_model.hpp)
  const std::vector<LightColour> tints{{1, 1, 1}, {1, 0.8, 0.6}, {0.6, 0.8, 1}, {1, 0.7, 0.4}, {0.4, 0.7, 1}};
  for (double brightness : {0.25, 0.5, 1.0, 2.0}) {
    for (const LightColour& tint : tints) {
      for (double lambert : {0.0, 0.5, 1.0}) {
        INFO("brightness " << brightness << " lambert " << lambert << " tint " << tint[0] << "," << tint[1] << ","
                           << tint[2]);
        auto lit = [&](const Rgb8& albedo) { return shade(albedo, 0.45 * brightness, tint, 0.65 * brightness * lambert); };
        TestFrame frame(160, 120, lit(test::kFloorGrey));
        frame.fill(0, 0, 160, 40, lit(test::kWallBeige), 8000);
        frame.fill(0, 40, 50, 30, lit(test::kObstacleBrown), 3000);
        // an intruder's lit face beside its shaded face: one blob
        frame.fill(60, 40, 10, 30, lit(test::kBluePaint), 3000);
        frame.fill(70, 40, 10, 30, shade(test::kBluePaint, 0.45 * brightness, tint, 0.0), 3100);
        frame.fill(120, 45, 14, 20, lit(test::kGreenPaint), 4000);
        const auto out = detect(frame);
        REQUIRE(out.size() == 2);
        CHECK(out[0].name == "blue");
        CHECK(out[0].total_pixels() == 600);
        CHECK(out[1].name == "green");
        CHECK(out[1].total_pixels() == 280);
      }
    }
  }
}

TEST_CASE("blobs: an unusable view is no sighting and false", "[perception]") {
  BlobDetector detector(hsv_classes(), {});
  std::vector<ColourSighting> out{ColourSighting{}};
  CHECK_FALSE(detector.detect(ImageView{}, out));
  CHECK(out.empty());
}

TEST_CASE("depth obstacles: a wall is a point per band; the floor is not an obstacle", "[perception]") {
  // a 160x120 frame with square pixels: fx 147 px; the floor below the horizon at its true depth
  TestFrame frame(160, 120, test::kFloorGrey, 0);
  const double f = 147.0;
  for (int y = 61; y < 120; ++y) {
    const double z = 0.32 / ((y + 0.5 - 60.0) / f);
    for (int x = 0; x < 160; ++x) frame.set_depth(x, y, static_cast<std::uint16_t>(std::min(z, 9.0) * 1000.0));
  }
  ImageView view = frame.view();
  view.fx_px = f;
  view.cx_px = 80.0;
  std::vector<DepthPoint> pts;
  depth_obstacle_points(view, DepthObstacleConfig{}, pts);
  CHECK(pts.empty());
  // a wall 1.0 m ahead in the left half of the image, rows 20..70
  for (int y = 20; y < 70; ++y) {
    for (int x = 0; x < 80; ++x) frame.set_depth(x, y, 1000);
  }
  view = frame.view();
  view.fx_px = f;
  view.cx_px = 80.0;
  depth_obstacle_points(view, DepthObstacleConfig{}, pts);
  REQUIRE(pts.size() == 10);
  for (const DepthPoint& p : pts) {
    CHECK(p.x_m == Approx(1.05));
    CHECK(p.y_m > 0.0);
  }
}

}  // namespace picket::robot
