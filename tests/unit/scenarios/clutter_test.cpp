// seeded clutter: deterministic, clear of everything, bounded, and strict about its settings
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <string>

#include "scenario_test_util.hpp"

using picket::scenario::Obstacle;
using picket::scenario::Scenario;
using picket::scenario::Shape;
using picket::scenario::test::parse;

namespace {

// a world with one of everything to keep clear of; the clutter section is appended
std::string world_with_clutter(const std::string& clutter) {
  return R"(
arena: {size: [20, 20]}
obstacles:
  - {name: fixed_crate, pose: [10, 10], size: [2, 1]}
robots:
  - {id: 1, start: [2, 2, 45]}
  - {id: 2, start: [3, 2, 45]}
spawn_points:
  - [2, 3]
intruders:
  - {name: blue, color: blue, start: [16, 16]}
clutter:
)" + clutter;
}

Scenario load_clutter(const std::string& clutter) {
  return picket::scenario::parse_scenario(picket::scenario::test::model(world_with_clutter(clutter).c_str()), "test.yaml");
}

bool same_obstacle(const Obstacle& a, const Obstacle& b) {
  return a.name == b.name && a.shape == b.shape && a.pose.x_m == b.pose.x_m && a.pose.y_m == b.pose.y_m &&
         a.pose.yaw_rad == b.pose.yaw_rad && a.size_x_m == b.size_x_m && a.size_y_m == b.size_y_m &&
         a.radius_m == b.radius_m && a.height_m == b.height_m && a.color.r == b.color.r && a.color.g == b.color.g &&
         a.color.b == b.color.b;
}

// shortest distance between two footprints, brute force over points sampled on both outlines
// (independent of the library's own geometry)
struct Outline {
  std::vector<std::pair<double, double>> points;
};

Outline outline_of(const Obstacle& o) {
  constexpr int kSamples = 200;
  Outline out;
  if (o.shape == Shape::kCylinder) {
    for (int i = 0; i < kSamples; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kSamples;
      out.points.emplace_back(o.pose.x_m + o.radius_m * std::cos(a), o.pose.y_m + o.radius_m * std::sin(a));
    }
    return out;
  }
  const double c = std::cos(o.pose.yaw_rad);
  const double s = std::sin(o.pose.yaw_rad);
  for (int i = 0; i < kSamples; ++i) {
    // walk the perimeter of the box in its own frame
    const double t = 4.0 * i / kSamples;
    const double hx = o.size_x_m / 2.0;
    const double hy = o.size_y_m / 2.0;
    double lx = 0.0;
    double ly = 0.0;
    if (t < 1.0) {
      lx = -hx + 2.0 * hx * t;
      ly = -hy;
    } else if (t < 2.0) {
      lx = hx;
      ly = -hy + 2.0 * hy * (t - 1.0);
    } else if (t < 3.0) {
      lx = hx - 2.0 * hx * (t - 2.0);
      ly = hy;
    } else {
      lx = -hx;
      ly = hy - 2.0 * hy * (t - 3.0);
    }
    out.points.emplace_back(o.pose.x_m + c * lx - s * ly, o.pose.y_m + s * lx + c * ly);
  }
  return out;
}

double sampled_distance(const Outline& a, const Outline& b) {
  double best = 1e9;
  for (const auto& p : a.points) {
    for (const auto& q : b.points) best = std::min(best, std::hypot(p.first - q.first, p.second - q.second));
  }
  return best;
}

const char* kClutter = R"(  count: 25
  seed: 42
  region_min: [1, 1]
  region_max: [19, 19]
  min_size_m: 0.4
  max_size_m: 1.2
  height_m: 0.8
  clearance_m: 0.8
)";

}  // namespace

TEST_CASE("the same seed gives the same clutter, another seed another", "[scenario][clutter]") {
  const Scenario first = load_clutter(kClutter);
  const Scenario second = load_clutter(kClutter);
  REQUIRE(first.obstacles.size() == 26);  // fixed_crate + 25
  REQUIRE(second.obstacles.size() == first.obstacles.size());
  for (std::size_t i = 0; i < first.obstacles.size(); ++i) {
    CHECK(same_obstacle(first.obstacles[i], second.obstacles[i]));
  }

  std::string other_seed = kClutter;
  other_seed.replace(other_seed.find("seed: 42"), 8, "seed: 43");
  const Scenario third = load_clutter(other_seed);
  REQUIRE(third.obstacles.size() == first.obstacles.size());
  int differing = 0;
  for (std::size_t i = 1; i < first.obstacles.size(); ++i) {
    differing += same_obstacle(first.obstacles[i], third.obstacles[i]) ? 0 : 1;
  }
  CHECK(differing == 25);
}

TEST_CASE("clutter is pinned: the same numbers on every machine", "[scenario][clutter]") {
  // these values come from the portable splitmix64 stream; if they change, every seeded world changes
  const Scenario loaded = load_clutter(kClutter);
  const Obstacle& first = loaded.obstacles.at(1);
  INFO(std::setprecision(17) << first.name << " " << first.pose.x_m << " " << first.pose.y_m << " " << first.size_x_m << " " << first.radius_m);
  CHECK(first.name == "clutter_0");
  CHECK(first.shape == Shape::kCylinder);
  CHECK(first.pose.x_m == Approx(3.8783870717845619).epsilon(1e-12));
  CHECK(first.pose.y_m == Approx(6.0148203445924961).epsilon(1e-12));
  CHECK(first.radius_m == Approx(0.33767628660945503).epsilon(1e-12));
}

