// PolicyConfig: the thesis's defaults, YAML overrides, and errors that name the file, line and key
#include "picket/robot/policy_config.hpp"
#include "picket/robot/picket_policy.hpp"

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

namespace picket::robot {
namespace {

PolicyConfig from_yaml(const std::string& text) {
  PolicyConfig config;
  apply_policy_yaml(YAML::Load(text), config, "test.yaml");
  return config;
}

TEST_CASE("defaults are the thesis's constants", "[policy][config]") {
  const PolicyConfig c;
  CHECK(c.drive.max_wheel_speed_rad_s == 5.24);
  CHECK(c.drive.cruise_rad_s() == Approx(2.62));
  CHECK(c.drive.turn_delta_rad_s == 0.5);
  CHECK(c.navigation.balance_band_m == 0.015);
  CHECK(c.navigation.obstacle_trigger_m == 3.2);
  CHECK(c.navigation.no_obstacle_raw == 700.0);
  CHECK(c.following.min_pixels == 10.0);
  CHECK(c.following.max_pixels == 3000.0);
  CHECK(c.following.reference_image_pixels == 32768.0);
  REQUIRE(c.perception.colour_classes.size() == 2);
  CHECK(c.perception.colour_classes[0].name == "blue");
  CHECK(c.perception.colour_classes[0].method == ColourMethod::kThesisRgb);
  CHECK(c.perception.colour_classes[1].name == "green");
  CHECK_FALSE(c.perception.produce_masks);
  CHECK_NOTHROW(validate(c));
}

TEST_CASE("YAML overrides only the keys it names", "[policy][config]") {
  const PolicyConfig c = from_yaml(R"(
navigation:
  balance_band_m: 0.02
following:
  max_pixels: 2500
perception:
  produce_masks: true
)");
  CHECK(c.navigation.balance_band_m == 0.02);
  CHECK(c.navigation.obstacle_trigger_m == 3.2);
  CHECK(c.following.max_pixels == 2500.0);
  CHECK(c.following.min_pixels == 10.0);
  CHECK(c.perception.produce_masks);
  CHECK(c.perception.colour_classes.size() == 2);
  CHECK(c.drive.max_wheel_speed_rad_s == 5.24);
}

TEST_CASE("an empty document changes nothing", "[policy][config]") {
  CHECK(from_yaml("").navigation.balance_band_m == 0.015);
}

TEST_CASE("colour classes: presets by name, per-channel overrides, custom colours",
          "[policy][config]") {
  const PolicyConfig c = from_yaml(R"(
perception:
  colour_classes:
    - name: blue
      method: hsv
    - name: red
      method: hsv
      hsv: {s: [120, 255]}
    - name: yellow
      rgb: {r: [150, 256], g: [150, 256], b: [-1, 90]}
    - name: green
      rgb: {g: [150, 256]}
)");
  const auto& classes = c.perception.colour_classes;
  REQUIRE(classes.size() == 4);
  CHECK(classes[0].method == ColourMethod::kHsv);
  CHECK(classes[0].hsv.h_min == hsv_preset("blue")->h_min);
  CHECK(classes[1].hsv.s_min == 120);
  CHECK(classes[1].hsv.h_min == hsv_preset("red")->h_min);
  CHECK(classes[2].method == ColourMethod::kThesisRgb);
  CHECK(classes[2].rgb.contains(200, 200, 50));
  CHECK_FALSE(classes[2].rgb.contains(200, 200, 90));
  CHECK(classes[3].rgb.g.above == 150);
  CHECK(classes[3].rgb.r.below == 116);  // the thesis's preset for the other channels
}

TEST_CASE("an unknown key is an error naming the file, line and key", "[policy][config]") {
  CHECK_THROWS_WITH(from_yaml("navigation:\n  balance_band_m: 0.02\n  bogus: 1\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("navigation.bogus") &&
                        Catch::Contains("unknown key") && Catch::Contains("balance_band_m"));
  CHECK_THROWS_WITH(from_yaml("speed: 3\n"),
                    Catch::Contains("test.yaml:1:") && Catch::Contains("speed") &&
                        Catch::Contains("drive, navigation, following, perception, picket"));
  CHECK_THROWS_WITH(from_yaml("perception:\n  colour_classes:\n    - name: blue\n      colour: 3\n"),
                    Catch::Contains("perception.colour_classes[0].colour"));
}

TEST_CASE("a wrong type is an error naming the key", "[policy][config]") {
  CHECK_THROWS_WITH(from_yaml("drive:\n  cruise_fraction: fast\n"),
                    Catch::Contains("test.yaml:2:") && Catch::Contains("drive.cruise_fraction") &&
                        Catch::Contains("a number"));
  CHECK_THROWS_WITH(from_yaml("perception:\n  produce_masks: 3\n"),
                    Catch::Contains("perception.produce_masks"));
  CHECK_THROWS_WITH(from_yaml("perception:\n  colour_classes:\n    - name: red\n      method: lab\n"),
                    Catch::Contains("unknown method 'lab'"));
  CHECK_THROWS_WITH(from_yaml("navigation: 3\n"), Catch::Contains("must be a map"));
}

TEST_CASE("an out-of-range value is an error naming the line and key", "[policy][config]") {
  CHECK_THROWS_WITH(from_yaml("navigation:\n  obstacle_trigger_m: 3.2\n  balance_band_m: -0.1\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("navigation.balance_band_m") &&
                        Catch::Contains("-0.1"));
  CHECK_THROWS_WITH(from_yaml("following:\n  min_pixels: 4000\n"),
                    Catch::Contains("following.max_pixels"));
  CHECK_THROWS_WITH(
      from_yaml("perception:\n  colour_classes:\n    - name: blue\n      rgb: {b: [200, 100]}\n"),
      Catch::Contains("test.yaml:4:") && Catch::Contains("colour_classes[0].rgb.b"));
  CHECK_THROWS_WITH(from_yaml("perception:\n  colour_classes:\n    - name: blue\n    - name: blue\n"),
                    Catch::Contains("unique"));
  CHECK_THROWS_WITH(from_yaml("perception:\n  colour_classes:\n    - name: purple\n"),
                    Catch::Contains("no thesis_rgb preset"));
}

TEST_CASE("the scenario loader's rules: quoted numbers, yes/no, duplicates, tags, documents",
          "[policy][config]") {
  CHECK_THROWS_WITH(from_yaml("drive:\n  cruise_fraction: \"0.7\"\n"),
                    Catch::Contains("test.yaml:2:") && Catch::Contains("drive.cruise_fraction") &&
                        Catch::Contains("the quoted string"));
  CHECK_THROWS_WITH(from_yaml("perception:\n  produce_masks: yes\n"),
                    Catch::Contains("test.yaml:2:") && Catch::Contains("true or false"));
  CHECK_THROWS_WITH(from_yaml("drive:\n  cruise_fraction: 0.7\n  cruise_fraction: 0.3\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("duplicate key") &&
                        Catch::Contains("line 2"));
  CHECK_THROWS_WITH(from_yaml("drive: {}\ndrive: {}\n"), Catch::Contains("duplicate key"));
  CHECK_THROWS_WITH(from_yaml("drive:\n  cruise_fraction: !!str 5\n"),
                    Catch::Contains("test.yaml:2:") && Catch::Contains("YAML tag"));
  CHECK_THROWS_WITH(parse_policy_config("drive: {cruise_fraction: 0.7}\n---\ndrive: {cruise_fraction: 0.2}\n",
                                        "two.yaml"),
                    Catch::Contains("two.yaml:3:") && Catch::Contains("second YAML document"));
  CHECK(parse_policy_config("drive: {cruise_fraction: 0.7}\n", "one.yaml").drive.cruise_fraction == 0.7);
  CHECK_THROWS_WITH(from_yaml("navigation:\n  sonar_max_range_m: .nan\n"),
                    Catch::Contains("navigation.sonar_max_range_m") && Catch::Contains("> 0"));
}

TEST_CASE("a failed override leaves the config untouched", "[policy][config]") {
  PolicyConfig config;
  CHECK_THROWS(apply_policy_yaml(YAML::Load("drive: {cruise_fraction: 0.7}\nnavigation: {x: 1}"),
                                 config, "t.yaml"));
  CHECK(config.drive.cruise_fraction == 0.5);
}

TEST_CASE("load_policy_config reads a file and names it in errors", "[policy][config]") {
  const std::string path = "/tmp/picket_policy_config_test_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << "drive:\n  max_wheel_speed_rad_s: 6.0\n";
  }
  CHECK(load_policy_config(path).drive.max_wheel_speed_rad_s == 6.0);
  {
    std::ofstream out(path);
    out << "drive:\n  max_wheel_speed_rad_s: [1\n";
  }
  CHECK_THROWS_WITH(load_policy_config(path), Catch::Contains(path));
  std::remove(path.c_str());
  CHECK_THROWS_WITH(load_policy_config(path),
                    Catch::Contains(path) && Catch::Contains("cannot open"));
}

TEST_CASE("validate names the key of a bad programmatic config", "[policy][config]") {
  PolicyConfig c;
  c.drive.cruise_fraction = 1.5;
  try {
    validate(c);
    FAIL("no exception");
  } catch (const PolicyConfigError& e) {
    CHECK(e.key() == "drive.cruise_fraction");
  }
  c = PolicyConfig{};
  c.perception.colour_classes.clear();
  CHECK_THROWS_AS(validate(c), PolicyConfigError);
  c = PolicyConfig{};
  c.perception.colour_classes[0].hsv.s_min = 300;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("colour_classes[0].hsv.s"));
}

}  // namespace
TEST_CASE("picket: the policy's parameters come from the config's picket section", "[policy][config]") {
  const PolicyConfig c = from_yaml(R"(
picket:
  claim_expiry_s: 0.5
  pursuit:
    standoff_m: 2.0
  assignment:
    max_followers: 3
  watch:
    distance_m: 3.0
  far_blob:
    memory_s: 4.0
  movers:
    clearance_m: 0.9
)");
  CHECK(c.picket.movers.clearance_m == 0.9);
  CHECK(c.picket.movers.hold_s == MoverConfig{}.hold_s);
  CHECK(c.picket.far_blob.memory_s == 4.0);
  CHECK(c.picket.far_blob.bearing_tolerance_rad == FarBlobConfig{}.bearing_tolerance_rad);
  CHECK(c.picket.claim_expiry_s == 0.5);
  CHECK(c.picket.pursuit.standoff_m == 2.0);
  CHECK(c.picket.pursuit.hold_band_m == PursuitParams{}.hold_band_m);  // unnamed keys keep their defaults
  CHECK(c.picket.assignment.max_followers == 3);
  CHECK(c.picket.watch.distance_m == 3.0);
  // make_policy hands them to picket and braitenberg
  for (const char* name : {"picket", "braitenberg"}) {
    const auto policy = make_policy(name, c);
    const auto* picket = dynamic_cast<const PicketPolicy*>(policy.get());
    REQUIRE(picket != nullptr);
    CHECK(picket->params().pursuit.standoff_m == 2.0);
    CHECK(picket->params().claim_expiry_s == 0.5);
  }
  CHECK_NOTHROW(validate(PolicyConfig{}));
}

TEST_CASE("picket: a bad, unknown or inconsistent picket key names the file, line and key", "[policy][config]") {
  // out of range
  CHECK_THROWS_WITH(from_yaml("picket:\n  pursuit:\n    standoff_m: 1.5\n  watch:\n    half_view_rad: 2\n"),
                    Catch::Contains("test.yaml:5:") && Catch::Contains("picket.watch.half_view_rad") &&
                        Catch::Contains("(0, 1.5)"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  far_blob:\n    bearing_tolerance_rad: -0.1\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.far_blob.bearing_tolerance_rad"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  movers:\n    min_closing_m_s: 0\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.movers.min_closing_m_s"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  movers:\n    min_span_s: 0.7\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.movers.min_span_s"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  claim_expiry_s: 0\n"),
                    Catch::Contains("test.yaml:2:") && Catch::Contains("picket.claim_expiry_s"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  assignment:\n    max_followers: 1.5\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.assignment.max_followers"));
  // unknown, with a suggestion; an unknown section
  CHECK_THROWS_WITH(from_yaml("picket:\n  pursuit:\n    standof_m: 2\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.pursuit.standof_m") &&
                        Catch::Contains("standoff_m"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  body:\n    front_m: 0.3\n"),
                    Catch::Contains("test.yaml:2:") && Catch::Contains("picket.body"));
  // a wrong type
  CHECK_THROWS_WITH(from_yaml("picket:\n  board:\n    memory_s: \"20\"\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.board.memory_s"));
  // a rule between two keys, at the line of the one named
  CHECK_THROWS_WITH(from_yaml("picket:\n  watch:\n    arrive_m: 1.5\n    leave_m: 1.0\n"),
                    Catch::Contains("test.yaml:4:") && Catch::Contains("picket.watch.leave_m") &&
                        Catch::Contains("arrive_m"));
  CHECK_THROWS_WITH(from_yaml("picket:\n  pursuit:\n    hold_band_m: 2.0\n"),
                    Catch::Contains("test.yaml:3:") && Catch::Contains("picket.pursuit.hold_band_m"));
  // a config refused leaves it unchanged
  PolicyConfig c;
  CHECK_THROWS(apply_policy_yaml(YAML::Load("picket:\n  claim_expiry_s: 0.9\n  pursuit: {standoff_m: -1}\n"), c,
                                 "test.yaml"));
  CHECK(c.picket.claim_expiry_s == PicketParams{}.claim_expiry_s);
  // params built in code are checked too
  PicketParams bad;
  bad.watch.max_distance_m = 1.0;
  CHECK_THROWS_AS(PicketPolicy(PolicyConfig{}, bad), PolicyConfigError);
}

}  // namespace picket::robot
