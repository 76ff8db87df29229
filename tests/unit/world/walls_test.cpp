// the monitor measures the walls the world builds: both come from scenario::arena_walls
#include <picket/monitor/floor_geometry.hpp>
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <string>

#include "world_builders.hpp"

namespace {

TEST_CASE("the monitor's walls are the world's walls", "[world][geometry]") {
  picket::scenario::Scenario scenario = picket::test::open_arena("walls", 12.0, 7.0);
  scenario.arena.wall_thickness_m = 0.3;
  const picket::sim::World world(scenario);
  const auto monitor_walls = picket::monitor::wall_footprints(scenario.arena);
  const auto bodies = world.bodies();
  std::size_t matched = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].kind != picket::sim::BodyKind::kWall) continue;
    const picket::scenario::Footprint built = world.footprint(i);
    for (const auto& wall : monitor_walls) {
      if (wall.name != bodies[i].name) continue;
      INFO(wall.name);
      CHECK(wall.x_m == built.centre.x_m);
      CHECK(wall.y_m == built.centre.y_m);
      CHECK(wall.half_x_m == built.half_x_m);
      CHECK(wall.half_y_m == built.half_y_m);
      CHECK(wall.yaw_rad == built.yaw_rad);
      ++matched;
    }
  }
  CHECK(matched == 4);
  // east and west fit between south and north (the monitor used to make them size_y long)
  for (const auto& wall : monitor_walls) {
    if (wall.name == "wall_east") CHECK(2.0 * wall.half_y_m == Approx(7.0 - 2.0 * 0.3));
  }
}

}  // namespace
