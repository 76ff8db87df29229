#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "picket/monitor/floor_geometry.hpp"
#include "picket/monitor/percentile.hpp"
#include "picket/monitor/run_metrics.hpp"

using namespace picket::monitor;

namespace {

Footprint box_at(double x, double y, double sx, double sy, double yaw = 0.0) {
  Footprint f;
  f.shape = FootprintShape::kBox;
  f.x_m = x;
  f.y_m = y;
  f.yaw_rad = yaw;
  f.half_x_m = sx / 2;
  f.half_y_m = sy / 2;
  return f;
}

Footprint circle_at(double x, double y, double r) {
  Footprint f;
  f.shape = FootprintShape::kCircle;
  f.x_m = x;
  f.y_m = y;
  f.radius_m = r;
  return f;
}

}  // namespace

TEST_CASE("point to box distance is exact on faces, at corners and inside", "[monitor][geometry]") {
  const Footprint b = box_at(5, 5, 2, 1);
  CHECK(distance_to_footprint(b, 8, 5) == Approx(2.0));
  CHECK(distance_to_footprint(b, 5, 3) == Approx(1.5));
  CHECK(distance_to_footprint(b, 7, 7) == Approx(std::hypot(1.0, 1.5)));
  CHECK(distance_to_footprint(b, 5.5, 5.2) == 0.0);
  // turned a quarter: its 2 m side now runs along y
  const Footprint turned = box_at(5, 5, 2, 1, std::numbers::pi / 2);
  CHECK(distance_to_footprint(turned, 8, 5) == Approx(2.5));
  CHECK(distance_to_footprint(turned, 5, 8) == Approx(2.0));
}

TEST_CASE("point to circle distance", "[monitor][geometry]") {
  const Footprint c = circle_at(0, 0, 1);
  CHECK(distance_to_footprint(c, 3, 4) == Approx(4.0));
  CHECK(distance_to_footprint(c, 0.5, 0) == 0.0);
}

TEST_CASE("rays meet boxes and circles at the right range, or not at all", "[monitor][geometry]") {
  const Footprint b = box_at(5, 5, 2, 1);
  REQUIRE(ray_distance(b, 0, 5, 0.0, 10.0));
  CHECK(*ray_distance(b, 0, 5, 0.0, 10.0) == Approx(4.0));
  CHECK_FALSE(ray_distance(b, 0, 5, 0.0, 3.9));          // beyond range
  CHECK_FALSE(ray_distance(b, 0, 5, std::numbers::pi, 10.0));  // pointing away
  CHECK_FALSE(ray_distance(b, 0, 7, 0.0, 10.0));          // passes above it
  CHECK(*ray_distance(b, 5, 5, 0.0, 10.0) == 0.0);        // from inside
  CHECK(*ray_distance(b, 5, 0, std::numbers::pi / 2, 10.0) == Approx(4.5));
  const Footprint c = circle_at(5, 0, 1);
  CHECK(*ray_distance(c, 0, 0, 0.0, 10.0) == Approx(4.0));
  CHECK_FALSE(ray_distance(c, 0, 2, 0.0, 10.0));
}

TEST_CASE("boundary walls lie inside the arena rectangle", "[monitor][geometry]") {
  picket::scenario::Arena a;
  a.size_x_m = 10;
  a.size_y_m = 8;
  a.wall_thickness_m = 0.2;
  const auto walls = wall_footprints(a);
  REQUIRE(walls.size() == 4);
  double north = INFINITY;
  double east = INFINITY;
  for (const auto& w : walls) {
    if (auto d = ray_distance(w, 5, 4, std::numbers::pi / 2, 10)) north = std::min(north, *d);
    if (auto d = ray_distance(w, 5, 4, 0.0, 10)) east = std::min(east, *d);
  }
  CHECK(north == Approx(3.8));
  CHECK(east == Approx(4.8));
}

TEST_CASE("percentiles interpolate between closest ranks", "[monitor][percentile]") {
  CHECK(percentile({4, 1, 3, 2}, 50) == Approx(2.5));
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i);
  CHECK(percentile(hundred, 99) == Approx(99.01));
  CHECK(percentile(hundred, 50) == Approx(50.5));
  CHECK(percentile(hundred, 0) == 1.0);
  CHECK(percentile(hundred, 100) == 100.0);
  CHECK(percentile({7.0}, 99) == 7.0);
  CHECK(std::isnan(percentile({}, 50)));
}

TEST_CASE("the thesis's 10-of-32768-pixel threshold scales to the camera", "[monitor][geometry]") {
  CHECK(scaled_visibility_pixels(160, 120) == 6);
  CHECK(scaled_visibility_pixels(256, 128) == 10);
  CHECK(scaled_visibility_pixels(1, 1) == 1);
  CHECK(scaled_visibility_pixels(640, 480) == 94);
}
