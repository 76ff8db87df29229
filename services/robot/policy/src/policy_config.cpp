// PolicyConfig's key tables, range checks and YAML overrides, on the strict reader the scenario
// loader uses (picket/config/reader.hpp): the same rules for numbers, booleans, duplicates,
// documents and tags, and errors "file:line: key 'k': problem"
#include "picket/robot/policy_config.hpp"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "picket/config/reader.hpp"

namespace picket::robot {
namespace {

using config::above;
using config::above_up_to;
using config::any;
using config::at_least;
using config::Key;
using config::Map;
using config::Value;

// each plain key once: name, field, allowed values, meaning; the defaults are the structs' own
constexpr std::array<Key<DriveConfig>, 3> kDriveKeys{{
    {"max_wheel_speed_rad_s", &DriveConfig::max_wheel_speed_rad_s, above(0.0),
     "MAX_SPEED: wheel commands are clamped to +-this, rad/s"},
    {"cruise_fraction", &DriveConfig::cruise_fraction, above_up_to(0.0, 1.0),
     "cruise speed as a fraction of MAX_SPEED on both wheels"},
    {"turn_delta_rad_s", &DriveConfig::turn_delta_rad_s, at_least(0.0),
     "added to one wheel and taken from the other to turn, rad/s"},
}};

constexpr std::array<Key<NavigationConfig>, 5> kNavigationKeys{{
    {"sonar_max_value", &NavigationConfig::sonar_max_value, above(0.0), "raw sonar value at 0 m"},
    {"sonar_max_range_m", &NavigationConfig::sonar_max_range_m, above(0.0), "range at which the raw value is 0, m"},
    {"obstacle_trigger_m", &NavigationConfig::obstacle_trigger_m, above(0.0),
     "steer between obstacles only when the midpoint P is nearer, m"},
    {"balance_band_m", &NavigationConfig::balance_band_m, at_least(0.0), "|P - dL| within this: go straight, m"},
    {"no_obstacle_raw", &NavigationConfig::no_obstacle_raw, above(0.0),
     "\"no obstacle\" when every raw sonar value is below this"},
}};

constexpr std::array<Key<FollowingConfig>, 3> kFollowingKeys{{
    {"min_pixels", &FollowingConfig::min_pixels, at_least(0.0), "fewer (scaled) intruder pixels: search turn"},
    {"max_pixels", &FollowingConfig::max_pixels, any(), "more (scaled) intruder pixels: stop"},
    {"reference_image_pixels", &FollowingConfig::reference_image_pixels, above(0.0),
     "image size the two pixel counts are written for"},
}};

constexpr std::array<Key<PerceptionConfig>, 1> kPerceptionKeys{{
    {"produce_masks", &PerceptionConfig::produce_masks, any(), "also write a binary mask per class (monitor mosaic)"},
}};

constexpr std::array<std::string_view, 4> kSections{"drive", "navigation", "following", "perception"};

std::string text(double value) { return config::format_number(value); }

void validate_channel(const ChannelBounds& c, const std::string& key) {
  if (c.above < -1 || c.above > 255 || c.below < 0 || c.below > 256 || c.above >= c.below) {
    throw PolicyConfigError(key, "= [" + std::to_string(c.above) + ", " + std::to_string(c.below) +
                                     "]: must be exclusive bounds with -1 <= above < below <= 256");
  }
}

void validate_range(int lo, int hi, int max, bool may_wrap, const std::string& key) {
  if (lo < 0 || lo > max || hi < 0 || hi > max || (!may_wrap && lo > hi)) {
    throw PolicyConfigError(key, "= [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "]: must be inclusive bounds within 0.." + std::to_string(max) +
                                     (may_wrap ? "" : " with min <= max"));
  }
}

void validate_class(const ColourClass& c, const std::string& key) {
  if (c.name.empty()) throw PolicyConfigError(key + ".name", "must not be empty");
  validate_channel(c.rgb.r, key + ".rgb.r");
  validate_channel(c.rgb.g, key + ".rgb.g");
  validate_channel(c.rgb.b, key + ".rgb.b");
  // OpenCV's 8-bit hue runs 0..180; a hue box with min > max wraps through 0
  validate_range(c.hsv.h_min, c.hsv.h_max, 180, true, key + ".hsv.h");
  validate_range(c.hsv.s_min, c.hsv.s_max, 255, false, key + ".hsv.s");
  validate_range(c.hsv.v_min, c.hsv.v_max, 255, false, key + ".hsv.v");
}

template <typename S>
void check_section(std::span<const Key<S>> table, const S& value, std::string_view section) {
  if (const auto problem = config::check_keys(table, value, section)) {
    throw PolicyConfigError(problem->key, problem->message);
  }
}

// the line of every key read, so a rule broken between keys is reported where the file wrote it
class Lines {
 public:
  void record(const Value& value) { lines_[value.key()] = value.line(); }
  // the line of `key` or of its nearest recorded parent (0 if none)
  int line_for(std::string key) const {
    while (!key.empty()) {
      if (const auto it = lines_.find(key); it != lines_.end()) return it->second;
      const auto cut = key.find_last_of(".[");
      key = cut == std::string::npos ? std::string() : key.substr(0, cut);
    }
    return 0;
  }

