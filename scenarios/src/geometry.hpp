// footprints on the floor and the exact tests between them: circle/circle, box/circle, box/box
// (separating axis), containment in a rectangle
#pragma once

#include "picket/scenario/scenario.hpp"

namespace picket::scenario {

// bodies may touch (share a face) but not interpenetrate by more than this
inline constexpr double kTouchTolerance_m = 1e-6;

// what a body covers on the floor: a circle or an oriented box
struct Footprint {
  enum class Kind { kCircle, kBox };
  Kind kind{Kind::kCircle};  // circle or box
  Vec2 centre;               // centre of the footprint
  double yaw_rad{0.0};       // box: rotation of its own x axis
  double half_x_m{0.0};      // box: half extent along its own x
  double half_y_m{0.0};      // box: half extent along its own y
  double radius_m{0.0};      // circle: radius

  // A circle of `radius_m` around `centre`.
  static Footprint circle(Vec2 centre, double radius_m);
  // A box of full size `size_x_m` x `size_y_m` centred on `pose`, rotated by its yaw.
  static Footprint box(const Pose2& pose, double size_x_m, double size_y_m);
  // Radius of the smallest circle around `centre` that holds the footprint.
  double bounding_radius_m() const;
};

// The footprint of an obstacle at its pose.
Footprint footprint_of(const Obstacle& obstacle);

// Signed separation: the shortest distance between the two shapes when they are apart, minus the
// penetration depth when they overlap (exact for circles, box/circle and the separating-axis box/box).
double separation_m(const Footprint& a, const Footprint& b);

// Whether the two shapes interpenetrate by more than kTouchTolerance_m.
bool overlaps(const Footprint& a, const Footprint& b);

// Whether the footprint lies inside the axis-aligned rectangle [lower, upper] (touching allowed).
bool inside_rectangle(const Footprint& footprint, Vec2 lower, Vec2 upper);

}  // namespace picket::scenario
