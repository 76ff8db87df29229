// the worlds the world, sonar and camera tests build: arenas, obstacles and intruders in code, stepping,
// and looking a body up (one place, instead of a preamble in every test file)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "picket/scenario/scenario.hpp"
#include "picket/sim/world.hpp"

namespace picket::test {

// An empty walled arena `size_x_m` by `size_y_m` (everything else the scenario's defaults).
scenario::Scenario open_arena(const std::string& name, double size_x_m, double size_y_m);
// A box obstacle `size_x_m` by `size_y_m`, `height_m` tall, its footprint centred at (`x_m`, `y_m`), at yaw `yaw_rad`.
scenario::Obstacle box_obstacle(const std::string& name, double x_m, double y_m, double size_x_m, double size_y_m,
                                double height_m = 1.0, double yaw_rad = 0.0);
// A cylinder obstacle of radius `radius_m` centred at (`x_m`, `y_m`).
scenario::Obstacle cylinder_obstacle(const std::string& name, double x_m, double y_m, double radius_m);
// An intruder starting at `start`, painted `color`, standing still until its motion is set.
scenario::Intruder intruder_at(const std::string& name, const scenario::Pose2& start,
                            const scenario::Color& color = scenario::Color{0, 0, 255});

// Steps `world` for `seconds` of sim time (rounded to whole physics steps).
void run_for(sim::World& world, double seconds);
// A copy of the body named `name` (callers pass the temporary World::bodies() returns); fails the test
// when there is none.
sim::BodyState body_named(const std::vector<sim::BodyState>& bodies, const std::string& name);

}  // namespace picket::test
