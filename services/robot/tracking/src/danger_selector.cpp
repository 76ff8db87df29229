// nearest-intruder choice with hysteresis on equal distances
#include "picket/robot/danger_selector.hpp"

#include <limits>

namespace picket::robot {
namespace {

// how near a candidate ranks: measured distance first, then unmeasured by pixel count
struct Rank {
  double distance_m{std::numeric_limits<double>::infinity()};
  int pixels{0};
};

Rank rank_of(const ColourSighting& s) {
  return Rank{s.distance_m.value_or(std::numeric_limits<double>::infinity()), s.total_pixels()};
}

// true when `a` is strictly nearer than `b`
bool nearer(const Rank& a, const Rank& b) {
  if (a.distance_m != b.distance_m) {
    return a.distance_m < b.distance_m;
  }
  // both unmeasured (inf): the bigger blob is taken as the nearer one
  const double inf = std::numeric_limits<double>::infinity();
  return a.distance_m == inf && a.pixels > b.pixels;
}

}  // namespace

std::optional<std::string> DangerSelector::update(std::span<const ColourSighting> sightings) {
  const ColourSighting* nearest = nullptr;
  const ColourSighting* kept = nullptr;
  for (const ColourSighting& s : sightings) {
    if (!s.visible()) {
      continue;
    }
    if (current_ && s.name == *current_ && kept == nullptr) {
      kept = &s;
    }
    if (nearest == nullptr || nearer(rank_of(s), rank_of(*nearest))) {
      nearest = &s;
    }
  }
  if (nearest == nullptr) {
    current_.reset();
  } else if (kept == nullptr || nearer(rank_of(*nearest), rank_of(*kept))) {
    current_ = nearest->name;
  }
  return current_;
}

}  // namespace picket::robot
