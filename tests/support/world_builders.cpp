#include "world_builders.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace picket::test {

scenario::Scenario open_arena(const std::string& name, double size_x_m, double size_y_m) {
  scenario::Scenario s;
  s.name = name;
  s.arena.size_x_m = size_x_m;
  s.arena.size_y_m = size_y_m;
  return s;
}

scenario::Obstacle box_obstacle(const std::string& name, double x_m, double y_m, double size_x_m, double size_y_m,
                                double height_m, double yaw_rad) {
  scenario::Obstacle o;
  o.name = name;
  o.shape = scenario::Shape::kBox;
  o.pose = scenario::Pose2{x_m, y_m, yaw_rad};
  o.size_x_m = size_x_m;
  o.size_y_m = size_y_m;
  o.height_m = height_m;
  return o;
}

scenario::Obstacle cylinder_obstacle(const std::string& name, double x_m, double y_m, double radius_m) {
  scenario::Obstacle o;
  o.name = name;
  o.shape = scenario::Shape::kCylinder;
  o.pose = scenario::Pose2{x_m, y_m, 0.0};
  o.radius_m = radius_m;
  return o;
}

scenario::Intruder intruder_at(const std::string& name, const scenario::Pose2& start, const scenario::Color& color) {
  scenario::Intruder i;
  i.name = name;
  i.start = start;
  i.color = color;
  return i;
}

void run_for(sim::World& world, double seconds) {
  const auto steps = static_cast<long>(std::lround(seconds / world.step_s()));
  for (long i = 0; i < steps; ++i) world.step();
}

sim::BodyState body_named(const std::vector<sim::BodyState>& bodies, const std::string& name) {
  for (const sim::BodyState& body : bodies) {
    if (body.name == name) return body;
  }
  FAIL("no body named " << name);
  return {};
}

}  // namespace picket::test
