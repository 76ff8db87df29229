#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>

#include <opencv2/core.hpp>

#include "monitor_test_support.hpp"
#include "picket/monitor/mosaic.hpp"
#include "picket/monitor/robot_masks.hpp"
#include "picket/monitor/top_down.hpp"
#include "picket/monitor/video_recorder.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;

namespace {

cv::Vec3b at(const cv::Mat& m, cv::Point p) { return m.at<cv::Vec3b>(p.y, p.x); }

CameraImage solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  CameraImage img;
  img.width_px = w;
  img.height_px = h;
  for (int i = 0; i < w * h; ++i) img.rgb.insert(img.rgb.end(), {r, g, b});
  return img;
}

}  // namespace

TEST_CASE("the top-down view maps the arena into its area, north up", "[monitor][video]") {
  const auto sc = arena_scenario();  // 20 x 10 m
  const TopDownRenderer r(sc, cv::Rect(0, 0, 960, 430));
  // the 22-pixel text bar leaves 408 rows: 40.8 px/m by height, 48 by width
  CHECK(r.scale() == Approx(40.8));
  const cv::Point sw = r.to_pixel(0, 0);
  const cv::Point ne = r.to_pixel(20, 10);
  CHECK(sw.y > ne.y);
  CHECK(ne.x - sw.x == 816);
  CHECK(sw.x == (960 - 816) / 2);
}

TEST_CASE("robots, intruders and obstacles are drawn where the truth puts them", "[monitor][video]") {
  auto sc = arena_scenario();
  sc.obstacles = {box("crate", 15, 5, 2, 2)};
  sc.obstacles.front().color = {200, 10, 10};
  const TopDownRenderer r(sc, cv::Rect(0, 0, 960, 430));
  TruthFrame t = frame(3);
  t.bodies = {robot(1, 5, 5, 0.0), intruder("blue", 10, 5)};
  t.robots = {online(1)};
  TopDownInput in;
  in.truth = &t;
  in.sonar_m[1] = {1, 2, 3, 4, 4, 3, 2, INFINITY};
  in.following[1] = "blue";
  in.coverage = 0.5;
  cv::Mat canvas(540, 960, CV_8UC3, cv::Scalar(0, 0, 0));
  r.draw(in, canvas);
  // the robot's footprint centre is 5.5 cm behind its origin: sample just behind the origin
  CHECK(at(canvas, r.to_pixel(4.9, 5.05)) == cv::Vec3b(235, 235, 235));
  CHECK(at(canvas, r.to_pixel(9.85, 5.1)) == cv::Vec3b(230, 40, 20));  // blue, in BGR
  CHECK(at(canvas, r.to_pixel(15.5, 5.5)) == cv::Vec3b(10, 10, 200));
  CHECK(at(canvas, r.to_pixel(3, 8)) == cv::Vec3b(110, 110, 110));  // bare floor
  // without truth only the static world is drawn, and nothing throws
  cv::Mat empty(540, 960, CV_8UC3);
  r.draw(TopDownInput{}, empty);
  CHECK(at(empty, r.to_pixel(15.5, 5.5)) == cv::Vec3b(10, 10, 200));
}

namespace {
// a 160 x 120 grey image with three 40 x 40 squares: lit blue, shaded blue, green
CameraImage squares() {
  CameraImage img = solid(160, 120, 128, 128, 128);
  auto paint = [&img](int x0, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    for (int y = 40; y < 80; ++y) {
      for (int x = x0; x < x0 + 40; ++x) {
        auto* p = img.rgb.data() + (static_cast<std::size_t>(y) * 160 + static_cast<std::size_t>(x)) * 3;
        p[0] = r;
        p[1] = g;
        p[2] = b;
      }
    }
  };
  paint(0, 20, 40, 230);   // lit blue
  paint(60, 10, 20, 115);  // shaded blue: under the thesis's B > 130
  paint(120, 20, 210, 40); // green
  return img;
}
}  // namespace