 private:
  std::map<std::string, int> lines_;
};

// a [low, high] pair of integers
std::pair<int, int> read_pair(const Value& value) {
  if (!value.node().IsSequence() || value.node().size() != 2) value.expected("a [low, high] pair of integers");
  const std::vector<Value> parts = value.items();
  constexpr std::int64_t kLimit = 1 << 16;  // far beyond any channel; the class check names the rule
  return {static_cast<int>(parts[0].integer(-kLimit, kLimit)), static_cast<int>(parts[1].integer(-kLimit, kLimit))};
}

ColourClass read_colour_class(const Value& value, Lines& lines) {
  lines.record(value);
  const Map fields = value.map({"name", "method", "rgb", "hsv"});
  ColourClass out;
  out.name = fields.require("name").text();
  if (const auto method_value = fields.get("method")) {
    const auto method = parse_colour_method(method_value->text());
    if (!method) method_value->fail("unknown method '" + method_value->text() + "' (valid: thesis_rgb, hsv)");
    out.method = *method;
  }
  // presets first; the file's channels override them one by one
  const auto rgb_preset = thesis_rgb_preset(out.name);
  const auto hsv_preset_bounds = hsv_preset(out.name);
  if (rgb_preset) out.rgb = *rgb_preset;
  if (hsv_preset_bounds) out.hsv = *hsv_preset_bounds;
  const auto rgb = fields.get("rgb");
  if (rgb) {
    const Map channels = rgb->map({"r", "g", "b"});
    for (const auto& [channel, bounds] :
         {std::pair{"r", &out.rgb.r}, std::pair{"g", &out.rgb.g}, std::pair{"b", &out.rgb.b}}) {
      if (const auto pair = channels.get(channel)) {
        lines.record(*pair);
        const auto [low, high] = read_pair(*pair);
        *bounds = ChannelBounds{low, high};
      }
    }
  }
  const auto hsv = fields.get("hsv");
  if (hsv) {
    const Map channels = hsv->map({"h", "s", "v"});
    for (const auto& [channel, low, high] :
         {std::tuple{"h", &out.hsv.h_min, &out.hsv.h_max}, std::tuple{"s", &out.hsv.s_min, &out.hsv.s_max},
          std::tuple{"v", &out.hsv.v_min, &out.hsv.v_max}}) {
      if (const auto pair = channels.get(channel)) {
        lines.record(*pair);
        std::tie(*low, *high) = read_pair(*pair);
      }
    }
  }
  if (out.method == ColourMethod::kThesisRgb && !rgb_preset && !rgb) {
    value.fail("colour '" + out.name + "' has no thesis_rgb preset (blue, green): give its rgb bounds");
  }
  if (out.method == ColourMethod::kHsv && !hsv_preset_bounds && !hsv) {
    value.fail("colour '" + out.name + "' has no hsv preset (blue, green, red): give its hsv bounds");
  }
  return out;
}

// one section: its map (unknown and duplicate keys refused) and its table's keys read
template <typename S>
void read_section(const Map& root, std::string_view name, std::span<const Key<S>> table, S& out, Lines& lines,
                  std::vector<std::string_view> extra = {}) {
  const auto section = root.get(name);
  if (!section) return;
  if (!section->node().IsMap()) section->expected("a map (the section must be a map)");
  lines.record(*section);
  const Map fields = section->map(config::key_names(table, std::move(extra)));
  for (const Key<S>& key : table) {
    if (const auto value = fields.get(key.name)) lines.record(*value);
  }
  config::read_keys(fields, table, out);
}

}  // namespace

