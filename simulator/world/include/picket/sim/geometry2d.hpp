// planar geometry on body footprints: every body in picket stands on the floor as a vertical prism,
// so overlap questions (is this spawn pose free?) are answered exactly in the floor plane
#pragma once

#include <picket/scenario/scenario.hpp>

namespace picket::sim {

// a body's footprint on the floor: an oriented rectangle or a circle
struct Footprint {
  scenario::Shape shape{scenario::Shape::kBox};  // box or cylinder
  double x_m{0.0};                               // centre x
  double y_m{0.0};                               // centre y
  double yaw_rad{0.0};                           // box orientation
  double half_x_m{0.5};                          // box half extent along its own x
  double half_y_m{0.5};                          // box half extent along its own y
  double radius_m{0.5};                          // circle radius
};

// an axis-aligned rectangle of floor
struct Rect {
  double min_x_m{0.0};  // west edge
  double min_y_m{0.0};  // south edge
  double max_x_m{0.0};  // east edge
  double max_y_m{0.0};  // north edge
};

// Wraps an angle to [-pi, pi).
double wrap_angle(double angle_rad);

// Distance from point (x, y) to the footprint's outline, 0 when the point is inside it.
double distance_to_footprint(const Footprint& footprint, double x_m, double y_m);

// True if a circle of `radius_m` at (x, y) overlaps the footprint (touching counts as free).
bool circle_overlaps(const Footprint& footprint, double x_m, double y_m, double radius_m);

// True if the circle lies wholly inside the rectangle.
bool circle_inside(const Rect& rect, double x_m, double y_m, double radius_m);

}  // namespace picket::sim
