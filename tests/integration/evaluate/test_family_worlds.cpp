// the evaluation's scenario families (scenarios/families/<family>/<family>_s<seed>.yaml): each family
// has at least 5 seeds that load, differ from each other, keep every scripted path clear of the static
// bodies (an intruder or a moving obstacle never drives into a wall or a crate), and hold what the
// family promises (robot and intruder counts, loop speeds, light)
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "picket/scenario/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using picket::scenario::MotionKind;
using picket::scenario::Scenario;
using picket::scenario::Vec2;
using picket::sim::Pose2;
using picket::sim::World;

const fs::path kFamilyDir = fs::path(PICKET_SOURCE_DIR) / "scenarios" / "families";
constexpr double kStep_m = 0.05;  // path sampling step

std::map<std::string, std::vector<Scenario>> load_families() {
  std::map<std::string, std::vector<Scenario>> out;
  for (const auto& dir : fs::directory_iterator(kFamilyDir)) {
    if (!dir.is_directory()) continue;
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() == ".yaml") files.push_back(f.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) out[dir.path().filename().string()].push_back(picket::scenario::load_scenario(f));
  }
  return out;
}

// samples of a polyline, kStep_m apart
std::vector<Vec2> sample(const std::vector<Vec2>& points) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i];
    const Vec2 b = points[i + 1];
    const double length = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const int n = std::max(1, static_cast<int>(std::ceil(length / kStep_m)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      out.push_back({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)});
    }
  }
  return out;
}

std::vector<Vec2> polyline(Vec2 start, const std::vector<Vec2>& waypoints, bool loop) {
  std::vector<Vec2> points{start};
  points.insert(points.end(), waypoints.begin(), waypoints.end());
  if (loop && !waypoints.empty()) points.push_back(waypoints.front());
  return points;
}

// the static world: no intruders, no moving obstacles, no robots
Scenario static_part(const Scenario& scenario) {
  Scenario s = scenario;
  s.intruders.clear();
  s.robots.clear();
  s.obstacles.erase(std::remove_if(s.obstacles.begin(), s.obstacles.end(),
                                   [](const auto& o) { return !o.waypoints.empty(); }),
                    s.obstacles.end());
  s.clutter.count = 0;  // already placed into obstacles by the loader
  return s;
}

// points of `path` where a circle of `radius_m` would overlap a static body
int blocked_points(const World& world, const std::vector<Vec2>& path, double radius_m) {
  int blocked = 0;
  for (const Vec2& p : sample(path)) blocked += world.is_pose_free(Pose2{p.x_m, p.y_m, 0.0}, radius_m) ? 0 : 1;
  return blocked;
}

}  // namespace

TEST_CASE("every family has at least 5 seeds, and no two seeds are the same world", "[worlds][families]") {
  const auto families = load_families();
  const std::set<std::string> expected{"thesis", "bends", "open", "dim", "coloured", "crowd", "moving"};
  for (const auto& name : expected) {
    INFO(name);
    REQUIRE(families.count(name) == 1);
    const auto& seeds = families.at(name);
    CHECK(seeds.size() >= 5);
    std::set<std::string> starts;
    for (const Scenario& s : seeds) {
      std::string key;
      for (const auto& r : s.robots) key += std::to_string(r.start.x_m) + "," + std::to_string(r.start.y_m) + ";";
      for (const auto& o : s.obstacles) key += std::to_string(o.pose.x_m) + "," + std::to_string(o.pose.y_m) + ";";
      starts.insert(key);
    }
    CHECK(starts.size() == seeds.size());
  }
}