PolicyConfigError::PolicyConfigError(std::string key, const std::string& message)
    : std::invalid_argument(key + " " + message), key_(std::move(key)) {}

void validate(const PolicyConfig& config) {
  check_section<DriveConfig>(kDriveKeys, config.drive, "drive");
  const NavigationConfig& n = config.navigation;
  check_section<NavigationConfig>(kNavigationKeys, n, "navigation");
  if (n.no_obstacle_raw > n.sonar_max_value) {
    throw PolicyConfigError("navigation.no_obstacle_raw", "= " + text(n.no_obstacle_raw) +
                                                              ": must be in (0, sonar_max_value " +
                                                              text(n.sonar_max_value) + "]");
  }
  const FollowingConfig& f = config.following;
  check_section<FollowingConfig>(kFollowingKeys, f, "following");
  if (!(std::isfinite(f.max_pixels) && f.max_pixels > f.min_pixels)) {
    throw PolicyConfigError("following.max_pixels",
                            "= " + text(f.max_pixels) + ": must be > following.min_pixels " + text(f.min_pixels));
  }
  check_section<PerceptionConfig>(kPerceptionKeys, config.perception, "perception");
  const auto& classes = config.perception.colour_classes;
  if (classes.empty()) throw PolicyConfigError("perception.colour_classes", "must list at least one colour class");
  std::set<std::string> names;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const std::string key = "perception.colour_classes[" + std::to_string(i) + "]";
    validate_class(classes[i], key);
    if (!names.insert(classes[i].name).second) {
      throw PolicyConfigError(key + ".name", "= '" + classes[i].name + "': names must be unique");
    }
  }
}

void apply_policy_yaml(const YAML::Node& root, PolicyConfig& config, std::string_view source) {
  apply_policy_document(config::adopt_document(root, std::string(source)), config);
}

void apply_policy_document(const config::Value& root, PolicyConfig& config) {
  if (root.is_null()) return;
  const Map fields = root.map({kSections.begin(), kSections.end()});
  PolicyConfig out = config;
  Lines lines;
  read_section<DriveConfig>(fields, "drive", kDriveKeys, out.drive, lines);
  read_section<NavigationConfig>(fields, "navigation", kNavigationKeys, out.navigation, lines);
  read_section<FollowingConfig>(fields, "following", kFollowingKeys, out.following, lines);
  read_section<PerceptionConfig>(fields, "perception", kPerceptionKeys, out.perception, lines, {"colour_classes"});
  if (const auto perception = fields.get("perception")) {
    const Map section = perception->map(config::key_names<PerceptionConfig>(kPerceptionKeys, {"colour_classes"}));
    if (const auto list = section.get("colour_classes")) {
      lines.record(*list);
      if (!list->node().IsSequence()) list->expected("a list of colour classes");
      out.perception.colour_classes.clear();
      for (const Value& item : list->items()) out.perception.colour_classes.push_back(read_colour_class(item, lines));
    }
  }
  try {
    validate(out);
  } catch (const PolicyConfigError& e) {
    // the message without its key prefix: the ConfigError names the key itself
    const std::string what = e.what();
    throw config::ConfigError(root.file(), lines.line_for(e.key()), e.key(), what.substr(e.key().size() + 1));
  }
  config = std::move(out);
}

PolicyConfig parse_policy_config(const std::string& text, const std::string& label) {
  PolicyConfig config;
  apply_policy_document(config::parse_document(text, label), config);
  return config;
}

PolicyConfig load_policy_config(const std::string& path) {
  PolicyConfig config;
  apply_policy_document(config::load_document(path), config);
  return config;
}

}  // namespace picket::robot
