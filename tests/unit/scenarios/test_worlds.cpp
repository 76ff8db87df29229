// the shipped worlds: each loads, and each has the properties it is there for
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <string>

#include "scenario_test_util.hpp"

using picket::scenario::Intruder;
using picket::scenario::MotionKind;
using picket::scenario::Obstacle;
using picket::scenario::Scenario;
using picket::scenario::Shape;

namespace {

const std::filesystem::path kScenarioDir = std::filesystem::path(PICKET_SOURCE_DIR) / "scenarios";

// the thesis passage as SEED.md frames it: along +x from x = 3 to x = 13, centred on y = 8
constexpr double kPassageStart_x = 5.0;
constexpr double kPassageEnd_x = 15.0;
constexpr double kPassageCentre_y = 8.0;
// cross-sections every 5 cm, offset so that none falls exactly on an obstacle's face
constexpr double kSampleStep_m = 0.05;
// a robot driving the centre line needs its footprint plus some margin clear on both sides
constexpr double kCentreLineClearance_m = picket::scenario::kPioneerFootprintRadius_m + 0.25;
// thesis Tables 2 and 3: both intruders in view at 5-8.5 m
constexpr double kMinIntruderDistance_m = 5.0;
constexpr double kMaxIntruderDistance_m = 8.5;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Scenario load(const std::string& file) { return picket::scenario::load_scenario(kScenarioDir / file); }

struct Interval {
  double low{0.0};
  double high{0.0};
};

// where the vertical line at `x` crosses the obstacle's footprint, if it does
std::optional<Interval> cross_section(const Obstacle& o, double x) {
  if (o.shape == Shape::kCylinder) {
    const double dx = x - o.pose.x_m;
    if (std::abs(dx) >= o.radius_m) return std::nullopt;
    const double half = std::sqrt(o.radius_m * o.radius_m - dx * dx);
    return Interval{o.pose.y_m - half, o.pose.y_m + half};
  }
  const double c = std::cos(o.pose.yaw_rad);
  const double s = std::sin(o.pose.yaw_rad);
  const double hx = o.size_x_m / 2.0;
  const double hy = o.size_y_m / 2.0;
  const double local[4][2] = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
  double corner_x[4];
  double corner_y[4];
  for (int i = 0; i < 4; ++i) {
    corner_x[i] = o.pose.x_m + c * local[i][0] - s * local[i][1];
    corner_y[i] = o.pose.y_m + s * local[i][0] + c * local[i][1];
  }
  std::optional<Interval> out;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const double x0 = corner_x[i];
    const double x1 = corner_x[j];
    if ((x0 - x) * (x1 - x) > 0.0 || x0 == x1) continue;
    const double y = corner_y[i] + (x - x0) * (corner_y[j] - corner_y[i]) / (x1 - x0);
    if (!out) out = Interval{y, y};
    out->low = std::min(out->low, y);
    out->high = std::max(out->high, y);
  }
  return out;
}

bool contains(const Obstacle& o, double x, double y) {
  const auto section = cross_section(o, x);
  return section && y > section->low && y < section->high;
}

// blue or green dominating would make an obstacle look like an intruder
bool looks_like_an_intruder(const picket::scenario::Color& color) {
  constexpr int kDominance = 40;
  const int r = color.r;
  const int g = color.g;
  const int b = color.b;
  return (b > r + kDominance && b > g + kDominance) || (g > r + kDominance && g > b + kDominance);
}

const Intruder& intruder_named(const Scenario& scenario, const std::string& name) {
  const auto found = std::find_if(scenario.intruders.begin(), scenario.intruders.end(),
                                  [&](const Intruder& i) { return i.name == name; });
  REQUIRE(found != scenario.intruders.end());
  return *found;
}