TEST_CASE("every scripted path in every family world stays clear of the static bodies", "[worlds][families]") {
  for (const auto& [family, seeds] : load_families()) {
    for (const Scenario& scenario : seeds) {
      INFO(scenario.name);
      const World world(static_part(scenario));
      for (const auto& intruder : scenario.intruders) {
        INFO(intruder.name);
        const double radius = 0.5 * std::hypot(intruder.length_m, intruder.width_m);
        const Vec2 start{intruder.start.x_m, intruder.start.y_m};
        std::vector<Vec2> path{start};
        if (intruder.motion.kind == MotionKind::kWaypoints) {
          path = polyline(start, intruder.motion.waypoints, intruder.motion.loop);
        } else if (intruder.motion.kind == MotionKind::kStraight) {
          // as far as it can drive in the run; the script itself stops short of the walls
          const double run = std::max(0.0, scenario.duration_s - intruder.motion.start_time_s) * intruder.motion.speed_m_s;
          const double heading = intruder.motion.heading_rad;
          const auto inner = world.inner_area();
          Vec2 end = start;
          for (double d = 0.0; d <= run; d += kStep_m) {
            const Vec2 p{start.x_m + d * std::cos(heading), start.y_m + d * std::sin(heading)};
            if (p.x_m - radius < inner.lower.x_m || p.x_m + radius > inner.upper.x_m || p.y_m - radius < inner.lower.y_m ||
                p.y_m + radius > inner.upper.y_m) {
              break;
            }
            end = p;
          }
          path.push_back(end);
        } else {
          CHECK(intruder.motion.kind == MotionKind::kStill);
        }
        CHECK(blocked_points(world, path, radius) == 0);
      }
      for (const auto& o : scenario.obstacles) {
        if (o.waypoints.empty()) continue;
        INFO(o.name);
        const double radius =
            o.shape == picket::scenario::Shape::kCylinder ? o.radius_m : 0.5 * std::hypot(o.size_x_m, o.size_y_m);
        CHECK(blocked_points(world, polyline({o.pose.x_m, o.pose.y_m}, o.waypoints, o.loop), radius) == 0);
      }
    }
  }
}

TEST_CASE("each family holds what it promises", "[worlds][families]") {
  const auto families = load_families();
  const Scenario thesis = picket::scenario::load_scenario(fs::path(PICKET_SOURCE_DIR) / "scenarios" / "thesis.yaml");
  for (const Scenario& s : families.at("thesis")) {
    INFO(s.name);
    CHECK(s.robots.size() == thesis.robots.size());
    CHECK(s.intruders.size() == 2);
    CHECK(s.lighting.ambient == thesis.lighting.ambient);
  }
  for (const Scenario& s : families.at("open")) {
    INFO(s.name);
    REQUIRE(s.intruders.size() == 3);
    std::map<std::string, int> colours;
    double fastest = 0.0;
    for (const auto& i : s.intruders) {
      CHECK(i.motion.kind == MotionKind::kWaypoints);
      CHECK(i.motion.loop);
      CHECK(i.motion.speed_m_s >= 0.08);
      CHECK(i.motion.speed_m_s <= 0.22);
      fastest = std::max(fastest, i.motion.speed_m_s);
      ++colours[std::to_string(i.color.r) + "," + std::to_string(i.color.g) + "," + std::to_string(i.color.b)];
    }
    CHECK(fastest == 0.22);
    CHECK(colours.size() == 2);  // two of the three share a colour
  }
  for (const Scenario& s : families.at("crowd")) {
    INFO(s.name);
    CHECK(s.robots.size() == 8);
  }
  for (const Scenario& s : families.at("moving")) {
    INFO(s.name);
    CHECK(std::count_if(s.obstacles.begin(), s.obstacles.end(), [](const auto& o) { return !o.waypoints.empty(); }) >=
          3);
  }
  const picket::scenario::Lighting default_light;
  for (const Scenario& s : families.at("dim")) {
    INFO(s.name);
    CHECK(s.lighting.ambient == Approx(0.25 * default_light.ambient));
    CHECK(s.lighting.directional_intensity == Approx(0.25 * default_light.directional_intensity));
  }
  for (const Scenario& s : families.at("coloured")) {
    INFO(s.name);
    const auto& c = s.lighting.directional_color;
    CHECK(std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) >= 50);
  }
}
