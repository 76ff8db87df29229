// The video's mask tiles are the robot's own segmentation: Policy::segment gives exactly the masks the
// policy's decide() makes of the same image (for every policy, default and custom configs), leaves the
// policy's own state alone, and RobotMasks paints exactly those pixels, saying which policy and config.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "monitor_test_support.hpp"
#include "picket/monitor/mosaic.hpp"
#include "picket/monitor/robot_masks.hpp"
#include "picket/robot/policy.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;
namespace robot = picket::robot;

namespace {

// 160 x 120: random pixels (every class's test is exercised pixel by pixel) with a lit blue, a shaded
// blue, a green and a yellow square
CameraImage mixed_image(unsigned seed) {
  CameraImage img;
  img.width_px = 160;
  img.height_px = 120;
  img.rgb.resize(160 * 120 * 3);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& v : img.rgb) v = static_cast<std::uint8_t>(byte(rng));
  auto paint = [&img](int x0, int y0, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    for (int y = y0; y < y0 + 30; ++y) {
      for (int x = x0; x < x0 + 30; ++x) {
        auto* p = img.rgb.data() + (static_cast<std::size_t>(y) * 160 + static_cast<std::size_t>(x)) * 3;
        p[0] = r;
        p[1] = g;
        p[2] = b;
      }
    }
  };
  paint(5, 10, 20, 40, 230);    // lit blue
  paint(45, 10, 10, 20, 115);   // shaded blue
  paint(85, 10, 20, 210, 40);   // green
  paint(125, 10, 230, 200, 20); // yellow
  return img;
}

robot::ImageView view_of(const CameraImage& img) {
  robot::ImageView v;
  v.width_px = img.width_px;
  v.height_px = img.height_px;
  v.rgb = img.rgb.data();
  return v;
}

// a frame with no obstacle near: the thesis policy segments (it does not when navigation has an obstacle)
robot::SonarScan clear_sonar(std::uint64_t frame) {
  robot::SonarScan s;
  s.range_m.fill(std::numeric_limits<double>::infinity());
  s.frame = frame;
  s.sim_time_s = 0.064 * static_cast<double>(frame);
  return s;
}

bool same_mask(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

robot::PolicyConfig custom_config() {
  robot::PolicyConfig c;
  // green judged by HSV only, then blue by the thesis's RGB: another order, another method
  c.perception.colour_classes = {robot::preset_colour_class("green", robot::ColourMethod::kHsv),
                                 robot::preset_colour_class("blue", robot::ColourMethod::kThesisRgb)};
  return c;
}

}  // namespace

TEST_CASE("a policy's segment() is the segmentation its decide() makes, and changes nothing", "[monitor][video][segment]") {
  const CameraImage img = mixed_image(7);
  const CameraImage other = mixed_image(8);
  for (const char* policy_name : {"thesis", "picket", "braitenberg"}) {
    const std::string name = policy_name;
    for (const bool custom : {false, true}) {
      INFO("policy " << name << (custom ? ", custom config" : ", default config"));
      robot::PolicyConfig config = custom ? custom_config() : robot::PolicyConfig{};
      config.perception.produce_masks = true;  // decide() keeps its masks: the reference
      const auto policy = robot::make_policy(name, config);
      const robot::Decision d = policy->decide(clear_sonar(1), view_of(img));
      REQUIRE(d.segmented);
      const auto decided = policy->masks();
      const auto classes = policy->mask_classes();
      REQUIRE(!decided.empty());
      const robot::Segmentation seg = policy->segment(view_of(img));
      CHECK(seg.image_valid);
      REQUIRE(seg.masks.size() == decided.size());
      REQUIRE(seg.classes.size() == classes.size());
      int lit = 0;
      for (std::size_t k = 0; k < decided.size(); ++k) {
        INFO("class " << classes[k].name);
        CHECK(seg.classes[k].name == classes[k].name);
        CHECK(same_mask(seg.masks[k], decided[k]));
        lit += cv::countNonZero(decided[k]);
      }
      CHECK(lit > 900);  // the squares at least: the comparison is not between empty masks
      // segment() of another image leaves the policy's own masks as decide() made them
      std::vector<cv::Mat> before;
      for (const cv::Mat& m : decided) before.push_back(m.clone());
      (void)policy->segment(view_of(other));
      for (std::size_t k = 0; k < before.size(); ++k) CHECK(same_mask(policy->masks()[k], before[k]));
      // an unusable view: no masks, no crash
      robot::ImageView bad;
      CHECK_FALSE(policy->segment(bad).image_valid);
    }
  }
}

