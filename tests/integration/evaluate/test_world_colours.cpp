// the thesis's RGB thresholds against the shipped worlds: in every world lit like thesis.yaml, each
// blue and green intruder passes its class on every face a camera can see, lit or shaded, at any
// yaw and from any side, and nothing else in the world passes either class. Rendered with the
// project's renderer (the sim's camera rig over the real World), segmented by the thesis segmenter.
#include <picket/sim/sensors.hpp>
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "picket/robot/colour_class.hpp"
#include "picket/robot/colour_segmenter.hpp"
#include "picket/scenario/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using picket::robot::ColourClass;
using picket::robot::ColourSegmenter;
using picket::robot::ColourSighting;
using picket::robot::ImageView;
using picket::scenario::Scenario;
using picket::sim::CameraRig;
using picket::sim::Pose2;
using picket::sim::World;

constexpr double kPi = std::numbers::pi;
const fs::path kScenarioDir = fs::path(PICKET_SOURCE_DIR) / "scenarios";
constexpr double kRobotRadius_m = 0.30;  // a camera pose must be a place a Pioneer can stand

// how densely one world is sampled: intruder yaws x camera bearings x camera ranges
struct Sampling {
  int yaw_steps{24};                               // intruder yaws, 360 / yaw_steps apart
  int bearing_steps{24};                           // camera positions around the intruder
  std::vector<double> ranges_m{0.9, 1.8, 3.0, 5.0, 8.0};  // camera distance to the intruder
};

// what was seen of one intruder over every view
struct IntruderTally {
  long pixels{0};            // intruder pixels rendered
  long missed{0};            // of those, pixels its class rejected
  long confused{0};          // of those, pixels the other class accepted
  int views_seen{0};         // views that showed it
  int key_min{256};          // lowest value of the class's key channel (b for blue, g for green)
  int key_max{-1};           // highest value of it
};

// the thesis class an intruder belongs to, by its name ("blue", "blue_b", "green_2", ...)
const ColourClass* class_of(const std::string& intruder, const std::vector<ColourClass>& classes) {
  for (const ColourClass& c : classes) {
    if (intruder.rfind(c.name, 0) == 0) return &c;
  }
  return nullptr;
}

bool same_light(const Scenario& a, const Scenario& b) {
  const auto& x = a.lighting;
  const auto& y = b.lighting;
  return x.ambient == y.ambient && x.directional_intensity == y.directional_intensity &&
         x.directional_color.r == y.directional_color.r && x.directional_color.g == y.directional_color.g &&
         x.directional_color.b == y.directional_color.b &&
         x.direction_azimuth_deg == y.direction_azimuth_deg &&
         x.direction_elevation_deg == y.direction_elevation_deg;
}

// the value a face of `albedo` shows on `channel` with no direct light on it (the renderer's rounding)
int shaded_value(const Scenario& scenario, int albedo) {
  return static_cast<int>(std::floor(albedo * scenario.lighting.ambient + 0.5));
}

