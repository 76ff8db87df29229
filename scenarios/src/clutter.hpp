// seeded clutter: obstacles placed at load time, the same seed giving the same world everywhere
#pragma once

#include <cstddef>
#include <vector>

#include "picket/scenario/footprint.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::scenario {

// how many candidate placements each requested obstacle may use before placement gives up
inline constexpr int kClutterTriesPerObstacle = 500;

struct ClutterResult {
  std::vector<Obstacle> obstacles;  // placed obstacles, named clutter_0, clutter_1, ...
  int tries{0};                     // candidates drawn
  bool complete{false};             // all settings.count were placed
};

// Places settings.count obstacles inside the region, each at least clearance_m from every
// footprint in `occupied` and from each other; stops after count * kClutterTriesPerObstacle tries.
ClutterResult place_clutter(const ClutterSettings& settings, const std::vector<Footprint>& occupied);

}  // namespace picket::scenario
