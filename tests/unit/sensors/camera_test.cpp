// the camera rig: the world as prisms with stable ids, intruders seen (or hidden), their distance,
// seeded noise
#include <picket/sim/sensors.hpp>
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <cmath>

#include "world_builders.hpp"

namespace {

using picket::scenario::Intruder;
using picket::scenario::Scenario;
using picket::sim::CameraRig;
using picket::sim::CameraView;
using picket::sim::Pose2;
using picket::sim::World;
using picket::test::intruder_at;

constexpr double kIntruderLength = 0.45;

// a robot at (5, 10) looking east: green 5 m ahead, blue off to the side outside the view
Scenario intruder_ahead() {
  Scenario scenario;
  scenario.name = "camera";
  Intruder green = intruder_at("green", Pose2{10.0, 10.0, 0.0}, {20, 200, 30});
  green.length_m = kIntruderLength;
  scenario.intruders.push_back(green);
  // due south of the robot: outside a 57 deg view
  scenario.intruders.push_back(intruder_at("blue", Pose2{5.0, 4.0, 0.0}, {20, 30, 220}));
  return scenario;
}

picket::sim::IntruderView seen(const CameraView& view, const std::string& name) {
  for (const auto& v : view.intruders) {
    if (v.name == name) return v;
  }
  FAIL("no intruder " << name);
  return {};
}

}  // namespace

TEST_CASE("an intruder straight ahead is visible at its distance", "[camera]") {
  World world(intruder_ahead());
  world.add_robot(1, Pose2{5.0, 10.0, 0.0});
  world.step();
  CameraRig rig(world);
  rig.update_scene();
  const CameraView& view = rig.render(1);
  REQUIRE(view.valid);
  CHECK(view.frame.width_px == 160);
  CHECK(view.frame.height_px == 120);
  const auto& green = seen(view, "green");
  const double camera_x = 5.0 + world.scenario().camera.mount_forward_m;
  CHECK(green.pixels > 0);
  CHECK(green.distance_m == Approx(10.0 - camera_x).margin(0.01));
  CHECK(green.nearest_depth_m == Approx(10.0 - 0.5 * kIntruderLength - camera_x).margin(0.02));
  CHECK(seen(view, "blue").pixels == 0);
  // the robot's own chassis is never in its picture
  const std::uint16_t own = rig.object_id_of("robot_1");
  REQUIRE(own != 0);
  std::uint32_t count = 0;
  bool own_seen = false;
  for (const std::uint16_t id : view.frame.object_id) {
    own_seen = own_seen || id == own;
    count += id == green.object_id ? 1U : 0U;
  }
  CHECK_FALSE(own_seen);
  CHECK(count == green.pixels);
  CHECK(rig.body_name(green.object_id) == "green");
  CHECK(rig.body_name(0).empty());
  // the middle column shows green at the intruder's height and floor below
  const int column = view.frame.width_px / 2;
  bool green_in_column = false;
  for (int row = 0; row < view.frame.height_px; ++row) {
    const std::size_t p = static_cast<std::size_t>(row * view.frame.width_px + column);
    if (view.frame.object_id[p] == green.object_id) {
      green_in_column = true;
      CHECK(view.frame.rgb[3 * p + 1] > view.frame.rgb[3 * p]);  // greener than red
    }
  }
  CHECK(green_in_column);
}

TEST_CASE("an intruder hidden behind an obstacle shows no pixels", "[camera]") {
  Scenario scenario = intruder_ahead();
  scenario.obstacles.push_back(picket::test::box_obstacle("screen", 7.5, 10.0, 0.3, 2.0, 1.5));
  World world(scenario);
  world.add_robot(1, Pose2{5.0, 10.0, 0.0});
  world.step();
  CameraRig rig(world);
  rig.update_scene();
  const CameraView& view = rig.render(1);
  CHECK(seen(view, "green").pixels == 0);
  CHECK(std::isinf(seen(view, "green").nearest_depth_m));
  CHECK(seen(view, "green").distance_m == Approx(4.95).margin(0.01));  // the truth still knows where it is
  const std::uint16_t screen_id = rig.object_id_of("screen");
  bool screen_seen = false;
  for (const std::uint16_t id : view.frame.object_id) screen_seen = screen_seen || id == screen_id;
  CHECK(screen_seen);
}

TEST_CASE("other robots appear in a camera, with their Kinect", "[camera]") {
  World world(intruder_ahead());
  world.add_robot(1, Pose2{5.0, 10.0, 0.0});
  world.add_robot(2, Pose2{7.0, 10.0, 0.0});
  world.step();
  CameraRig rig(world);
  const CameraView& view = rig.render(1);
  const std::uint16_t other = rig.object_id_of("robot_2");
  std::uint32_t pixels = 0;
  for (const std::uint16_t id : view.frame.object_id) pixels += id == other ? 1U : 0U;
  CHECK(pixels > 0);
  // walls, 2 intruders, 2 robots, and each robot's Kinect block
  CHECK(rig.scene().prisms.size() == 4 + 2 + 2 * 2);
  CHECK_FALSE(rig.render(42).valid);
}

TEST_CASE("the light comes from the scenario's azimuth and elevation", "[camera]") {
  picket::scenario::Lighting lighting;
  lighting.direction_azimuth_deg = 90.0;
  lighting.direction_elevation_deg = 30.0;
  lighting.directional_color = {255, 128, 0};
  const picket::render::Light light = picket::sim::light_from(lighting);
  CHECK(light.dir_x == Approx(0.0).margin(1e-12));
  CHECK(light.dir_y == Approx(std::cos(30.0 * 3.141592653589793 / 180.0)));
  CHECK(light.dir_z == Approx(0.5));
  CHECK(light.color_g == Approx(128.0 / 255.0));
  CHECK(light.ambient == Approx(lighting.ambient));
}

TEST_CASE("camera noise changes the image and is reproducible from its seed", "[camera]") {
  Scenario scenario = intruder_ahead();
  World world(scenario);
  world.add_robot(1, Pose2{5.0, 10.0, 0.0});
  world.step();
  CameraRig clean(world);
  const picket::render::Frame truth = clean.render(1).frame;

  scenario.camera.depth_noise = true;
  scenario.camera.color_noise = true;
  World noisy_world(scenario);
  noisy_world.add_robot(1, Pose2{5.0, 10.0, 0.0});
  noisy_world.step();
  CameraRig a(noisy_world);
  CameraRig b(noisy_world);
  const picket::render::Frame fa = a.render(1).frame;
  const picket::render::Frame fb = b.render(1).frame;
  CHECK(fa.rgb == fb.rgb);
  CHECK(fa.depth_mm == fb.depth_mm);
  CHECK(fa.rgb != truth.rgb);
  CHECK(fa.depth_mm != truth.depth_mm);
  CHECK(fa.object_id == truth.object_id);  // the truth is noise-free
  // depth noise grows with distance squared: about 1.2 mm * d^2, so a few cm at 5 m at most
  for (std::size_t p = 0; p < fa.depth_mm.size(); ++p) {
    if (truth.depth_mm[p] == 0 || fa.depth_mm[p] == 0) continue;
    const double d = truth.depth_mm[p] / 1000.0;
    CHECK(std::abs(fa.depth_mm[p] - truth.depth_mm[p]) <= 1.0 + 6.0 * 1.2 * d * d);
  }
  // the next frame draws fresh noise
  const picket::render::Frame next = a.render(1).frame;
  CHECK(next.rgb != fa.rgb);
}