// Renders every intruder of `scenario` that has a thesis class from rings of camera poses, at every
// sampled intruder yaw, and checks each pixel; returns the tallies by intruder name.
std::map<std::string, IntruderTally> sweep(const Scenario& scenario, const Sampling& sampling,
                                           long& false_positive_pixels, long& segmenter_mismatches) {
  const std::vector<ColourClass> classes = picket::robot::thesis_colour_classes();
  ColourSegmenter segmenter(classes);
  std::vector<ColourSighting> sightings;
  std::map<std::string, IntruderTally> tallies;
  picket::render::Frame frame;
  for (std::size_t target = 0; target < scenario.intruders.size(); ++target) {
    const std::string& name = scenario.intruders[target].name;
    const ColourClass* own = class_of(name, classes);
    if (own == nullptr) continue;
    IntruderTally& tally = tallies[name];
    const std::size_t key = own->name == "blue" ? 2 : 1;
    for (int y = 0; y < sampling.yaw_steps; ++y) {
      Scenario turned = scenario;
      Pose2& start = turned.intruders[target].start;
      start.yaw_rad += 2.0 * kPi * y / sampling.yaw_steps;
      World world(turned);
      CameraRig rig(world);
      rig.update_scene();
      // the class each object id must (or must not) pass: intruders with a thesis class only
      std::map<std::uint16_t, const ColourClass*> class_of_id;
      for (const auto& intruder : turned.intruders) {
        if (const ColourClass* c = class_of(intruder.name, classes)) class_of_id[rig.object_id_of(intruder.name)] = c;
      }
      const std::uint16_t target_id = rig.object_id_of(name);
      for (const double range : sampling.ranges_m) {
        for (int b = 0; b < sampling.bearing_steps; ++b) {
          const double bearing = 2.0 * kPi * b / sampling.bearing_steps;
          const Pose2 camera{start.x_m + range * std::cos(bearing), start.y_m + range * std::sin(bearing), 0.0};
          if (!world.is_pose_free(camera, kRobotRadius_m)) continue;
          picket::render::CameraPose pose;
          pose.x_m = camera.x_m;
          pose.y_m = camera.y_m;
          pose.z_m = scenario.camera.mount_height_m;
          pose.yaw_rad = bearing + kPi;  // looking at the intruder
          picket::render::render(rig.scene(), rig.model(), pose, frame);
          std::map<std::string, long> expected_by_class;
          int target_pixels = 0;
          for (std::size_t p = 0; p < frame.object_id.size(); ++p) {
            const std::uint8_t* rgb = frame.rgb.data() + 3 * p;
            const auto it = class_of_id.find(frame.object_id[p]);
            if (it == class_of_id.end()) {
              for (const ColourClass& c : classes) false_positive_pixels += c.matches(rgb, rgb) ? 1 : 0;
              continue;
            }
            if (it->second->matches(rgb, rgb)) ++expected_by_class[it->second->name];
            if (frame.object_id[p] != target_id) continue;
            ++target_pixels;
            ++tally.pixels;
            if (!own->matches(rgb, rgb)) ++tally.missed;
            for (const ColourClass& c : classes) {
              if (&c != own && c.name != own->name && c.matches(rgb, rgb)) ++tally.confused;
            }
            tally.key_min = std::min<int>(tally.key_min, rgb[key]);
            tally.key_max = std::max<int>(tally.key_max, rgb[key]);
          }
          if (target_pixels > 0) ++tally.views_seen;
          // the thesis segmenter counts exactly the pixels of each class's intruders
          const ImageView view{frame.width_px, frame.height_px, frame.rgb.data(), frame.depth_mm.data()};
          REQUIRE(segmenter.segment(view, sightings));
          for (const ColourSighting& s : sightings) {
            if (s.total_pixels() != expected_by_class[s.name]) ++segmenter_mismatches;
          }
        }
      }
    }
  }
  return tallies;
}

void check_world(const fs::path& file, const Sampling& sampling) {
  INFO(file.string());
  const Scenario scenario = picket::scenario::load_scenario(file);
  long false_positives = 0;
  long mismatches = 0;
  const auto tallies = sweep(scenario, sampling, false_positives, mismatches);
  CHECK(false_positives == 0);
  CHECK(mismatches == 0);
  REQUIRE_FALSE(tallies.empty());
  for (const auto& [name, t] : tallies) {
    INFO(name << ": " << t.views_seen << " views, " << t.pixels << " pixels, key channel " << t.key_min << ".."
              << t.key_max);
    CHECK(t.views_seen > 0);
    CHECK(t.missed == 0);
    CHECK(t.confused == 0);
    // shaded faces were among those seen: the darkest key value is the ambient-only face
    const auto& intruder = *std::find_if(scenario.intruders.begin(), scenario.intruders.end(),
                                         [&](const auto& i) { return i.name == name; });
    const int albedo = name.rfind("blue", 0) == 0 ? intruder.color.b : intruder.color.g;
    CHECK(t.key_min == shaded_value(scenario, albedo));
    CHECK(t.key_max > t.key_min);
  }
}

}  // namespace

TEST_CASE("thesis.yaml: the thesis thresholds see both intruders on every face, and nothing else",
          "[worlds][colour]") {
  check_world(kScenarioDir / "thesis.yaml", Sampling{});
}

TEST_CASE("three_intruders.yaml: blue and green pass on every face, the third intruder and the world do not",
          "[worlds][colour]") {
  check_world(kScenarioDir / "three_intruders.yaml", Sampling{});
}

TEST_CASE("every family world lit like the thesis passes the same check", "[worlds][colour]") {
  const Scenario thesis = picket::scenario::load_scenario(kScenarioDir / "thesis.yaml");
  const Sampling coarse{8, 12, {1.8, 4.0}};
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kScenarioDir / "families")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario scenario = picket::scenario::load_scenario(entry.path());
    if (!same_light(scenario, thesis)) continue;
    check_world(entry.path(), coarse);
    ++checked;
  }
  CHECK(checked >= 5);
}
