// micro-benchmark (not a ctest): time of one ThesisPolicy::decide() at 160x120 over 2000 frames,
// with the intruders moving so every frame differs; prints median and p99 per configuration
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "picket/robot/thesis_policy.hpp"

#include "robot_test_support.hpp"

namespace {

using namespace picket::robot;

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr int kFrames = 2000;
constexpr int kWarmup = 50;

struct Stats {
  double median_us{0.0};
  double p99_us{0.0};
  double max_us{0.0};
};

Stats run(const char* label, const PolicyConfig& config) {
  ThesisPolicy policy(config);
  // a few frames prepared up front so the timing sees only decide()
  std::vector<test::TestFrame> frames;
  for (int i = 0; i < 16; ++i) {
    test::TestFrame frame(kWidth, kHeight, test::kFloorGrey, 6000);
    frame.fill(0, 0, kWidth, 40, test::kWallBeige, 8000);
    frame.fill(5 + 4 * i, 45, 24, 30, test::kBluePaint, static_cast<std::uint16_t>(3000 + 50 * i));
    frame.fill(130 - 4 * i, 50, 20, 26, test::kGreenPaint, static_cast<std::uint16_t>(3600 - 40 * i));
    frames.push_back(std::move(frame));
  }
  const SonarScan scan = test::clear_scan();
  std::vector<double> times_us;
  times_us.reserve(kFrames);
  double sink = 0.0;
  for (int i = 0; i < kFrames + kWarmup; ++i) {
    const ImageView view = frames[static_cast<std::size_t>(i) % frames.size()].view();
    const auto start = std::chrono::steady_clock::now();
    const Decision d = policy.decide(scan, view);
    const auto stop = std::chrono::steady_clock::now();
    sink += d.wheels.left_rad_s;
    if (i >= kWarmup) {
      times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    }
  }
  std::sort(times_us.begin(), times_us.end());
  Stats s;
  s.median_us = times_us[times_us.size() / 2];
  s.p99_us = times_us[times_us.size() * 99 / 100];
  s.max_us = times_us.back();
  std::printf("%-34s median %7.1f us  p99 %7.1f us  max %7.1f us  (%d frames, %dx%d, sink %.0f)\n",
              label, s.median_us, s.p99_us, s.max_us, kFrames, kWidth, kHeight, sink);
  return s;
}

}  // namespace

int main() {
  const Stats thesis = run("thesis policy, thesis_rgb", PolicyConfig{});
  PolicyConfig masks;
  masks.perception.produce_masks = true;
  run("thesis policy, thesis_rgb + masks", masks);
  PolicyConfig hsv;
  hsv.perception.colour_classes = {preset_colour_class("blue", ColourMethod::kHsv),
                                   preset_colour_class("green", ColourMethod::kHsv),
                                   preset_colour_class("red", ColourMethod::kHsv)};
  run("thesis policy, hsv x3", hsv);
  hsv.perception.produce_masks = true;
  run("thesis policy, hsv x3 + masks", hsv);
  // the budget: well under 0.5 ms per decision
  return thesis.p99_us < 500.0 ? 0 : 1;
}
