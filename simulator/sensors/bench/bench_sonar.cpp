// bench_sonar: wall-clock cost of one robot's sonar scan (8 cones of rays_per_cone ODE rays) with
// 64 robots among seeded clutter in a 30 x 30 m arena; prints microseconds per robot scan
#include <picket/sim/sensors.hpp>
#include <picket/sim/world.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>

namespace {

constexpr int kRobots = 64;
constexpr int kObstacles = 60;
constexpr double kArena_m = 30.0;

picket::scenario::Scenario bench_scenario() {
  picket::scenario::Scenario scenario;
  scenario.name = "bench_sonar";
  scenario.arena.size_x_m = kArena_m;
  scenario.arena.size_y_m = kArena_m;
  picket::sim::RandomStream random(2024);
  for (int i = 0; i < kObstacles; ++i) {
    picket::scenario::Obstacle obstacle;
    obstacle.name = "clutter_" + std::to_string(i);
    obstacle.shape = i % 3 == 0 ? picket::scenario::Shape::kCylinder : picket::scenario::Shape::kBox;
    obstacle.pose = {random.uniform(1.0, kArena_m - 1.0), random.uniform(1.0, kArena_m - 1.0),
                     random.uniform(0.0, 3.14)};
    obstacle.size_x_m = random.uniform(0.4, 1.2);
    obstacle.size_y_m = random.uniform(0.4, 1.2);
    obstacle.radius_m = random.uniform(0.2, 0.6);
    scenario.obstacles.push_back(obstacle);
  }
  return scenario;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 100;
    picket::sim::World world(bench_scenario());
    picket::sim::RandomStream random(7);
    int placed = 0;
    for (int attempt = 0; placed < kRobots && attempt < 100000; ++attempt) {
      const picket::sim::Pose2 pose{random.uniform(1.0, kArena_m - 1.0), random.uniform(1.0, kArena_m - 1.0),
                                    random.uniform(-3.14, 3.14)};
      if (!world.is_pose_free(pose, picket::scenario::kPioneerFootprintRadius_m)) continue;
      world.add_robot(static_cast<std::uint32_t>(++placed), pose);
    }
    for (int i = 0; i < 10; ++i) world.step();
    for (const bool noise : {false, true}) {
      picket::scenario::SonarSettings settings = world.scenario().sonar;
      settings.noise = noise;
      picket::sim::Sonar sonar(settings);
      double checksum = 0.0;
      const auto start = std::chrono::steady_clock::now();
      for (int r = 0; r < rounds; ++r) {
        for (const std::uint32_t id : world.robot_ids()) {
          for (const double range : sonar.scan(world, id)) checksum += range < 1e9 ? range : 0.0;
        }
      }
      const double total_us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
      const double per_scan_us = total_us / (rounds * placed);
      std::printf("bench_sonar: %d robots, %d obstacles, %d rays/cone, noise %s: %.1f us per robot scan, "
                  "%.2f ms per %d-robot frame (checksum %.3f)\n",
                  placed, kObstacles, settings.rays_per_cone, noise ? "on" : "off", per_scan_us,
                  per_scan_us * placed / 1000.0, placed, checksum);
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_sonar: %s\n", error.what());
    return 1;
  }
}