// an intruder 5-8.5 m from the passage exit, inside the view of a robot leaving it heading +x,
// with nothing standing on the line of sight
void check_in_view_from_exit(const Scenario& scenario, const Intruder& intruder) {
  INFO(intruder.name);
  const double dx = intruder.start.x_m - kPassageEnd_x;
  const double dy = intruder.start.y_m - kPassageCentre_y;
  const double distance = std::hypot(dx, dy);
  CHECK(distance >= kMinIntruderDistance_m);
  CHECK(distance <= kMaxIntruderDistance_m);
  CHECK(std::abs(std::atan2(dy, dx)) * kRadToDeg < scenario.camera.hfov_deg / 2.0);
  constexpr int kSightSamples = 200;
  for (int i = 1; i < kSightSamples; ++i) {
    const double t = static_cast<double>(i) / kSightSamples;
    for (const Obstacle& o : scenario.obstacles) {
      CHECK_FALSE(contains(o, kPassageEnd_x + t * dx, kPassageCentre_y + t * dy));
    }
  }
}

// the passage's gap, sampled across its length
struct PassageProfile {
  double min_gap_m{1e9};
  double max_gap_m{0.0};
  double x_of_min_gap{0.0};
  double x_of_max_gap{0.0};
  double min_mid_y{1e9};
  double max_mid_y{0.0};
  double min_centre_clearance_m{1e9};
};

PassageProfile sample_passage(const Scenario& scenario) {
  PassageProfile profile;
  for (double x = kPassageStart_x + kSampleStep_m / 2.0; x < kPassageEnd_x; x += kSampleStep_m) {
    double north = 1e9;
    double south = -1e9;
    for (const Obstacle& o : scenario.obstacles) {
      const auto section = cross_section(o, x);
      if (!section) continue;
      INFO(o.name << " at x = " << x);
      // nothing may stand on the centre line
      REQUIRE((section->low > kPassageCentre_y || section->high < kPassageCentre_y));
      if (section->low > kPassageCentre_y) north = std::min(north, section->low);
      if (section->high < kPassageCentre_y) south = std::max(south, section->high);
    }
    INFO("x = " << x);
    // both sides of the passage are lined with obstacles all along it
    REQUIRE(north < 1e9);
    REQUIRE(south > -1e9);
    const double gap = north - south;
    const double mid = (north + south) / 2.0;
    if (gap < profile.min_gap_m) {
      profile.min_gap_m = gap;
      profile.x_of_min_gap = x;
    }
    if (gap > profile.max_gap_m) {
      profile.max_gap_m = gap;
      profile.x_of_max_gap = x;
    }
    profile.min_mid_y = std::min(profile.min_mid_y, mid);
    profile.max_mid_y = std::max(profile.max_mid_y, mid);
    profile.min_centre_clearance_m =
        std::min({profile.min_centre_clearance_m, north - kPassageCentre_y, kPassageCentre_y - south});
  }
  return profile;
}

void check_thesis_passage_and_fleet(const Scenario& scenario) {
  const PassageProfile profile = sample_passage(scenario);
  INFO("gaps " << profile.min_gap_m << " at x " << profile.x_of_min_gap << " .. " << profile.max_gap_m << " at x "
               << profile.x_of_max_gap << ", midpoints " << profile.min_mid_y << " .. " << profile.max_mid_y);
  CHECK(profile.min_gap_m == Approx(1.2).margin(0.05));
  CHECK(profile.max_gap_m == Approx(5.5).margin(0.05));
  CHECK(profile.min_gap_m > 2.0 * picket::scenario::kPioneerFootprintRadius_m + 0.5);
  CHECK(std::abs(profile.x_of_max_gap - profile.x_of_min_gap) > 1.0);
  CHECK(profile.max_mid_y - profile.min_mid_y > 0.8);
  CHECK(profile.min_centre_clearance_m >= kCentreLineClearance_m);

  REQUIRE(scenario.robots.size() == 4);
  std::set<std::uint32_t> ids;
  for (const auto& robot : scenario.robots) {
    INFO("robot " << robot.id);
    ids.insert(robot.id);
    CHECK(robot.start.x_m + picket::scenario::kPioneerFootprintRadius_m < kPassageStart_x);
    CHECK(robot.start.x_m > kPassageStart_x - 5.0);
    CHECK(std::abs(robot.start.y_m - kPassageCentre_y) < 1.0);
    CHECK(std::abs(robot.start.yaw_rad) * kRadToDeg < 10.0);
  }
  CHECK(ids == std::set<std::uint32_t>{1, 2, 3, 4});
  CHECK(scenario.spawn_points.size() >= 4);
  for (const auto& spawn : scenario.spawn_points) CHECK(spawn.x_m < kPassageStart_x);

  CHECK(scenario.obstacles.size() >= 20);
  CHECK(scenario.obstacles.size() <= 30);
  int cylinders = 0;
  for (const Obstacle& o : scenario.obstacles) {
    INFO(o.name);
    CHECK_FALSE(looks_like_an_intruder(o.color));
    CHECK(o.name.rfind("obstacle_", 0) != 0);  // named for what it is
    cylinders += o.shape == Shape::kCylinder ? 1 : 0;
  }
  CHECK(cylinders >= 3);
  CHECK(scenario.obstacles.size() - static_cast<std::size_t>(cylinders) >= 10);
}

