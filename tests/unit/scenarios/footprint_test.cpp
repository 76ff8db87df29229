// the one floor geometry: distances, rays, walls, the angle wrap, the hash grid
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "picket/scenario/footprint.hpp"
#include "picket/scenario/random.hpp"

namespace picket::scenario {
namespace {

TEST_CASE("wrap_angle maps into [-pi, pi)", "[scenario][footprint]") {
  CHECK(wrap_angle(0.5) == Approx(0.5));
  CHECK(wrap_angle(2.0 * std::numbers::pi + 0.5) == Approx(0.5));
  CHECK(wrap_angle(-2.0 * std::numbers::pi - 0.5) == Approx(-0.5));
  CHECK(wrap_angle(std::numbers::pi) == Approx(-std::numbers::pi));
}

TEST_CASE("distance to a box and a circle, 0 inside", "[scenario][footprint]") {
  const Footprint box = Footprint::box(Pose2{1.0, 1.0, std::numbers::pi / 2}, 4.0, 2.0);
  CHECK(distance_to(box, {1.0, 1.0}) == 0.0);
  CHECK(distance_to(box, {1.0, 4.0}) == Approx(1.0));  // long axis now along y
  CHECK(distance_to(box, {2.5, 1.0}) == Approx(0.5));
  CHECK(distance_to(box, {3.0, 4.0}) == Approx(std::sqrt(2.0)));
  const Footprint circle = Footprint::circle({0.0, 0.0}, 1.0);
  CHECK(distance_to(circle, {3.0, 4.0}) == Approx(4.0));
  CHECK(distance_to(circle, {0.5, 0.0}) == 0.0);
}

TEST_CASE("rays meet boxes and circles within range", "[scenario][footprint]") {
  const Footprint box = Footprint::box(Pose2{5.0, 5.0, 0.0}, 2.0, 2.0);
  REQUIRE(ray_distance(box, {0.0, 5.0}, 0.0, 10.0));
  CHECK(*ray_distance(box, {0.0, 5.0}, 0.0, 10.0) == Approx(4.0));
  CHECK_FALSE(ray_distance(box, {0.0, 5.0}, 0.0, 3.9));
  CHECK_FALSE(ray_distance(box, {0.0, 5.0}, std::numbers::pi, 10.0));
  CHECK_FALSE(ray_distance(box, {0.0, 7.0}, 0.0, 10.0));
  CHECK(*ray_distance(box, {5.0, 5.0}, 0.0, 10.0) == 0.0);
  const Footprint circle = Footprint::circle({5.0, 0.0}, 1.0);
  CHECK(*ray_distance(circle, {0.0, 0.0}, 0.0, 10.0) == Approx(4.0));
  CHECK_FALSE(ray_distance(circle, {0.0, 2.0}, 0.0, 10.0));
}

TEST_CASE("the arena walls tile the rim without overlapping", "[scenario][footprint]") {
  Arena arena;
  arena.size_x_m = 10.0;
  arena.size_y_m = 8.0;
  arena.wall_thickness_m = 0.2;
  const auto walls = arena_walls(arena);
  CHECK(walls[0].name == "wall_south");
  CHECK(walls[3].name == "wall_east");
  // east and west fit between south and north: size_y - 2 thickness long
  CHECK(2.0 * walls[2].footprint.half_y_m == Approx(7.6));
  CHECK(2.0 * walls[0].footprint.half_x_m == Approx(10.0));
  for (std::size_t i = 0; i < walls.size(); ++i) {
    for (std::size_t j = i + 1; j < walls.size(); ++j) CHECK_FALSE(overlaps(walls[i].footprint, walls[j].footprint));
  }
  const Rect inner = inner_area(arena);
  CHECK(inner.lower.x_m == Approx(0.2));
  CHECK(inner.upper.y_m == Approx(7.8));
}

TEST_CASE("the footprint grid finds every near footprint the brute force finds", "[scenario][footprint]") {
  SplitMix64 random(42);
  std::vector<Footprint> prints;
  for (int i = 0; i < 400; ++i) {
    const Pose2 pose{random.uniform(0.0, 30.0), random.uniform(0.0, 30.0), random.uniform(0.0, 3.0)};
    if (i % 2 == 0) {
      prints.push_back(Footprint::box(pose, random.uniform(0.1, 1.5), random.uniform(0.1, 1.5)));
    } else {
      prints.push_back(Footprint::circle({pose.x_m, pose.y_m}, random.uniform(0.05, 0.8)));
    }
  }
  prints.push_back(Footprint::box(Pose2{15.0, 15.0, 0.0}, 40.0, 0.5));  // one long wall: the oversized list
  FootprintGrid grid(FootprintGrid::cell_for(prints, 0.3));
  for (std::size_t i = 0; i < prints.size(); ++i) grid.insert(i, prints[i]);
  for (std::size_t i = 0; i < prints.size(); ++i) {
    const std::vector<std::size_t> near = grid.near(prints[i], 0.3);
    for (std::size_t j = 0; j < prints.size(); ++j) {
      if (separation_m(prints[i], prints[j]) < 0.3) {
        INFO("footprints " << i << " and " << j);
        CHECK(std::binary_search(near.begin(), near.end(), j));
      }
    }
  }
}

TEST_CASE("one random stream: the same seed gives the same numbers", "[scenario][random]") {
  SplitMix64 a(7);
  SplitMix64 b(7);
  for (int i = 0; i < 100; ++i) CHECK(a.next() == b.next());
  // SplitMix64's first output for seed 0 (Vigna's reference implementation)
  CHECK(SplitMix64(0).next() == 0xe220a8397b1dcdafULL);
  SplitMix64 c(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = c.unit();
    CHECK((u >= 0.0 && u < 1.0));
    const double v = c.uniform_open0();
    CHECK((v > 0.0 && v <= 1.0));
  }
  CHECK(derive_seed(1, 0) != derive_seed(1, 1));
}

}  // namespace
}  // namespace picket::scenario
