// Algorithm 2 on constructed frames: halves, centroid, box, nearest depth, masks, thresholds
#include "picket/robot/colour_segmenter.hpp"

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

using test::kBluePaint;
using test::kGreenPaint;
using test::TestFrame;

const ColourSighting& find(const std::vector<ColourSighting>& all, const std::string& name) {
  for (const ColourSighting& s : all) {
    if (s.name == name) {
      return s;
    }
  }
  FAIL("no sighting named " << name);
  return all.front();
}

TEST_CASE("thesis RGB thresholds are the strict inequalities of Fig. 18", "[perception]") {
  const ColourClass blue = preset_colour_class("blue", ColourMethod::kThesisRgb);
  const ColourClass green = preset_colour_class("green", ColourMethod::kThesisRgb);
  // blue: b > 130 && r < 134 && g < 134
  CHECK(blue.rgb.contains(133, 133, 131));
  CHECK_FALSE(blue.rgb.contains(133, 133, 130));
  CHECK_FALSE(blue.rgb.contains(134, 0, 255));
  CHECK_FALSE(blue.rgb.contains(0, 134, 255));
  // green: g > 161 && r < 116 && b < 116
  CHECK(green.rgb.contains(115, 162, 115));
  CHECK_FALSE(green.rgb.contains(115, 161, 115));
  CHECK_FALSE(green.rgb.contains(116, 255, 0));
  CHECK_FALSE(green.rgb.contains(0, 255, 116));
  CHECK_THROWS_AS(preset_colour_class("red", ColourMethod::kThesisRgb), std::invalid_argument);
  CHECK(preset_colour_class("red", ColourMethod::kHsv).hsv.h_min > 90);  // wraps through 0
}

TEST_CASE("blue only, on the left: counts, centroid, box and distance", "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(10, 50, 20, 20, kBluePaint, 2500);
  ColourSegmenter seg(thesis_colour_classes());
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  REQUIRE(out.size() == 2);
  const ColourSighting& blue = find(out, "blue");
  CHECK(blue.pixels_left == 400);
  CHECK(blue.pixels_right == 0);
  CHECK(blue.centroid_x_px == Approx(19.5));
  CHECK(blue.centroid_y_px == Approx(59.5));
  CHECK(blue.box.x == 10);
  CHECK(blue.box.y == 50);
  CHECK(blue.box.width == 20);
  CHECK(blue.box.height == 20);
  REQUIRE(blue.distance_m);
  CHECK(*blue.distance_m == Approx(2.5));
  const ColourSighting& green = find(out, "green");
  CHECK_FALSE(green.visible());
  CHECK_FALSE(green.distance_m);
}

TEST_CASE("green only, on the right", "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(120, 10, 10, 30, kGreenPaint, 4100);
  ColourSegmenter seg(thesis_colour_classes());
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  CHECK_FALSE(find(out, "blue").visible());
  const ColourSighting& green = find(out, "green");
  CHECK(green.pixels_left == 0);
  CHECK(green.pixels_right == 300);
  CHECK(*green.distance_m == Approx(4.1));
}

TEST_CASE("both colours at different depths are measured separately", "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(10, 40, 20, 20, kBluePaint, 3000);
  frame.fill(100, 40, 20, 20, kGreenPaint, 2000);
  ColourSegmenter seg(thesis_colour_classes());
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  CHECK(*find(out, "blue").distance_m == Approx(3.0));
  CHECK(*find(out, "green").distance_m == Approx(2.0));
}

TEST_CASE("the split is at width / 2: column width/2 belongs to the right half", "[perception]") {
  SECTION("even width") {
    TestFrame frame(160, 120);
    frame.fill(70, 0, 20, 10, kBluePaint, 2000);  // columns 70..79 left, 80..89 right
    ColourSegmenter seg(thesis_colour_classes());
    std::vector<ColourSighting> out;
    REQUIRE(seg.segment(frame.view(), out));
    CHECK(out[0].pixels_left == 100);
    CHECK(out[0].pixels_right == 100);
  }
  SECTION("odd width: half = 80, the right half gets the extra column") {
    TestFrame frame(161, 10);
    frame.fill(80, 0, 1, 10, kBluePaint, 2000);
    ColourSegmenter seg(thesis_colour_classes());
    std::vector<ColourSighting> out;
    REQUIRE(seg.segment(frame.view(), out));
    CHECK(out[0].pixels_left == 0);
    CHECK(out[0].pixels_right == 10);
  }
}

TEST_CASE("depth 0 (no reading) is skipped when taking the nearest depth", "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(10, 10, 10, 10, kBluePaint, 3000);
  frame.set_depth(12, 12, 0);
  frame.set_depth(13, 13, 0);
  frame.set_depth(15, 15, 1500);
  ColourSegmenter seg(thesis_colour_classes());
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  REQUIRE(out[0].distance_m);
  CHECK(*out[0].distance_m == Approx(1.5));

  SECTION("every pixel without depth: pixels but no distance") {
    frame.fill(10, 10, 10, 10, kBluePaint, 0);
    REQUIRE(seg.segment(frame.view(), out));
    CHECK(out[0].total_pixels() == 100);
    CHECK_FALSE(out[0].distance_m);
  }
  SECTION("no depth buffer at all") {
    ImageView view = frame.view();
    view.depth_mm = nullptr;
    REQUIRE(seg.segment(view, out));
    CHECK(out[0].total_pixels() == 100);
    CHECK_FALSE(out[0].distance_m);
  }
}

TEST_CASE("masks are binary, one per class, and match the counts", "[perception]") {
  TestFrame frame(160, 120);
  frame.fill(10, 10, 10, 10, kBluePaint, 3000);
  frame.fill(100, 10, 5, 4, kGreenPaint, 3000);
  ColourSegmenter seg(thesis_colour_classes(), true);
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  REQUIRE(seg.masks().size() == 2);
  const cv::Mat& blue = seg.masks()[0];
  CHECK(blue.type() == CV_8UC1);
  CHECK(blue.cols == 160);
  CHECK(blue.rows == 120);
  CHECK(cv::countNonZero(blue) == 100);
  CHECK(blue.at<std::uint8_t>(15, 15) == 255);
  CHECK(blue.at<std::uint8_t>(0, 0) == 0);
  CHECK(cv::countNonZero(seg.masks()[1]) == 20);

  ColourSegmenter no_masks(thesis_colour_classes());
  REQUIRE(no_masks.segment(frame.view(), out));
  CHECK(no_masks.masks()[0].empty());
}

TEST_CASE("an unusable view is a bad frame: false and empty sightings", "[perception]") {
  ColourSegmenter seg(thesis_colour_classes());
  std::vector<ColourSighting> out;
  CHECK_FALSE(seg.segment(ImageView{}, out));
  REQUIRE(out.size() == 2);
  CHECK_FALSE(out[0].visible());
  CHECK(out[1].name == "green");
  TestFrame frame(4, 4);
  ImageView view = frame.view();
  view.width_px = 0;
  CHECK_FALSE(seg.segment(view, out));
}

TEST_CASE("the segmenter never writes the caller's buffers", "[perception]") {
  TestFrame frame(32, 24);
  frame.fill(0, 0, 8, 8, kBluePaint, 1000);
  const std::vector<std::uint8_t> before = frame.rgb;
  PerceptionConfig config;
  config.colour_classes = {preset_colour_class("blue", ColourMethod::kHsv)};
  config.produce_masks = true;
  ColourSegmenter seg(config);
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  CHECK(out[0].total_pixels() == 64);
  CHECK(frame.rgb == before);
}

}  // namespace
}  // namespace picket::robot