void check_thesis_intruder(const Scenario& scenario, const std::string& name, int r, int g, int b) {
  const Intruder& intruder = intruder_named(scenario, name);
  CHECK(intruder.color.r == r);
  CHECK(intruder.color.g == g);
  CHECK(intruder.color.b == b);
  check_in_view_from_exit(scenario, intruder);
}

void check_straight_thesis_motion(const Intruder& intruder) {
  INFO(intruder.name);
  CHECK(intruder.motion.kind == MotionKind::kStraight);
  CHECK(intruder.motion.speed_m_s == 0.11);
  CHECK(intruder.motion.start_time_s == 45.0);
}

}  // namespace

TEST_CASE("every shipped world loads and says what it is for", "[scenario][worlds]") {
  const std::set<std::string> expected{"thesis.yaml", "corridor.yaml", "open_field.yaml", "cluttered.yaml",
                                       "three_intruders.yaml"};
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().filename().string();
    INFO(file);
    found.insert(file);
    Scenario loaded;
    REQUIRE_NOTHROW(loaded = picket::scenario::load_scenario(entry.path()));
    CHECK(loaded.name == entry.path().stem().string());
    CHECK_FALSE(loaded.description.empty());
    std::ifstream in(entry.path());
    std::string first_line;
    std::getline(in, first_line);
    CHECK(first_line.rfind("# " + file + ":", 0) == 0);
  }
  for (const auto& file : expected) CHECK(found.count(file) == 1);
}

TEST_CASE("thesis.yaml rebuilds the thesis world", "[scenario][worlds]") {
  const Scenario thesis = load("thesis.yaml");
  CHECK(thesis.duration_s == 90.0);
  CHECK(thesis.arena.size_x_m == 32.0);
  CHECK(thesis.arena.size_y_m == 16.0);
  check_thesis_passage_and_fleet(thesis);
  REQUIRE(thesis.intruders.size() == 2);
  check_thesis_intruder(thesis, "blue", 20, 40, 230);
  check_thesis_intruder(thesis, "green", 20, 210, 40);
  for (const Intruder& intruder : thesis.intruders) check_straight_thesis_motion(intruder);
}

TEST_CASE("three_intruders.yaml is the thesis world with a third, waypoint intruder", "[scenario][worlds]") {
  const Scenario thesis = load("thesis.yaml");
  const Scenario three = load("three_intruders.yaml");
  check_thesis_passage_and_fleet(three);
  REQUIRE(three.obstacles.size() == thesis.obstacles.size());
  for (std::size_t i = 0; i < three.obstacles.size(); ++i) {
    CHECK(three.obstacles[i].pose.x_m == thesis.obstacles[i].pose.x_m);
    CHECK(three.obstacles[i].pose.y_m == thesis.obstacles[i].pose.y_m);
  }
  REQUIRE(three.intruders.size() == 3);
  check_thesis_intruder(three, "blue", 20, 40, 230);
  check_thesis_intruder(three, "green", 20, 210, 40);
  check_thesis_intruder(three, "yellow", 230, 200, 20);
  check_straight_thesis_motion(intruder_named(three, "blue"));
  check_straight_thesis_motion(intruder_named(three, "green"));
  const Intruder& yellow = intruder_named(three, "yellow");
  CHECK(yellow.motion.kind == MotionKind::kWaypoints);
  CHECK(yellow.motion.waypoints.size() >= 3);
  // red is the robots' paint: no obstacle has red dominating either
  for (const Obstacle& o : three.obstacles) {
    INFO(o.name);
    CHECK_FALSE((o.color.r > o.color.g + 60 && o.color.r > o.color.b + 60));
  }
}

