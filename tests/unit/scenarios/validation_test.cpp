// whole-world checks: unique names and ids, bodies inside the walls, no overlaps (exact tests)
#include <catch2/catch.hpp>

#include "scenario_test_util.hpp"

using picket::scenario::Scenario;
using picket::scenario::test::parse;

TEST_CASE("robot ids must be unique", "[scenario][validate][errors]") {
  CHECK_SCENARIO_ERROR(R"(
robots:
  - {id: 1, start: [2, 2]}
  - {id: 2, start: [4, 2]}
  - id: 1
    start: [6, 2]
)", 4, "robots[2].id", "duplicate robot id '1' (first used by robots[0].id at line 2)");
}

TEST_CASE("body names must be unique across obstacles and intruders", "[scenario][validate][errors]") {
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: crate, pose: [3, 3]}
  - {name: crate, pose: [6, 3]}
)", 3, "obstacles[1].name", "duplicate name 'crate'");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: blue, pose: [3, 3]}
intruders:
  - {name: blue, start: [8, 8]}
)", 4, "intruders[0].name", "first used by obstacles[0].name at line 2");
  // a generated name counts too
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {pose: [3, 3]}
  - {name: obstacle_0, pose: [6, 3]}
)", 3, "obstacles[1].name", "duplicate name 'obstacle_0' (first used by obstacles[0] at line 2)");
}

TEST_CASE("every body must stand inside the walls", "[scenario][validate][errors]") {
  // inner area of the default 20 m arena with 0.2 m walls: [0.2, 19.8] on both axes
  CHECK_SCENARIO_ERROR(R"(
robots:
  - {id: 1, start: [5, 5]}
  - id: 2
    start: [0.45, 5]
)", 4, "robots[1].start", "robot 2 at (0.45, 5) reaches outside the arena's inner area [0.2, 19.8] x [0.2, 19.8]");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: long, pose: [19, 10], size: [2, 1]}
)", 2, "obstacles[0].pose", "obstacle 'long'");
  // a box whose centre and axis-aligned extents fit, but whose rotated corner does not
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: turned, pose: {x: 10, y: 19.1, yaw_deg: 45}, size: [1, 1]}
)", 2, "obstacles[0].pose", "obstacle 'turned'");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: pillar, shape: cylinder, pose: [10, 0.6], radius_m: 0.5}
)", 2, "obstacles[0].pose", "obstacle 'pillar'");
  CHECK_SCENARIO_ERROR("spawn_points:\n  - [3, 3]\n  - [19.7, 3]\n", 3, "spawn_points[1]", "spawn point 1");
  CHECK_SCENARIO_ERROR("intruders:\n  - {name: blue, start: [10, 25]}\n", 2, "intruders[0].start", "intruder 'blue'");
  CHECK_SCENARIO_ERROR("arena: {size: [10, 10]}\nrobots:\n  - {id: 1, start: [12, 5]}\n", 3, "robots[0].start",
                       "[0.2, 9.8]");
  // a body that just touches the wall is inside
  CHECK_NOTHROW(parse("obstacles:\n  - {pose: [0.7, 10], size: [1, 1]}\n"));
  CHECK_NOTHROW(parse("robots:\n  - {id: 1, start: [0.5, 10]}\n"));
}

TEST_CASE("waypoints must leave room for their body inside the walls", "[scenario][validate][errors]") {
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: blue
    start: [5, 5]
    motion:
      kind: waypoints
      waypoints:
        - [10, 10]
        - [19.9, 10]
)", 8, "intruders[0].motion.waypoints[1]", "waypoint (19.9, 10) leaves no room");
  CHECK_SCENARIO_ERROR("obstacles:\n  - {pose: [5, 5], waypoints: [[5, 0.4]]}\n", 2, "obstacles[0].waypoints[0]",
                       "leaves no room");
}