TEST_CASE("the mask tile paints exactly the robot's own segmentation and names its config", "[monitor][video][segment]") {
  const auto sc = arena_scenario();  // blue and green intruders: their paint colours
  const CameraImage img = mixed_image(11);
  for (const char* policy_name : {"thesis", "picket", "braitenberg"}) {
    const std::string name = policy_name;
    for (const bool custom : {false, true}) {
      INFO("policy " << name << (custom ? ", custom config" : ", default config"));
      const robot::PolicyConfig config = custom ? custom_config() : robot::PolicyConfig{};
      RobotMasks tiles(name, config, sc.intruders, custom ? "custom.yaml" : "default config");
      CHECK(tiles.tile_label() == name + (custom ? ", custom.yaml" : ", default config"));
      CHECK(tiles.note().find("policy '" + name + "'") != std::string::npos);
      const cv::Mat tile = tiles.mask(img);
      REQUIRE(tile.size() == cv::Size(160, 120));
      // the reference: the policy's own segmentation, painted in class order (a later class over an earlier)
      const auto policy = robot::make_policy(name, config);
      const robot::Segmentation seg = policy->segment(view_of(img));
      REQUIRE(seg.image_valid);
      cv::Mat expected_on(120, 160, CV_8U, cv::Scalar(0));
      for (const cv::Mat& m : seg.masks) expected_on.setTo(255, m);
      cv::Mat tile_on;
      cv::cvtColor(tile, tile_on, cv::COLOR_BGR2GRAY);
      CHECK(cv::countNonZero((tile_on > 0) != expected_on) == 0);
      // each class in its intruder's paint (blue BGR 230,40,20; green 40,210,20) where it is the last to claim
      for (std::size_t k = 0; k < seg.masks.size(); ++k) {
        cv::Mat only = seg.masks[k].clone();
        for (std::size_t later = k + 1; later < seg.masks.size(); ++later) only.setTo(0, seg.masks[later]);
        if (cv::countNonZero(only) == 0) continue;
        cv::Vec3b paint;
        if (seg.classes[k].name == "blue") paint = cv::Vec3b(230, 40, 20);
        else if (seg.classes[k].name == "green") paint = cv::Vec3b(40, 210, 20);
        else continue;
        cv::Mat painted;
        cv::inRange(tile, cv::Scalar(paint[0], paint[1], paint[2]), cv::Scalar(paint[0], paint[1], paint[2]), painted);
        INFO("class " << seg.classes[k].name);
        CHECK(cv::countNonZero(only & ~painted) == 0);
      }
    }
  }
}

TEST_CASE("the strip shows tiles only while they are legible", "[monitor][video][segment]") {
  const cv::Size strip(960, 110);
  CHECK(mosaic_fits(strip, 1));
  CHECK(mosaic_fits(strip, 12));
  CHECK_FALSE(mosaic_fits(strip, 64));
  CHECK_FALSE(mosaic_fits(strip, 0));
  // 64 robots: one line saying so, no tiles
  cv::Mat canvas(110, 960, CV_8UC3);
  std::map<std::uint32_t, CameraImage> images;
  for (std::uint32_t i = 1; i <= 64; ++i) images[i] = mixed_image(i);
  draw_mosaic(canvas, images, {}, "picket, default config");
  cv::Mat grey;
  cv::cvtColor(canvas, grey, cv::COLOR_BGR2GRAY);
  // the line at the top, and below it only the background: no camera or mask tile was drawn
  CHECK(cv::countNonZero(grey(cv::Rect(0, 0, 960, 20)) > 200) > 50);
  CHECK(cv::countNonZero(grey(cv::Rect(0, 20, 960, 90)) != 30) == 0);
  // 12 robots: tiles
  std::map<std::uint32_t, CameraImage> twelve(images.begin(), std::next(images.begin(), 12));
  draw_mosaic(canvas, twelve, {}, "picket, default config");
  cv::cvtColor(canvas, grey, cv::COLOR_BGR2GRAY);
  CHECK(cv::countNonZero(grey(cv::Rect(0, 20, 960, 90)) != 30) > 10000);
}

// what one mask tile costs: the whole decide() (as the tiles did) against segment() alone, per policy
// (build/bin/test_monitor "[.bench]"; prints microseconds per 160 x 120 image)
TEST_CASE("time per mask tile: decide() against segment()", "[.bench]") {
  const CameraImage img = mixed_image(3);
  constexpr int kImages = 400;
  for (const char* policy_name : {"thesis", "picket", "braitenberg"}) {
    robot::PolicyConfig config;
    config.perception.produce_masks = true;
    const auto policy = robot::make_policy(policy_name, config);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kImages; ++i) (void)policy->decide(clear_sonar(static_cast<std::uint64_t>(i) + 1), view_of(img));
    const auto t1 = std::chrono::steady_clock::now();
    for (int i = 0; i < kImages; ++i) (void)policy->segment(view_of(img));
    const auto t2 = std::chrono::steady_clock::now();
    const auto us = [](auto d) { return std::chrono::duration<double, std::micro>(d).count() / kImages; };
    std::printf("%-12s decide() %8.1f us   segment() %8.1f us per image\n", policy_name, us(t1 - t0), us(t2 - t1));
  }
  SUCCEED();
}