TEST_CASE("the mask tiles are the robots' own perception, per policy", "[monitor][video]") {
  const auto sc = arena_scenario();
  const CameraImage img = squares();
  const cv::Vec3b blue_paint(230, 40, 20), green_paint(40, 210, 20), black(0, 0, 0);
  // the thesis policy: its RGB thresholds take the lit blue and the green, not the shaded blue
  RobotMasks thesis("thesis", picket::robot::PolicyConfig{}, sc.intruders);
  const cv::Mat t = thesis.mask(img);
  REQUIRE(t.size() == cv::Size(160, 120));
  CHECK(t.at<cv::Vec3b>(60, 20) == blue_paint);
  CHECK(t.at<cv::Vec3b>(60, 80) == black);
  CHECK(t.at<cv::Vec3b>(60, 140) == green_paint);
  CHECK(t.at<cv::Vec3b>(10, 10) == black);  // grey wall
  CHECK(thesis.note().find("policy 'thesis'") != std::string::npos);
  // the picket policy's HSV classes take the shaded blue too
  RobotMasks picket("picket", picket::robot::PolicyConfig{}, sc.intruders);
  const cv::Mat p = picket.mask(img);
  CHECK(p.at<cv::Vec3b>(60, 20) == blue_paint);
  CHECK(p.at<cv::Vec3b>(60, 80) == blue_paint);
  CHECK(p.at<cv::Vec3b>(60, 140) == green_paint);
  CHECK(p.at<cv::Vec3b>(10, 10) == black);
  // a frame whose buffer does not add up gives a black mask, no crash
  CameraImage bad = img;
  bad.rgb.resize(5);
  CHECK(cv::countNonZero(picket.mask(bad).reshape(1)) == 0);
  // an unknown policy is refused
  CHECK_THROWS_AS(RobotMasks("nope", picket::robot::PolicyConfig{}, sc.intruders), std::invalid_argument);
}

TEST_CASE("the mosaic fits any number of robots into the strip", "[monitor][video]") {
  const auto sc = arena_scenario();
  cv::Mat canvas(540, 960, CV_8UC3);
  cv::Mat strip = canvas(cv::Rect(0, 430, 960, 110));
  for (const int robots : {0, 1, 4, 12}) {
    std::map<std::uint32_t, CameraImage> images;
    std::map<std::uint32_t, cv::Mat> masks;
    RobotMasks perception("picket", picket::robot::PolicyConfig{}, sc.intruders);
    for (int i = 1; i <= robots; ++i) {
      images[static_cast<std::uint32_t>(i)] = i % 2 ? solid(160, 120, 20, 40, 230) : CameraImage{};
      if (i % 3 != 0) masks[static_cast<std::uint32_t>(i)] = perception.mask(images[static_cast<std::uint32_t>(i)]);
    }
    CHECK_NOTHROW(draw_mosaic(strip, images, masks));
  }
}

TEST_CASE("the recorder writes a playable file", "[monitor][video]") {
  const auto dir = std::filesystem::temp_directory_path() / ("picket-monitor-video-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    VideoRecorder rec(dir, 15.625, cv::Size(320, 180));
    for (int i = 0; i < 10; ++i) CHECK(rec.push(cv::Mat(180, 320, CV_8UC3, cv::Scalar(i * 20, 0, 0))));
    CHECK_FALSE(rec.push(cv::Mat(10, 10, CV_8UC3)));  // wrong size: dropped
    rec.finish();
    CHECK(rec.frames_written() == 10);
    CHECK(rec.frames_dropped() == 1);
    const auto file = dir / rec.file_name();
    REQUIRE(std::filesystem::exists(file));
    CHECK(std::filesystem::file_size(file) > 1000);
    cv::VideoCapture cap(file.string());
    REQUIRE(cap.isOpened());
    cv::Mat first;
    CHECK(cap.read(first));
    CHECK(first.cols == 320);
  }
  std::filesystem::remove_all(dir);
}