TEST_CASE("corridor.yaml is one 2 m corridor with one robot started off-centre", "[scenario][worlds]") {
  const Scenario corridor = load("corridor.yaml");
  REQUIRE(corridor.robots.size() == 1);
  CHECK(corridor.robots[0].id == 1);
  CHECK(corridor.intruders.empty());
  REQUIRE(corridor.obstacles.size() == 2);
  const auto& start = corridor.robots[0].start;
  double north = 1e9;
  double south = -1e9;
  for (const Obstacle& wall : corridor.obstacles) {
    REQUIRE(wall.shape == Shape::kBox);
    CHECK(wall.pose.yaw_rad == 0.0);
    CHECK(wall.size_x_m == Approx(12.0).margin(1.0));
    CHECK(start.x_m > wall.pose.x_m - wall.size_x_m / 2.0);
    CHECK(start.x_m < wall.pose.x_m - wall.size_x_m / 2.0 + 1.0);  // at its start
    if (wall.pose.y_m > start.y_m) north = std::min(north, wall.pose.y_m - wall.size_y_m / 2.0);
    if (wall.pose.y_m < start.y_m) south = std::max(south, wall.pose.y_m + wall.size_y_m / 2.0);
  }
  CHECK(north - south == Approx(2.0).margin(0.2));
  CHECK(std::abs(start.y_m - (north + south) / 2.0) == Approx(0.25).margin(0.05));
  CHECK(start.yaw_rad == 0.0);
}

TEST_CASE("open_field.yaml is one robot and a still blue intruder in view", "[scenario][worlds]") {
  const Scenario field = load("open_field.yaml");
  CHECK(field.obstacles.empty());
  REQUIRE(field.robots.size() == 1);
  REQUIRE(field.intruders.size() == 1);
  const Intruder& blue = field.intruders[0];
  CHECK(blue.name == "blue");
  CHECK(blue.color.b > 200);
  CHECK(blue.motion.kind == MotionKind::kStill);
  const auto& robot = field.robots[0].start;
  const double dx = blue.start.x_m - robot.x_m;
  const double dy = blue.start.y_m - robot.y_m;
  CHECK(std::hypot(dx, dy) == Approx(6.0).margin(0.5));
  CHECK(std::abs(std::atan2(dy, dx) - robot.yaw_rad) * kRadToDeg < field.camera.hfov_deg / 2.0);
}

TEST_CASE("cluttered.yaml places 25 seeded obstacles around 4 robots and 2 intruders", "[scenario][worlds]") {
  const Scenario cluttered = load("cluttered.yaml");
  CHECK(cluttered.arena.size_x_m == 20.0);
  CHECK(cluttered.arena.size_y_m == 20.0);
  CHECK(cluttered.clutter.count == 25);
  CHECK(cluttered.clutter.seed == 42);
  REQUIRE(cluttered.obstacles.size() == 25);
  for (const Obstacle& o : cluttered.obstacles) CHECK(o.name.rfind("clutter_", 0) == 0);
  CHECK(cluttered.robots.size() == 4);
  REQUIRE(cluttered.intruders.size() == 2);
  const auto wanderers = std::count_if(cluttered.intruders.begin(), cluttered.intruders.end(),
                                       [](const Intruder& i) { return i.motion.kind == MotionKind::kWander; });
  CHECK(wanderers == 1);
  // and it is the same world every time it is loaded
  const Scenario again = load("cluttered.yaml");
  for (std::size_t i = 0; i < cluttered.obstacles.size(); ++i) {
    CHECK(again.obstacles[i].pose.x_m == cluttered.obstacles[i].pose.x_m);
    CHECK(again.obstacles[i].pose.y_m == cluttered.obstacles[i].pose.y_m);
  }
}
