// planar footprint geometry
#include <picket/sim/geometry2d.hpp>

#include <catch2/catch.hpp>

#include <numbers>

using picket::scenario::Shape;
using picket::sim::circle_inside;
using picket::sim::circle_overlaps;
using picket::sim::distance_to_footprint;
using picket::sim::Footprint;
using picket::sim::Rect;
using picket::sim::wrap_angle;

TEST_CASE("angles wrap into -pi up to but not including pi", "[geometry]") {
  CHECK(wrap_angle(0.5) == Approx(0.5));
  CHECK(wrap_angle(2.0 * std::numbers::pi + 0.5) == Approx(0.5));
  CHECK(wrap_angle(-2.0 * std::numbers::pi - 0.5) == Approx(-0.5));
  CHECK(wrap_angle(std::numbers::pi) == Approx(-std::numbers::pi));
}

TEST_CASE("distance to a rotated box and to a circle", "[geometry]") {
  Footprint box{Shape::kBox, 1.0, 1.0, std::numbers::pi / 2.0, 2.0, 0.5, 0.0};
  CHECK(distance_to_footprint(box, 1.0, 1.0) == 0.0);
  CHECK(distance_to_footprint(box, 1.0, 4.0) == Approx(1.0));  // long axis now along y
  CHECK(distance_to_footprint(box, 2.5, 1.0) == Approx(1.0));
  CHECK(distance_to_footprint(box, 2.5, 4.0) == Approx(std::sqrt(2.0)));
  Footprint circle{Shape::kCylinder, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0};
  CHECK(distance_to_footprint(circle, 3.0, 4.0) == Approx(4.0));
  CHECK(circle_overlaps(circle, 1.2, 0.0, 0.3));
  CHECK_FALSE(circle_overlaps(circle, 1.4, 0.0, 0.3));
  CHECK(circle_inside(Rect{0.0, 0.0, 2.0, 2.0}, 1.0, 1.0, 1.0));
  CHECK_FALSE(circle_inside(Rect{0.0, 0.0, 2.0, 2.0}, 1.0, 1.0, 1.01));
}
