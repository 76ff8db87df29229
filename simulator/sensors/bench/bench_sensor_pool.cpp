// bench_sensor_pool: wall time of one frame's sensors (every robot's sonar scan and 160x120 camera)
// for 64 robots among seeded clutter, serial and on the pool; prints ms per frame and the speed-up
#include <picket/sim/sensor_pool.hpp>
#include <picket/sim/world.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

namespace {

constexpr double kArena_m = 30.0;

picket::scenario::Scenario cluttered(int obstacles) {
  picket::scenario::Scenario scenario;
  scenario.name = "bench_sensor_pool";
  scenario.arena.size_x_m = kArena_m;
  scenario.arena.size_y_m = kArena_m;
  picket::sim::RandomStream random(2024);
  for (int i = 0; i < obstacles; ++i) {
    picket::scenario::Obstacle o;
    o.name = "clutter_" + std::to_string(i);
    o.shape = i % 3 == 0 ? picket::scenario::Shape::kCylinder : picket::scenario::Shape::kBox;
    o.pose = {random.uniform(1.0, kArena_m - 1.0), random.uniform(1.0, kArena_m - 1.0), random.uniform(0.0, 3.14)};
    o.size_x_m = random.uniform(0.4, 1.2);
    o.size_y_m = random.uniform(0.4, 1.2);
    o.radius_m = random.uniform(0.2, 0.6);
    scenario.obstacles.push_back(o);
  }
  return scenario;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const int robots = argc > 1 ? std::atoi(argv[1]) : 64;
    const int frames = argc > 2 ? std::atoi(argv[2]) : 100;
    if (robots < 1 || robots > 1000 || frames < 1 || frames > 100000) {
      std::fprintf(stderr, "usage: bench_sensor_pool [ROBOTS 1..1000] [FRAMES 1..100000]\n");
      return 2;
    }
    picket::sim::World world(cluttered(40));
    picket::sim::RandomStream random(7);
    std::vector<std::uint32_t> ids;
    for (int attempt = 0; static_cast<int>(ids.size()) < robots && attempt < 100000; ++attempt) {
      const picket::sim::Pose2 pose{random.uniform(1.0, kArena_m - 1.0), random.uniform(1.0, kArena_m - 1.0),
                                    random.uniform(-3.14, 3.14)};
      if (!world.is_pose_free(pose, picket::scenario::kPioneerFootprintRadius_m)) continue;
      const auto id = static_cast<std::uint32_t>(ids.size() + 1);
      world.add_robot(id, pose);
      world.set_wheel_speeds(id, 1.0, 1.3);
      ids.push_back(id);
    }
    double serial_ms = 0.0;
    for (const unsigned threads : {1U, 2U, 4U}) {
      picket::sim::CameraRig rig(world);
      picket::sim::SensorPool pool(world, rig, threads);
      std::vector<double> per_frame_ms;
      std::uint64_t checksum = 0;
      for (int f = 0; f < frames; ++f) {
        world.step();
        const auto start = std::chrono::steady_clock::now();
        rig.update_scene();
        for (const picket::sim::RobotSensing& r : pool.sense_all(ids, true)) checksum += r.camera->frame.rgb[7];
        per_frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
      std::sort(per_frame_ms.begin(), per_frame_ms.end());
      const double median = per_frame_ms[per_frame_ms.size() / 2];
      if (threads == 1) serial_ms = median;
      std::printf("bench_sensor_pool: %zu robots, cameras and sonar, %u thread(s): median %.2f ms per frame, p90 %.2f ms, "
                  "speed-up %.2fx (checksum %llu)\n",
                  ids.size(), threads, median, per_frame_ms[per_frame_ms.size() * 9 / 10], serial_ms / median,
                  static_cast<unsigned long long>(checksum));
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_sensor_pool: %s\n", error.what());
    return 1;
  }
}
