// the one floor geometry of picket: every body stands on the floor as a vertical prism, so its
// footprint (a circle or an oriented box) answers overlap, distance and ray questions exactly in the
// floor plane. Used by the loader (overlaps, containment), the world (spawn poses, walls), the
// camera rig (through the world's body states) and the monitor (clearance, passage centring).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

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

// an axis-aligned rectangle of floor
struct Rect {
  Vec2 lower;  // south-west corner
  Vec2 upper;  // north-east corner
};

// one boundary wall: its body name and its footprint (axis-aligned box)
struct Wall {
  std::string_view name;  // wall_south, wall_north, wall_west, wall_east
  Footprint footprint;    // a box inside the arena rectangle
};

// The footprint of an obstacle at its pose.
Footprint footprint_of(const Obstacle& obstacle);

// The four boundary walls, inside the arena rectangle: south and north span the whole width,
// west and east fit between them (size_y - 2 thickness long), so no two walls overlap.
std::array<Wall, 4> arena_walls(const Arena& arena);

// The floor inside the boundary walls.
Rect inner_area(const Arena& arena);

// Whether `point` lies in the closed rectangle (exact: no tolerance).
bool contains(const Rect& rect, Vec2 point);

// Wraps an angle to [-pi, pi).
double wrap_angle(double angle_rad);

// Signed separation: the shortest distance between the two shapes when they are apart, minus the
// penetration depth when they overlap (exact for circles, box/circle and the separating-axis box/box).
double separation_m(const Footprint& a, const Footprint& b);

// Whether the two shapes interpenetrate by more than kTouchTolerance_m.
bool overlaps(const Footprint& a, const Footprint& b);

// Distance from `point` to the footprint's outline; 0 when the point is inside it.
double distance_to(const Footprint& footprint, Vec2 point);

// Distance along the ray from `origin` in direction `heading_rad` to the footprint's outline, if
// it is met within `max_range_m`; 0 when the origin is inside it.
std::optional<double> ray_distance(const Footprint& footprint, Vec2 origin, double heading_rad, double max_range_m);

// Whether the footprint lies inside the axis-aligned rectangle [lower, upper] (touching allowed).
bool inside_rectangle(const Footprint& footprint, Vec2 lower, Vec2 upper);

// a uniform hash grid over footprints' bounding boxes: near() lists the footprints whose boxes
// come within a margin of a query, so overlap checks over n bodies cost O(n) instead of O(n^2).
// A footprint that would cover more than kMaxCellsPerFootprint cells is kept in a short list that
// every query returns instead.
class FootprintGrid {
 public:
  static constexpr std::size_t kMaxCellsPerFootprint = 64;

  // `cell_m` > 0: the cell edge; about twice a typical footprint's bounding radius works best.
  explicit FootprintGrid(double cell_m);
  // A cell edge that suits `footprints` queried with `margin_m`: twice the median bounding radius
  // plus the margin (at least 0.1 m).
  static double cell_for(const std::vector<Footprint>& footprints, double margin_m);

  // Adds `footprint` under `index` (the caller's index into its own list).
  void insert(std::size_t index, const Footprint& footprint);
  // Indices of footprints whose bounding boxes come within `margin_m` of `footprint`'s, each once,
  // in increasing order.
  std::vector<std::size_t> near(const Footprint& footprint, double margin_m) const;

 private:
  struct CellRange {
    long long x0, y0, x1, y1;
  };
  CellRange cells_of(const Footprint& footprint, double margin_m) const;
  static long long key_of(long long x, long long y);

  double cell_m_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
  std::vector<std::size_t> oversized_;
};

}  // namespace picket::scenario
