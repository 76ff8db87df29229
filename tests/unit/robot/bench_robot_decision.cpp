// micro-benchmark (not a ctest): time of one decide() at 160x120 over 2000 frames, with the
// intruders moving so every frame differs; prints median and p99 per policy and configuration
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "picket/robot/picket_policy.hpp"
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

Stats run(const char* label, Policy& policy, bool moving) {
  // a few frames prepared up front so the timing sees only decide()
  std::vector<test::TestFrame> frames;
  for (int i = 0; i < 16; ++i) {
    test::TestFrame frame(kWidth, kHeight, test::kFloorGrey, 6000);
    frame.fill(0, 0, kWidth, 40, test::kWallBeige, 8000);
    frame.fill(5 + 4 * i, 45, 24, 30, test::kBluePaint, static_cast<std::uint16_t>(3000 + 50 * i));
    frame.fill(130 - 4 * i, 50, 20, 26, test::kGreenPaint, static_cast<std::uint16_t>(3600 - 40 * i));
    frames.push_back(std::move(frame));
  }
  SonarScan scan = test::clear_scan();
  if (moving) {
    scan.range_m[0] = 1.2;  // a wall on the left, something ahead-right: the planner has points
    scan.range_m[5] = 2.0;  // (the thesis policy would stop looking at the camera: not for it)
  }
  // three teammates' claims, each seeing both intruders
  std::vector<PeerClaim> peers;
  for (std::uint32_t id = 2; id <= 4; ++id) {
    PeerClaim p;
    p.robot_id = id;
    p.has_pose = true;
    p.x_m = -1.0 * id;
    p.y_m = 0.5 * id;
    p.target = "blue";
    p.target_distance_m = 3.0 + id;
    p.target_bearing_rad = 0.1;
    p.sightings = {{"blue", 3.0 + id, 0.1}, {"green", 3.5 + id, -0.2}};
    peers.push_back(p);
  }
  std::vector<double> times_us;
  times_us.reserve(kFrames);
  double sink = 0.0;
  for (int i = 0; i < kFrames + kWarmup; ++i) {
    ImageView view = frames[static_cast<std::size_t>(i) % frames.size()].view();
    view.fx_px = 147.0;
    view.cx_px = 80.0;
    scan.frame = static_cast<std::uint64_t>(i);
    scan.sim_time_s = 0.064 * i;
    scan.has_odom = moving;
    scan.odom_x_m = moving ? 0.01 * i : 0.0;
    scan.odom_yaw_rad = moving ? 0.002 * i : 0.0;
    for (PeerClaim& p : peers) p.sim_time_s = scan.sim_time_s;
    const auto start = std::chrono::steady_clock::now();
    policy.observe_fleet(1, peers);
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

Stats run_thesis(const char* label, const PolicyConfig& config) {
  ThesisPolicy policy(config);
  return run(label, policy, false);
}

}  // namespace

int main() {
  const Stats thesis = run_thesis("thesis policy, thesis_rgb", PolicyConfig{});
  PolicyConfig masks;
  masks.perception.produce_masks = true;
  run_thesis("thesis policy, thesis_rgb + masks", masks);
  PolicyConfig hsv;
  hsv.perception.colour_classes = {preset_colour_class("blue", ColourMethod::kHsv),
                                   preset_colour_class("green", ColourMethod::kHsv),
                                   preset_colour_class("red", ColourMethod::kHsv)};
  run_thesis("thesis policy, hsv x3", hsv);
  hsv.perception.produce_masks = true;
  run_thesis("thesis policy, hsv x3 + masks", hsv);
  PicketPolicy picket(PolicyConfig{});
  const Stats p = run("picket policy, 3 teammates", picket, true);
  PicketPolicy braitenberg(PolicyConfig{}, PicketParams{}, Avoidance::kBraitenberg);
  run("braitenberg policy, 3 teammates", braitenberg, true);
  // the budget: 0.5 ms per decision at the median
  return thesis.p99_us < 500.0 && p.median_us < 500.0 ? 0 : 1;
}