TEST_CASE("overlapping bodies are errors naming both", "[scenario][validate][errors]") {
  // box/box, axis-aligned
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: a, pose: [5, 5], size: [2, 2]}
  - {name: b, pose: [6.5, 5.5], size: [2, 2]}
)", 3, "obstacles[1].pose", "obstacle 'b' overlaps obstacle 'a' (obstacles[0].pose, line 2) by 0.5 m");
  // circle/circle
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: a, shape: cylinder, pose: [5, 5], radius_m: 0.5}
  - {name: b, shape: cylinder, pose: [5.9, 5], radius_m: 0.5}
)", 3, "obstacles[1].pose", "overlaps obstacle 'a'");
  // robot/robot: two footprints of 0.30 m closer than 0.60 m
  CHECK_SCENARIO_ERROR(R"(
robots:
  - {id: 1, start: [5, 5]}
  - {id: 2, start: [5.55, 5]}
)", 3, "robots[1].start", "robot 2 overlaps robot 1");
  // robot against a box obstacle written after it: the later one is blamed
  CHECK_SCENARIO_ERROR(R"(
robots:
  - {id: 1, start: [5, 5]}
obstacles:
  - {name: crate, pose: [5.6, 5], size: [1, 1]}
)", 4, "obstacles[0].pose", "obstacle 'crate' overlaps robot 1 (robots[0].start, line 2)");
  // spawn point on a robot
  CHECK_SCENARIO_ERROR(R"(
robots:
  - {id: 1, start: [5, 5]}
spawn_points:
  - [5.3, 5.3]
)", 4, "spawn_points[0]", "spawn point 0 overlaps robot 1");
  // intruder footprint (0.45 x 0.38, turned 90 deg) against a cylinder
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: post, shape: cylinder, pose: [10, 10.5], radius_m: 0.3}
intruders:
  - {name: green, start: {x: 10, y: 10, yaw_deg: 90}}
)", 4, "intruders[0].start", "intruder 'green' overlaps obstacle 'post'");
  // intruder against a robot
  CHECK_SCENARIO_ERROR(R"(
robots:
  - {id: 1, start: [5, 5]}
intruders:
  - {name: blue, start: [5.5, 5]}
)", 4, "intruders[0].start", "overlaps robot 1");
}

TEST_CASE("the overlap tests are exact, not bounding boxes", "[scenario][validate]") {
  // two boxes turned 45 deg whose axis-aligned bounds overlap but whose diamonds do not
  CHECK_NOTHROW(parse(R"(
obstacles:
  - {name: a, pose: {x: 5, y: 5, yaw_deg: 45}, size: [1, 1]}
  - {name: b, pose: {x: 5.8, y: 5.8, yaw_deg: 45}, size: [1, 1]}
)"));
  // the same pair closer: their faces now interpenetrate
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: a, pose: {x: 5, y: 5, yaw_deg: 45}, size: [1, 1]}
  - {name: b, pose: {x: 5.6, y: 5.6, yaw_deg: 45}, size: [1, 1]}
)", 3, "obstacles[1].pose", "overlaps obstacle 'a'");
  // a diamond whose bounds overlap an upright box beside its point, but whose sides do not
  CHECK_NOTHROW(parse(R"(
obstacles:
  - {name: upright, pose: [5, 5], size: [1, 1]}
  - {name: diamond, pose: {x: 6.0, y: 6.0, yaw_deg: 45}, size: [1, 1]}
)"));
  // a circle beside a box corner: bounds overlap, shapes do not (corner distance 0.566 > 0.5)
  CHECK_NOTHROW(parse(R"(
obstacles:
  - {name: box, pose: [5, 5], size: [1, 1]}
  - {name: drum, shape: cylinder, pose: [5.9, 5.9], radius_m: 0.5}
)"));
  // and slightly closer it touches the corner (0.424 < 0.5)
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: box, pose: [5, 5], size: [1, 1]}
  - {name: drum, shape: cylinder, pose: [5.8, 5.8], radius_m: 0.5}
)", 3, "obstacles[1].pose", "overlaps obstacle 'box'");
  // a circle against a box's face, rotated box
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: plank, pose: {x: 5, y: 5, yaw_deg: 90}, size: [4, 0.2]}
  - {name: drum, shape: cylinder, pose: [5.5, 6.5], radius_m: 0.45}
)", 3, "obstacles[1].pose", "overlaps obstacle 'plank'");
  CHECK_NOTHROW(parse(R"(
obstacles:
  - {name: plank, pose: {x: 5, y: 5, yaw_deg: 90}, size: [4, 0.2]}
  - {name: drum, shape: cylinder, pose: [5.5, 6.5], radius_m: 0.35}
)"));
}

TEST_CASE("bodies may touch without overlapping", "[scenario][validate]") {
  const Scenario loaded = parse(R"(
obstacles:
  - {name: a, pose: [5, 5], size: [2, 2]}
  - {name: b, pose: [7, 5], size: [2, 2]}
  - {name: c, shape: cylinder, pose: [5, 7], radius_m: 1}
robots:
  - {id: 1, start: [5, 3.7]}
)");
  CHECK(loaded.obstacles.size() == 3);
}