TEST_CASE("clutter keeps clear of every body and of itself", "[scenario][clutter]") {
  const Scenario loaded = load_clutter(kClutter);
  CHECK(loaded.clutter.count == 25);
  CHECK(loaded.clutter.seed == 42);
  std::vector<Obstacle> keep_clear{loaded.obstacles[0]};
  const auto as_cylinder = [](double x, double y, double radius) {
    Obstacle o;
    o.shape = Shape::kCylinder;
    o.pose.x_m = x;
    o.pose.y_m = y;
    o.radius_m = radius;
    return o;
  };
  for (const auto& robot : loaded.robots) {
    keep_clear.push_back(as_cylinder(robot.start.x_m, robot.start.y_m, picket::scenario::kPioneerFootprintRadius_m));
  }
  for (const auto& spawn : loaded.spawn_points) {
    keep_clear.push_back(as_cylinder(spawn.x_m, spawn.y_m, picket::scenario::kPioneerFootprintRadius_m));
  }
  for (const auto& intruder : loaded.intruders) {
    Obstacle o;
    o.pose = intruder.start;
    o.size_x_m = intruder.length_m;
    o.size_y_m = intruder.width_m;
    keep_clear.push_back(o);
  }
  // sampled outlines can only overestimate the true distance, by about half a sample spacing (< 2 cm
  // here), so any real breach of the clearance beyond that shows
  std::vector<Obstacle> placed(loaded.obstacles.begin() + 1, loaded.obstacles.end());
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Obstacle& o = placed[i];
    INFO(o.name);
    CHECK(o.name == "clutter_" + std::to_string(i));
    CHECK(o.height_m == 0.8);
    if (o.shape == Shape::kBox) {
      CHECK(o.size_x_m >= 0.4);
      CHECK(o.size_x_m <= 1.2);
    } else {
      CHECK(o.radius_m * 2.0 >= 0.4);
      CHECK(o.radius_m * 2.0 <= 1.2);
    }
    // clutter never wears an intruder's colour: blue or green must not dominate
    const int r = o.color.r;
    const int g = o.color.g;
    const int b = o.color.b;
    CHECK_FALSE((b > r + 40 && b > g + 40));
    CHECK_FALSE((g > r + 40 && g > b + 40));
    const Outline mine = outline_of(o);
    for (const auto& p : mine.points) {
      CHECK(p.first >= 1.0 - 1e-9);
      CHECK(p.first <= 19.0 + 1e-9);
      CHECK(p.second >= 1.0 - 1e-9);
      CHECK(p.second <= 19.0 + 1e-9);
    }
    for (const Obstacle& other : keep_clear) {
      CHECK(sampled_distance(mine, outline_of(other)) >= 0.8);
    }
    for (std::size_t j = 0; j < i; ++j) {
      CHECK(sampled_distance(mine, outline_of(placed[j])) >= 0.8);
    }
  }
}

TEST_CASE("clutter uses both shapes and its region defaults to the floor", "[scenario][clutter]") {
  const Scenario loaded = load_clutter("  count: 30\n  seed: 7\n");
  CHECK(loaded.clutter.region_min.x_m == 0.2);
  CHECK(loaded.clutter.region_max.y_m == 19.8);
  int boxes = 0;
  int cylinders = 0;
  for (std::size_t i = 1; i < loaded.obstacles.size(); ++i) {
    (loaded.obstacles[i].shape == Shape::kBox ? boxes : cylinders) += 1;
  }
  CHECK(boxes + cylinders == 30);
  CHECK(boxes > 5);
  CHECK(cylinders > 5);
  CHECK(load_clutter("  count: 0\n").obstacles.size() == 1);
}

TEST_CASE("clutter that cannot fit gives up with a clear error", "[scenario][clutter][errors]") {
  const auto error = [] {
    try {
      (void)load_clutter("  count: 100\n  seed: 3\n  min_size_m: 1.0\n  max_size_m: 1.2\n");
    } catch (const picket::scenario::ScenarioError& e) {
      return std::string(e.what()) + "|" + std::to_string(e.line()) + "|" + e.key();
    }
    return std::string("no error");
  }();
  // the clutter section opens on line 12 of world_with_clutter (its first key, count)
  CHECK_THAT(error, Catch::Matchers::Contains("of 100 obstacles in 50000 tries (seed 3)"));
  CHECK_THAT(error, Catch::Matchers::EndsWith("|12|clutter"));
}

TEST_CASE("clutter settings are validated", "[scenario][clutter][errors]") {
  CHECK_SCENARIO_ERROR("clutter: {count: -1}\n", 1, "clutter.count", "[0, 50000]");
  CHECK_SCENARIO_ERROR("clutter: {count: 2, min_size_m: 1, max_size_m: 0.5}\n", 1, "clutter.max_size_m",
                       "max_size_m 0.5 is below min_size_m 1");
  CHECK_SCENARIO_ERROR("clutter: {count: 2, clearance_m: -1}\n", 1, "clutter.clearance_m", ">= 0");
  CHECK_SCENARIO_ERROR("clutter:\n  count: 2\n  region_max: [25, 10]\n", 3, "clutter.region_max",
                       "reaches outside the arena's inner area");
  CHECK_SCENARIO_ERROR("clutter:\n  region_min: [10, 10]\n  region_max: [5, 15]\n", 3, "clutter.region_max",
                       "must be above and right of region_min");
  // a user name that the clutter will generate
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {name: clutter_1, pose: [10, 10]}
clutter: {count: 3}
)", 2, "obstacles[0].name", "taken by the seeded clutter");
}
