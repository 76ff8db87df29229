// the sensor pool: many robots read on several threads give, frame after frame, the bits the
// single-thread SonarArray and CameraRig give; results come in the order asked, even for odd ids
#include <picket/sim/sensor_pool.hpp>
#include <picket/sim/sensors.hpp>
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "world_builders.hpp"

namespace {

using picket::scenario::Scenario;
using picket::sim::CameraRig;
using picket::sim::CameraView;
using picket::sim::Pose2;
using picket::sim::RandomStream;
using picket::sim::RobotSensing;
using picket::sim::SensorPool;
using picket::sim::SonarArray;
using picket::sim::SonarScan;
using picket::sim::World;

constexpr int kRobots = 40;
constexpr double kArena_m = 24.0;

// a cluttered arena with two intruders and sonar and camera noise on, so every reading depends on
// each robot's own noise stream being drawn in its own order
Scenario busy_scenario() {
  Scenario scenario = picket::test::open_arena("sensor_pool", kArena_m, kArena_m);
  scenario.sonar.noise = true;
  scenario.camera.depth_noise = true;
  scenario.camera.color_noise = true;
  RandomStream random(99);
  for (int i = 0; i < 30; ++i) {
    picket::scenario::Obstacle o;
    o.name = "clutter_" + std::to_string(i);
    o.shape = i % 3 == 0 ? picket::scenario::Shape::kCylinder : picket::scenario::Shape::kBox;
    o.pose = Pose2{random.uniform(1.0, kArena_m - 1.0), random.uniform(1.0, kArena_m - 1.0), random.uniform(0.0, 3.0)};
    o.size_x_m = random.uniform(0.3, 1.0);
    o.size_y_m = random.uniform(0.3, 1.0);
    o.radius_m = random.uniform(0.2, 0.5);
    scenario.obstacles.push_back(o);
  }
  for (const char* name : {"green", "blue"}) {
    const bool green = name[0] == 'g';
    scenario.intruders.push_back(picket::test::intruder_at(name, Pose2{green ? 6.0 : 18.0, kArena_m / 2.0, 0.0},
                                                           green ? picket::scenario::Color{20, 200, 30}
                                                                 : picket::scenario::Color{20, 30, 220}));
  }
  return scenario;
}

// `count` robots at free poses, each driving its own arc, so the frames differ from one to the next
std::vector<std::uint32_t> place_robots(World& world, int count) {
  RandomStream random(5);
  std::vector<std::uint32_t> ids;
  for (int attempt = 0; static_cast<int>(ids.size()) < count && attempt < 100000; ++attempt) {
    const Pose2 pose{random.uniform(1.0, kArena_m - 1.0), random.uniform(1.0, kArena_m - 1.0), random.uniform(-3.1, 3.1)};
    if (!world.is_pose_free(pose, picket::scenario::kPioneerFootprintRadius_m)) continue;
    const auto id = static_cast<std::uint32_t>(3 * ids.size() + 2);  // sparse ids, not 1..n
    world.add_robot(id, pose);
    world.set_wheel_speeds(id, 1.0 + 0.05 * static_cast<double>(ids.size()), 2.0);
    ids.push_back(id);
  }
  return ids;
}

bool same_bits(const SonarScan& a, const SonarScan& b) { return std::memcmp(a.data(), b.data(), sizeof a) == 0; }

void require_same_view(const CameraView& a, const CameraView& b) {
  REQUIRE(a.robot_id == b.robot_id);
  REQUIRE(a.valid == b.valid);
  REQUIRE(a.frame.rgb == b.frame.rgb);
  REQUIRE(a.frame.depth_mm == b.frame.depth_mm);
  REQUIRE(a.frame.object_id == b.frame.object_id);
  REQUIRE(a.intruders.size() == b.intruders.size());
  for (std::size_t j = 0; j < a.intruders.size(); ++j) {
    REQUIRE(a.intruders[j].pixels == b.intruders[j].pixels);
    REQUIRE(std::memcmp(&a.intruders[j].nearest_depth_m, &b.intruders[j].nearest_depth_m, sizeof(double)) == 0);
  }
}

}  // namespace

