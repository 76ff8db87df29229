#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>

#include <opencv2/core.hpp>

#include "monitor_test_support.hpp"
#include "picket/monitor/mosaic.hpp"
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

TEST_CASE("the mask picks intruder paint under shading and leaves grey out", "[monitor][video]") {
  const auto sc = arena_scenario();
  CameraImage img = solid(4, 1, 128, 128, 128);
  const std::uint8_t blue_lit[] = {20, 40, 230};
  const std::uint8_t blue_dim[] = {10, 20, 115};
  const std::uint8_t green[] = {20, 210, 40};
  std::copy(blue_lit, blue_lit + 3, img.rgb.begin());
  std::copy(blue_dim, blue_dim + 3, img.rgb.begin() + 3);
  std::copy(green, green + 3, img.rgb.begin() + 6);
  const cv::Mat mask = intruder_mask(img, sc.intruders);
  CHECK(mask.at<cv::Vec3b>(0, 0) == cv::Vec3b(230, 40, 20));
  CHECK(mask.at<cv::Vec3b>(0, 1) == cv::Vec3b(230, 40, 20));
  CHECK(mask.at<cv::Vec3b>(0, 2) == cv::Vec3b(40, 210, 20));
  CHECK(mask.at<cv::Vec3b>(0, 3) == cv::Vec3b(0, 0, 0));
  // a frame whose size does not add up gives an empty mask, no crash
  CameraImage bad = img;
  bad.rgb.resize(5);
  CHECK(cv::countNonZero(intruder_mask(bad, sc.intruders).reshape(1)) == 0);
}

TEST_CASE("the mosaic fits any number of robots into the strip", "[monitor][video]") {
  const auto sc = arena_scenario();
  cv::Mat canvas(540, 960, CV_8UC3);
  cv::Mat strip = canvas(cv::Rect(0, 430, 960, 110));
  for (const int robots : {0, 1, 4, 12}) {
    std::map<std::uint32_t, CameraImage> images;
    for (int i = 1; i <= robots; ++i) {
      images[static_cast<std::uint32_t>(i)] = i % 2 ? solid(160, 120, 20, 40, 230) : CameraImage{};
    }
    CHECK_NOTHROW(draw_mosaic(strip, images, sc.intruders));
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
