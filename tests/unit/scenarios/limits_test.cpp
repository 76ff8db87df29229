// the strict reader's file-wide rules, the ranges that keep the sim alive, validate() on scenarios
// built in code, and loading at scale
#include <catch2/catch.hpp>

#include <chrono>
#include <limits>
#include <string>

#include "scenario_test_util.hpp"

namespace picket::scenario {
namespace {

using test::parse;

TEST_CASE("one YAML document per file", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR("duration_s: 10\n---\nduration_s: 20\n", 3, "", "second YAML document");
  // a lone document marker is still one document
  CHECK(parse("---\nduration_s: 10\n").duration_s == 10.0);
}

TEST_CASE("YAML tags are refused wherever they are", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR("duration_s: !!str 5\n", 1, "", "YAML tag 'tag:yaml.org,2002:str'");
  CHECK_SCENARIO_ERROR("physics:\n  step_s: !!float 0.004\n", 2, "", "YAML tag");
  CHECK_SCENARIO_ERROR("arena: !!map {size: [10, 10]}\n", 1, "", "YAML tag");
  CHECK_SCENARIO_ERROR("obstacles:\n  - !custom {pose: [1, 1]}\n", 2, "", "YAML tag '!custom'");
}

TEST_CASE("booleans are true or false, never yes/no/on/off", "[scenario][parse][errors]") {
  for (const char* word : {"yes", "no", "on", "off", "y", "n"}) {
    const std::string text = std::string("sonar: {noise: ") + word + "}\n";
    INFO(text);
    CHECK_THROWS_WITH(parse_scenario(text, "test.yaml"),
                      Catch::Contains("test.yaml:1:") && Catch::Contains("sonar.noise") &&
                          Catch::Contains("expected true or false"));
  }
  CHECK(parse("sonar: {noise: true}\n").sonar.noise);
}

TEST_CASE("a physics step that would crash or stall the sim is refused with its reason",
          "[scenario][parse][errors]") {
  // 1e-300 aborts inside ODE; 1e-12 never finishes frame 0
  CHECK_SCENARIO_ERROR("physics: {step_s: 1e-300}\n", 1, "physics.step_s", "aborts inside ODE");
  CHECK_SCENARIO_ERROR("physics: {step_s: 1e-12}\n", 1, "physics.step_s", "in [0.0001, 0.05]");
  CHECK_SCENARIO_ERROR("physics: {step_s: 0.5}\n", 1, "physics.step_s", "wheel contacts blow up");
  CHECK_SCENARIO_ERROR("physics: {step_s: .inf}\n", 1, "physics.step_s", "expected a number");
  CHECK(parse("physics: {step_s: 0.001}\n").physics.step_s == 0.001);
}

TEST_CASE("sensor periods and camera sizes that would stall the sim are refused",
          "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR("sonar: {period_s: 1e-9}\n", 1, "sonar.period_s", "the sim does nothing else");
  CHECK_SCENARIO_ERROR("camera: {period_s: 1e6}\n", 1, "camera.period_s", "in [0.001, 10]");
  CHECK_SCENARIO_ERROR("camera: {width_px: 4096, height_px: 4096}\n", 1, "camera.width_px", "Kinect v1");
  CHECK_SCENARIO_ERROR("camera: {width_px: 1280, height_px: 960}\n", 1, "camera.height_px", "640x480");
  CHECK(parse("camera: {width_px: 640, height_px: 480}\n").camera.width_px == 640);
  // a period shorter than the physics step: the period is blamed where the file names it
  CHECK_SCENARIO_ERROR("physics: {step_s: 0.01}\nsonar: {period_s: 0.005}\n", 2, "sonar.period_s",
                       "shorter than the physics step");
  CHECK_SCENARIO_ERROR("physics: {step_s: 0.01}\ncamera: {period_s: 0.002}\n", 2, "camera.period_s",
                       "shorter than the physics step");
  CHECK_SCENARIO_ERROR("sonar: {period_s: 0.002}\nphysics:\n  step_s: 0.01\n", 1, "sonar.period_s", "0.01 s");
}

TEST_CASE("an arena beyond 1 km is refused", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR("arena: {size: [1e9, 10]}\n", 1, "arena.size[0]", "1 km");
}

TEST_CASE("validate() applies the loader's ranges to a scenario built in code", "[scenario][validate]") {
  Scenario scenario;
  scenario.source_file = "built.yaml";
  CHECK_NOTHROW(validate(scenario));
  const auto key_of = [](const Scenario& s) {
    try {
      validate(s);
    } catch (const ScenarioError& error) {
      CHECK(error.file() == "built.yaml");
      return error.key();
    }
    return std::string("(none)");
  };
  Scenario bad = scenario;
  bad.physics.gravity_m_s2 = -9.81;  // the world used to accept this (it only asked for finite)
  CHECK(key_of(bad) == "physics.gravity_m_s2");
  bad = scenario;
  bad.physics.step_s = 1e-300;
  CHECK(key_of(bad) == "physics.step_s");
  bad = scenario;
  bad.camera.width_px = 4096;
  bad.camera.height_px = 4096;
  CHECK(key_of(bad) == "camera.width_px");
  bad = scenario;
  bad.sonar.min_range_m = 6.0;
  CHECK(key_of(bad) == "sonar.min_range_m");
  bad = scenario;
  bad.arena.wall_thickness_m = 11.0;
  CHECK(key_of(bad) == "arena.wall_thickness_m");
  bad = scenario;
  bad.arena.size_x_m = std::numeric_limits<double>::quiet_NaN();
  CHECK(key_of(bad) == "arena.size");
  bad = scenario;
  bad.intruders.push_back(Intruder{});
  bad.intruders.back().motion.turn_period_s = 0.0;
  CHECK(key_of(bad) == "intruders[0].motion.turn_period_s");
  bad = scenario;
  bad.obstacles.push_back(Obstacle{});
  bad.obstacles.back().height_m = -1.0;
  CHECK(key_of(bad) == "obstacles[0].height_m");
}

// `count` boxes 0.5 m wide on a 1 m grid, in an arena just large enough
std::string many_obstacles(int count) {
  int side = 1;
  while (side * side < count) ++side;
  std::string text = "arena: {size: [" + std::to_string(side + 2) + ", " + std::to_string(side + 2) + "]}\nobstacles:\n";
  text.reserve(static_cast<std::size_t>(count) * 40);
  for (int i = 0; i < count; ++i) {
    const int x = i % side;
    const int y = i / side;
    text += "  - {pose: [" + std::to_string(x + 1.5) + ", " + std::to_string(y + 1.5) + "], size: [0.5, 0.5]}\n";
  }
  return text;
}

TEST_CASE("the whole-world checks are linear: 50,000 seeded obstacles in seconds, not minutes",
          "[scenario][clutter][scale]") {
  // clutter goes through the same footprint grid as the overlap check, without yaml-cpp's parse
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = parse(
      "arena: {size: [500, 500]}\nclutter: {count: 50000, seed: 3, min_size_m: 0.2, max_size_m: 0.4, clearance_m: 0.1}\n");
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(scenario.obstacles.size() == 50000);
  INFO("placed in " << elapsed_s << " s");
  // measured 2.8-4.6 s on a 2-core box at load 20 (other builds running); the bound catches a return
  // of the quadratic check (minutes), not a slow machine
  CHECK(elapsed_s < 10.0);
}

TEST_CASE("5,000 listed obstacles load, and an overlap among them is still found", "[scenario][parse][scale]") {
  // 5,000 took 5.4 s before the grid; what remains is mostly yaml-cpp 0.7's own parse, which grows
  // faster than linearly (docs/decisions/config.md)
  const std::string text = many_obstacles(5000);
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario = parse_scenario(text, "many.yaml");
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(scenario.obstacles.size() == 5000);
  INFO("loaded in " << elapsed_s << " s");
  CHECK(elapsed_s < 10.0);
  const std::string overlapping = text + "  - {name: late, pose: [1.6, 1.5], size: [0.5, 0.5]}\n";
  CHECK_THROWS_WITH(parse_scenario(overlapping, "many.yaml"),
                    Catch::Contains("obstacle 'late' overlaps obstacle 'obstacle_0'"));
}

}  // namespace
}  // namespace picket::scenario
