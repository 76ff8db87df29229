// seeded clutter placement by rejection sampling, near bodies looked up in a footprint grid
#include "clutter.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "picket/scenario/random.hpp"

namespace picket::scenario {
namespace {

// clutter must never look like an intruder: greys, browns, dull reds and whites only
constexpr std::array<Color, 7> kClutterColors{{
    {128, 128, 128},  // grey
    {190, 190, 185},  // light grey
    {70, 70, 70},     // dark grey
    {120, 80, 45},    // brown
    {185, 155, 115},  // tan
    {150, 65, 50},    // brick
    {235, 235, 230},  // white
}};

// a box's yaw is symmetric every half turn
constexpr double kBoxYawRange_rad = std::numbers::pi;

// whether `candidate` keeps `clearance_m` from every footprint the grid holds
bool far_enough(const Footprint& candidate, const FootprintGrid& grid, const std::vector<Footprint>& footprints,
                double clearance_m) {
  for (const std::size_t index : grid.near(candidate, clearance_m)) {
    if (separation_m(candidate, footprints[index]) < clearance_m) return false;
  }
  return true;
}

}  // namespace

ClutterResult place_clutter(const ClutterSettings& settings, const std::vector<Footprint>& occupied) {
  ClutterResult result;
  SplitMix64 random(settings.seed);
  // the occupied footprints and those placed so far, in one grid sized for the clutter
  std::vector<Footprint> footprints = occupied;
  footprints.reserve(occupied.size() + static_cast<std::size_t>(settings.count));
  const double typical_radius_m = 0.5 * std::hypot(settings.max_size_m, settings.max_size_m);
  FootprintGrid grid(2.0 * typical_radius_m + settings.clearance_m);
  for (std::size_t i = 0; i < footprints.size(); ++i) grid.insert(i, footprints[i]);
  const int max_tries = settings.count * kClutterTriesPerObstacle;
  while (static_cast<int>(result.obstacles.size()) < settings.count && result.tries < max_tries) {
    ++result.tries;
    // every draw is its own statement: argument evaluation order is unspecified in C++
    Obstacle candidate;
    const bool is_box = (random.next() & 1U) == 0U;
    candidate.shape = is_box ? Shape::kBox : Shape::kCylinder;
    candidate.pose.x_m = random.uniform(settings.region_min.x_m, settings.region_max.x_m);
    candidate.pose.y_m = random.uniform(settings.region_min.y_m, settings.region_max.y_m);
    if (is_box) {
      candidate.pose.yaw_rad = random.uniform(0.0, kBoxYawRange_rad);
      candidate.size_x_m = random.uniform(settings.min_size_m, settings.max_size_m);
      candidate.size_y_m = random.uniform(settings.min_size_m, settings.max_size_m);
    } else {
      candidate.radius_m = random.uniform(settings.min_size_m, settings.max_size_m) / 2.0;
    }
    candidate.color = kClutterColors[random.below(kClutterColors.size())];
    candidate.height_m = settings.height_m;

    const Footprint footprint = footprint_of(candidate);
    if (!inside_rectangle(footprint, settings.region_min, settings.region_max)) continue;
    if (!far_enough(footprint, grid, footprints, settings.clearance_m)) continue;

    candidate.name = "clutter_" + std::to_string(result.obstacles.size());
    grid.insert(footprints.size(), footprint);
    footprints.push_back(footprint);
    result.obstacles.push_back(std::move(candidate));
  }
  result.complete = static_cast<int>(result.obstacles.size()) == settings.count;
  return result;
}

}  // namespace picket::scenario
