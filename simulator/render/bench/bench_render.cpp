// bench_render: times picket::render::render on one thread in a thesis-like world (arena 30 x 16 m,
// a passage lined with boxes and cylinders, 4 robots, 2 intruders) at three resolutions, and prints
// the median and p90 time per frame as a table and as one JSON line, beside the same frames rendered without
// view culling (render_every_prism, which must give the same bits).
// usage: bench_render [frames_per_pose]   (default 100; every resolution renders every pose)
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "picket/render/renderer.hpp"

namespace {

using picket::render::CameraModel;
using picket::render::CameraPose;
using picket::render::Frame;
using picket::render::box_prism;
using picket::render::cylinder_prism;
using picket::render::Prism;
using picket::render::Rgb8;
using picket::render::Scene;

constexpr int kDefaultFramesPerPose = 100;
constexpr double kArenaHalfX = 15.0;      // arena 30 m long
constexpr double kArenaHalfY = 8.0;       // arena 16 m wide
constexpr double kWallHalfThick = 0.1;    // walls 0.2 m thick
constexpr double kWallHeight = 1.0;       // walls 1 m high
constexpr int kObstaclesPerSide = 12;     // 24 along the passage, plus one at its mouth
constexpr double kPassageStartX = -12.0;  // first obstacle
constexpr double kPassageStepX = 1.0;     // obstacle spacing
constexpr double kPassageHalfWidth = 1.6;
constexpr double kRobotHalfX = 0.5 * picket::thesis::kPioneerLength_m;  // pioneer 3-dx
constexpr double kRobotHalfY = 0.5 * picket::thesis::kPioneerWidth_m;
constexpr double kRobotHeight = picket::thesis::kPioneerHeight_m;
constexpr double kCameraHeight = 0.32;  // kinect on top of the robot
constexpr double kIntruderRadius = 0.25;
constexpr double kIntruderHeight = 0.5;
constexpr int kRobots = 4;
constexpr std::uint16_t kRobotIdBase = 100;
constexpr std::uint16_t kBlueIntruderId = 201;
constexpr std::uint16_t kGreenIntruderId = 202;
constexpr std::uint16_t kObstacleIdBase = 10;
constexpr double kPercentP90 = 0.9;
constexpr double kMsPerNs = 1e-6;

struct RobotStart {
  double x{0.0};        // body centre
  double y{0.0};        // body centre
  std::uint16_t id{0};  // object id
};

// the friendlies start two by two at the passage entrance
RobotStart robot_start(int r) {
  return {-13.5 + 0.8 * (r / 2), -0.5 + 1.0 * (r % 2),
          static_cast<std::uint16_t>(kRobotIdBase + r + 1)};
}

Scene thesis_like_scene() {
  Scene scene;
  const Rgb8 wall{180, 170, 150};
  std::uint16_t id = 1;
  scene.prisms.push_back(
      box_prism(0.0, kArenaHalfY, 0.0, kArenaHalfX, kWallHalfThick, 0.0, kWallHeight, wall, id++));
  scene.prisms.push_back(
      box_prism(0.0, -kArenaHalfY, 0.0, kArenaHalfX, kWallHalfThick, 0.0, kWallHeight, wall, id++));
  scene.prisms.push_back(
      box_prism(kArenaHalfX, 0.0, 0.0, kWallHalfThick, kArenaHalfY, 0.0, kWallHeight, wall, id++));
  scene.prisms.push_back(
      box_prism(-kArenaHalfX, 0.0, 0.0, kWallHalfThick, kArenaHalfY, 0.0, kWallHeight, wall, id++));
  // the passage: alternating boxes and cylinders on both sides, slightly irregular
  id = kObstacleIdBase;
  for (int i = 0; i < kObstaclesPerSide; ++i) {
    const double x = kPassageStartX + kPassageStepX * i;
    const double jitter = 0.1 * (i % 3);
    const Rgb8 color{static_cast<std::uint8_t>(120 + 10 * (i % 5)), 90, 60};
    for (const double side : {1.0, -1.0}) {
      const double y = side * (kPassageHalfWidth + 0.3 + jitter);
      if ((i + (side > 0 ? 0 : 1)) % 2 == 0) {
        scene.prisms.push_back(box_prism(x, y, 0.2 * i, 0.3, 0.25, 0.0, 0.6 + 0.05 * i, color, id++));
      } else {
        scene.prisms.push_back(cylinder_prism(x, y, 0.25, 0.0, 0.8, color, id++));
      }
    }
  }
  scene.prisms.push_back(box_prism(1.0, 3.0, 0.5, 0.5, 0.4, 0.0, 0.7, {100, 100, 140}, id++));
  // 4 robots at the start of the passage, 2 intruders in the open area
  const Rgb8 robot_color{200, 40, 40};
  for (int r = 0; r < kRobots; ++r) {
    const RobotStart start = robot_start(r);
    scene.prisms.push_back(
        box_prism(start.x, start.y, 0.0, kRobotHalfX, kRobotHalfY, 0.0, kRobotHeight, robot_color, start.id));
  }
  scene.prisms.push_back(
      cylinder_prism(6.0, 2.0, kIntruderRadius, 0.0, kIntruderHeight, {30, 60, 220}, kBlueIntruderId));
  scene.prisms.push_back(
      cylinder_prism(7.5, -2.5, kIntruderRadius, 0.0, kIntruderHeight, {40, 200, 60}, kGreenIntruderId));
  return scene;
}

struct BenchPose {
  CameraPose pose;
  std::uint16_t skip_id{0};
};

std::vector<BenchPose> bench_poses() {
  std::vector<BenchPose> poses;
  for (int r = 0; r < kRobots; ++r) {
    // each robot's own camera, at the front of its body, which it does not see
    const RobotStart start = robot_start(r);
    poses.push_back({{start.x + kRobotHalfX, start.y, kCameraHeight, 0.05 * (r - 1)}, start.id});
  }
  poses.push_back({{-6.0, 0.0, kCameraHeight, 0.3}, 0});  // mid-passage, slightly turned
  poses.push_back({{0.5, -0.5, kCameraHeight, 0.1}, 0});  // passage exit, intruders in view
  poses.push_back({{4.0, 0.0, kCameraHeight, 2.6}, 0});   // open area, looking back
  return poses;
}

// fnv-1a over the frame: keeps the work observable and shows runs agree bit for bit
std::uint64_t frame_hash(const Frame& f, std::uint64_t h) {
  constexpr std::uint64_t kPrime = 1099511628211ULL;
  const auto mix = [&h](std::uint8_t byte) { h = (h ^ byte) * kPrime; };
  for (const std::uint8_t b : f.rgb) mix(b);
  for (const std::uint16_t d : f.depth_mm) {
    mix(static_cast<std::uint8_t>(d));
    mix(static_cast<std::uint8_t>(d >> 8));
  }
  for (const std::uint16_t d : f.object_id) {
    mix(static_cast<std::uint8_t>(d));
    mix(static_cast<std::uint8_t>(d >> 8));
  }
  return h;
}

struct Result {
  int width{0};
  int height{0};
  std::size_t frames{0};
  double median_ms{0.0};
  double p90_ms{0.0};
  std::uint64_t hash{0};
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

using RenderFn = void (*)(const Scene&, const CameraModel&, const CameraPose&, Frame&, std::uint16_t);

Result run(const Scene& scene, const std::vector<BenchPose>& poses, int width, int height,
           int frames_per_pose, RenderFn render_fn) {
  CameraModel camera;
  camera.width_px = width;
  camera.height_px = height;
  Frame frame;
  std::vector<double> times_ms;
  times_ms.reserve(static_cast<std::size_t>(frames_per_pose) * poses.size());
  std::uint64_t hash = 1469598103934665603ULL;
  // warm-up: sizes the frame and the renderer's scratch
  render_fn(scene, camera, poses.front().pose, frame, poses.front().skip_id);
  for (const BenchPose& p : poses) {
    for (int i = 0; i < frames_per_pose; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      render_fn(scene, camera, p.pose, frame, p.skip_id);
      const auto t1 = std::chrono::steady_clock::now();
      times_ms.push_back(
          static_cast<double>(
              std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count()) *
          kMsPerNs);
    }
    hash = frame_hash(frame, hash);
  }
  Result r;
  r.width = width;
  r.height = height;
  r.frames = times_ms.size();
  r.median_ms = percentile(times_ms, 0.5);
  r.p90_ms = percentile(times_ms, kPercentP90);
  r.hash = hash;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int frames_per_pose = kDefaultFramesPerPose;
    if (argc > 1) {
      frames_per_pose = std::max(1, std::atoi(argv[1]));
    }
    const Scene scene = thesis_like_scene();
    const std::vector<BenchPose> poses = bench_poses();
    const int sizes[][2] = {{160, 120}, {320, 240}, {640, 480}};
    std::vector<Result> results;
    std::vector<Result> unculled;  // the reference without view culling: what culling saves, same bits
    for (const auto& s : sizes) {
      results.push_back(run(scene, poses, s[0], s[1], frames_per_pose, &picket::render::render));
      unculled.push_back(run(scene, poses, s[0], s[1], frames_per_pose, &picket::render::render_every_prism));
      if (unculled.back().hash != results.back().hash) {
        std::fprintf(stderr, "bench_render: culled and unculled renders differ at %dx%d\n", s[0], s[1]);
        return 1;
      }
    }
    std::printf("bench_render: %zu prisms, %zu poses, %d frames per pose, one thread\n",
                scene.prisms.size(), poses.size(), frames_per_pose);
    std::printf("%-10s %8s %10s %10s %18s  %s\n", "resolution", "frames", "median_ms", "p90_ms",
                "unculled_median_ms", "hash");
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Result& r = results[i];
      std::printf("%4dx%-5d %8zu %10.4f %10.4f %18.4f  %016llx\n", r.width, r.height, r.frames, r.median_ms,
                  r.p90_ms, unculled[i].median_ms, static_cast<unsigned long long>(r.hash));
    }
    std::string json = "{\"bench\":\"render\",\"prisms\":" + std::to_string(scene.prisms.size()) +
                       ",\"results\":[";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Result& r = results[i];
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "%s{\"resolution\":\"%dx%d\",\"frames\":%zu,\"median_ms\":%.4f,\"p90_ms\":%.4f,"
                    "\"unculled_median_ms\":%.4f,\"hash\":\"%016llx\"}",
                    i == 0 ? "" : ",", r.width, r.height, r.frames, r.median_ms, r.p90_ms, unculled[i].median_ms,
                    static_cast<unsigned long long>(r.hash));
      json += buf;
    }
    json += "]}";
    std::printf("%s\n", json.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
}