TEST_CASE("parallel sensing is bit-identical to the single-thread sensors, frame after frame", "[sensor_pool]") {
  const Scenario scenario = busy_scenario();
  World world(scenario);
  const std::vector<std::uint32_t> ids = place_robots(world, kRobots);
  REQUIRE(ids.size() == static_cast<std::size_t>(kRobots));
  for (const unsigned threads : {2U, 4U}) {
    CAPTURE(threads);
    // the serial reference and the pool each keep their own noise streams, started from the same seeds
    SonarArray serial_sonar(world);
    CameraRig serial_rig(world);
    CameraRig pool_rig(world);
    SensorPool pool(world, pool_rig, threads);
    REQUIRE(pool.threads() == threads);
    std::uint64_t frames_with_echoes = 0;
    std::uint64_t frames_with_intruders = 0;
    for (int frame = 0; frame < 6; ++frame) {
      CAPTURE(frame);
      for (int s = 0; s < 16; ++s) world.step();
      // the pool reads first, so it is the one that meets ODE's stale geom boxes after the steps
      pool_rig.update_scene();
      const std::vector<RobotSensing>& got = pool.sense_all(ids, true);
      serial_rig.update_scene();
      REQUIRE(got.size() == ids.size());
      for (std::size_t i = 0; i < ids.size(); ++i) {
        REQUIRE(got[i].robot_id == ids[i]);
        const SonarScan expected = serial_sonar.scan(ids[i]);
        REQUIRE(same_bits(got[i].sonar, expected));
        for (const double r : expected) frames_with_echoes += std::isfinite(r) ? 1 : 0;
        REQUIRE(got[i].camera != nullptr);
        const CameraView& view = serial_rig.render(ids[i]);
        require_same_view(*got[i].camera, view);
        for (const auto& v : view.intruders) frames_with_intruders += v.pixels > 0 ? 1 : 0;
      }
      // a sonar-only frame in between advances only the sonar streams, as the serial sensors do
      const std::vector<RobotSensing>& sonar_only = pool.sense_all(ids, false);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        REQUIRE(sonar_only[i].camera == nullptr);
        REQUIRE(same_bits(sonar_only[i].sonar, serial_sonar.scan(ids[i])));
      }
    }
    // the comparison meant something: echoes and intruders were seen
    CHECK(frames_with_echoes > 100);
    CHECK(frames_with_intruders > 0);
  }
}

TEST_CASE("results are handed out in the order asked, on the calling thread", "[sensor_pool]") {
  const Scenario scenario = busy_scenario();
  World world(scenario);
  std::vector<std::uint32_t> ids = place_robots(world, 16);
  std::reverse(ids.begin(), ids.end());
  world.step();
  CameraRig rig(world);
  CameraRig serial_rig(world);
  SensorPool pool(world, rig, 3);
  SonarArray serial_sonar(world);
  std::vector<std::uint32_t> order;
  const std::thread::id caller = std::this_thread::get_id();
  bool on_caller = true;
  rig.update_scene();
  pool.sense_all(ids, true, [&](const RobotSensing& r) {
    order.push_back(r.robot_id);
    on_caller = on_caller && std::this_thread::get_id() == caller;
    REQUIRE(same_bits(r.sonar, serial_sonar.scan(r.robot_id)));
    require_same_view(*r.camera, serial_rig.render(r.robot_id));
  });
  CHECK(order == ids);
  CHECK(on_caller);
}

TEST_CASE("unknown and repeated ids are read like the serial sensors read them", "[sensor_pool]") {
  const Scenario scenario = busy_scenario();
  World world(scenario);
  const std::vector<std::uint32_t> placed = place_robots(world, 4);
  world.step();
  CameraRig rig(world);
  SensorPool pool(world, rig, 2);
  SonarArray serial_sonar(world);
  const std::vector<std::uint32_t> ids{placed[0], 7777, placed[1], placed[0]};
  const std::vector<RobotSensing>& got = pool.sense_all(ids, true);
  REQUIRE(got.size() == 4);
  CHECK(got[1].robot_id == 7777);
  CHECK_FALSE(got[1].camera->valid);
  for (const double r : got[1].sonar) CHECK(std::isinf(r));
  // a repeated robot draws its noise twice, in order, as two serial scans do
  CHECK(same_bits(got[0].sonar, serial_sonar.scan(placed[0])));
  CHECK(same_bits(got[2].sonar, serial_sonar.scan(placed[1])));
  CHECK(same_bits(got[3].sonar, serial_sonar.scan(placed[0])));
  CHECK(pool.sense_all({}, true).empty());
}

TEST_CASE("an exception from the hand-out stops the job cleanly and the pool stays usable", "[sensor_pool]") {
  const Scenario scenario = busy_scenario();
  World world(scenario);
  const std::vector<std::uint32_t> ids = place_robots(world, 12);
  world.step();
  CameraRig rig(world);
  SensorPool pool(world, rig, 2);
  int handed = 0;
  REQUIRE_THROWS_AS(pool.sense_all(ids, false,
                                   [&](const RobotSensing&) {
                                     if (++handed == 3) throw std::runtime_error("publisher failed");
                                   }),
                    std::runtime_error);
  CHECK(pool.sense_all(ids, false).size() == ids.size());
}

TEST_CASE("zero threads means one per hardware thread", "[sensor_pool]") {
  const Scenario scenario = busy_scenario();
  World world(scenario);
  CameraRig rig(world);
  SensorPool pool(world, rig, 0);
  CHECK(pool.threads() == std::max(1U, std::thread::hardware_concurrency()));
  SensorPool serial(world, rig, 1);
  CHECK(serial.threads() == 1U);
}
