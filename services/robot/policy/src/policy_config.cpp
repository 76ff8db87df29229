// range checks for PolicyConfig and its YAML overrides
#include "picket/robot/policy_config.hpp"

#include <cmath>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <yaml-cpp/yaml.h>

namespace picket::robot {
namespace {

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void require(bool ok, const std::string& key, double value, const char* rule) {
  if (!ok) {
    throw PolicyConfigError(key, "= " + text(value) + ": must be " + rule);
  }
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

void validate_channel(const ChannelBounds& c, const std::string& key) {
  if (c.above < -1 || c.above > 255 || c.below < 0 || c.below > 256 || c.above >= c.below) {
    throw PolicyConfigError(key, "= [" + std::to_string(c.above) + ", " + std::to_string(c.below) +
                                     "]: must be exclusive bounds with -1 <= above < below <= 256");
  }
}

void validate_range(int lo, int hi, int max, bool may_wrap, const std::string& key) {
  if (lo < 0 || lo > max || hi < 0 || hi > max || (!may_wrap && lo > hi)) {
    throw PolicyConfigError(key, "= [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "]: must be inclusive bounds within 0.." +
                                     std::to_string(max) + (may_wrap ? "" : " with min <= max"));
  }
}

void validate_class(const ColourClass& c, const std::string& key) {
  if (c.name.empty()) {
    throw PolicyConfigError(key + ".name", "must not be empty");
  }
  validate_channel(c.rgb.r, key + ".rgb.r");
  validate_channel(c.rgb.g, key + ".rgb.g");
  validate_channel(c.rgb.b, key + ".rgb.b");
  // OpenCV's 8-bit hue runs 0..180; a hue box with min > max wraps through 0
  validate_range(c.hsv.h_min, c.hsv.h_max, 180, true, key + ".hsv.h");
  validate_range(c.hsv.s_min, c.hsv.s_max, 255, false, key + ".hsv.s");
  validate_range(c.hsv.v_min, c.hsv.v_max, 255, false, key + ".hsv.v");
}

// ---- YAML ----

// reads one document, remembering the line of every key it saw for later range errors
class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& problem) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line_of(at)) + ": " + key + ": " +
                             problem);
  }

  [[noreturn]] void fail_at_line(int line, const std::string& what) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line) + ": " + what);
  }

  static int line_of(const YAML::Node& node) {
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? 0 : mark.line + 1;
  }

  // the line of `key` or of its nearest recorded parent
  int line_for(std::string key) const {
    while (!key.empty()) {
      if (const auto it = lines_.find(key); it != lines_.end()) {
        return it->second;
      }
      const auto cut = key.find_last_of(".[");
      key = cut == std::string::npos ? std::string() : key.substr(0, cut);
    }
    return 0;
  }

  void record(const YAML::Node& node, const std::string& key) { lines_[key] = line_of(node); }

  void expect_map(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) {
      fail(node, key, "must be a map");
    }
  }

  // every key of `map` must be one of `valid`
  void check_keys(const YAML::Node& map, const std::string& section,
                  std::initializer_list<const char*> valid) const {
    for (const auto& entry : map) {
      const std::string name = entry.first.Scalar();
      bool known = false;
      std::string list;
      for (const char* v : valid) {
        known = known || name == v;
        list += (list.empty() ? "" : ", ") + std::string(v);
      }
      if (!known) {
        fail(entry.first, join(section, name), "unknown key (valid: " + list + ")");
      }
    }
  }

  static std::string join(const std::string& section, const std::string& name) {
    return section.empty() ? name : section + "." + name;
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& key, const char* type_name) const {
    if (!node.IsScalar()) {
      fail(node, key, std::string("must be ") + type_name);
    }
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, key, std::string("must be ") + type_name + ", got '" + node.Scalar() + "'");
    }
  }

  void read(const YAML::Node& map, const std::string& section, const char* name, double& field) {
    const YAML::Node node = map[name];
    if (!node) {
      return;
    }
    const std::string key = join(section, name);
    record(node, key);
    field = scalar<double>(node, key, "a number");
  }

  void read(const YAML::Node& map, const std::string& section, const char* name, bool& field) {
    const YAML::Node node = map[name];
    if (!node) {
      return;
    }
    const std::string key = join(section, name);
    record(node, key);
    field = scalar<bool>(node, key, "true or false");
  }

  // a [low, high] pair of integers, or nullopt when the key is absent
  std::optional<std::pair<int, int>> pair(const YAML::Node& map, const std::string& section,
                                          const char* name) {
    const YAML::Node node = map[name];
    if (!node) {
      return std::nullopt;
    }
    const std::string key = join(section, name);
    record(node, key);
    if (!node.IsSequence() || node.size() != 2) {
      fail(node, key, "must be a [low, high] pair of integers");
    }
    return std::pair{scalar<int>(node[0], key, "an integer"), scalar<int>(node[1], key, "an integer")};
  }

 private:
  std::string source_;
  std::map<std::string, int> lines_;
};

ColourClass read_colour_class(Reader& reader, const YAML::Node& node, const std::string& key) {
  reader.expect_map(node, key);
  reader.record(node, key);
  reader.check_keys(node, key, {"name", "method", "rgb", "hsv"});
  const YAML::Node name_node = node["name"];
  if (!name_node) {
    reader.fail(node, key, "a colour class needs a name");
  }
  ColourClass out;
  out.name = reader.scalar<std::string>(name_node, key + ".name", "a string");
  if (const YAML::Node method_node = node["method"]) {
    const auto method = parse_colour_method(
        reader.scalar<std::string>(method_node, key + ".method", "a string"));
    if (!method) {
      reader.fail(method_node, key + ".method",
                  "unknown method '" + method_node.Scalar() + "' (valid: thesis_rgb, hsv)");
    }
    out.method = *method;
  }
  // presets first; the file's channels override them one by one
  const auto rgb_preset = thesis_rgb_preset(out.name);
  const auto hsv_preset_bounds = hsv_preset(out.name);
  if (rgb_preset) {
    out.rgb = *rgb_preset;
  }
  if (hsv_preset_bounds) {
    out.hsv = *hsv_preset_bounds;
  }
  const YAML::Node rgb = node["rgb"];
  if (rgb) {
    const std::string rgb_key = key + ".rgb";
    reader.expect_map(rgb, rgb_key);
    reader.check_keys(rgb, rgb_key, {"r", "g", "b"});
    for (const auto& [channel, bounds] : {std::pair{"r", &out.rgb.r}, std::pair{"g", &out.rgb.g},
                                   std::pair{"b", &out.rgb.b}}) {
      if (const auto p = reader.pair(rgb, rgb_key, channel)) {
        *bounds = ChannelBounds{p->first, p->second};
      }
    }
  }
  const YAML::Node hsv = node["hsv"];
  if (hsv) {
    const std::string hsv_key = key + ".hsv";
    reader.expect_map(hsv, hsv_key);
    reader.check_keys(hsv, hsv_key, {"h", "s", "v"});
    if (const auto p = reader.pair(hsv, hsv_key, "h")) {
      out.hsv.h_min = p->first;
      out.hsv.h_max = p->second;
    }
    if (const auto p = reader.pair(hsv, hsv_key, "s")) {
      out.hsv.s_min = p->first;
      out.hsv.s_max = p->second;
    }
    if (const auto p = reader.pair(hsv, hsv_key, "v")) {
      out.hsv.v_min = p->first;
      out.hsv.v_max = p->second;
    }
  }
  if (out.method == ColourMethod::kThesisRgb && !rgb_preset && !rgb) {
    reader.fail(node, key, "colour '" + out.name + "' has no thesis_rgb preset (blue, green): "
                           "give its rgb bounds");
  }
  if (out.method == ColourMethod::kHsv && !hsv_preset_bounds && !hsv) {
    reader.fail(node, key, "colour '" + out.name + "' has no hsv preset (blue, green, red): "
                           "give its hsv bounds");
  }
  return out;
}

}  // namespace

PolicyConfigError::PolicyConfigError(std::string key, const std::string& message)
    : std::invalid_argument(key + " " + message), key_(std::move(key)) {}

void validate(const PolicyConfig& config) {
  const DriveConfig& d = config.drive;
  require(positive(d.max_wheel_speed_rad_s), "drive.max_wheel_speed_rad_s",
          d.max_wheel_speed_rad_s, "> 0");
  require(positive(d.cruise_fraction) && d.cruise_fraction <= 1.0, "drive.cruise_fraction",
          d.cruise_fraction, "in (0, 1]");
  require(non_negative(d.turn_delta_rad_s), "drive.turn_delta_rad_s", d.turn_delta_rad_s, ">= 0");

  const NavigationConfig& n = config.navigation;
  require(positive(n.sonar_max_value), "navigation.sonar_max_value", n.sonar_max_value, "> 0");
  require(positive(n.sonar_max_range_m), "navigation.sonar_max_range_m", n.sonar_max_range_m,
          "> 0");
  require(positive(n.obstacle_trigger_m), "navigation.obstacle_trigger_m", n.obstacle_trigger_m,
          "> 0");
  require(non_negative(n.balance_band_m), "navigation.balance_band_m", n.balance_band_m, ">= 0");
  require(positive(n.no_obstacle_raw) && n.no_obstacle_raw <= n.sonar_max_value,
          "navigation.no_obstacle_raw", n.no_obstacle_raw, "in (0, sonar_max_value]");

  const FollowingConfig& f = config.following;
  require(non_negative(f.min_pixels), "following.min_pixels", f.min_pixels, ">= 0");
  require(std::isfinite(f.max_pixels) && f.max_pixels > f.min_pixels, "following.max_pixels",
          f.max_pixels, "> following.min_pixels");
  require(positive(f.reference_image_pixels), "following.reference_image_pixels",
          f.reference_image_pixels, "> 0");

  const auto& classes = config.perception.colour_classes;
  if (classes.empty()) {
    throw PolicyConfigError("perception.colour_classes", "must list at least one colour class");
  }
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
  if (!root || root.IsNull()) {
    return;
  }
  Reader reader(source);
  reader.expect_map(root, "(top level)");
  reader.check_keys(root, "", {"drive", "navigation", "following", "perception"});
  PolicyConfig out = config;

  if (const YAML::Node drive = root["drive"]) {
    reader.expect_map(drive, "drive");
    reader.record(drive, "drive");
    reader.check_keys(drive, "drive",
                      {"max_wheel_speed_rad_s", "cruise_fraction", "turn_delta_rad_s"});
    reader.read(drive, "drive", "max_wheel_speed_rad_s", out.drive.max_wheel_speed_rad_s);
    reader.read(drive, "drive", "cruise_fraction", out.drive.cruise_fraction);
    reader.read(drive, "drive", "turn_delta_rad_s", out.drive.turn_delta_rad_s);
  }
  if (const YAML::Node nav = root["navigation"]) {
    reader.expect_map(nav, "navigation");
    reader.record(nav, "navigation");
    reader.check_keys(nav, "navigation",
                      {"sonar_max_value", "sonar_max_range_m", "obstacle_trigger_m",
                       "balance_band_m", "no_obstacle_raw"});
    reader.read(nav, "navigation", "sonar_max_value", out.navigation.sonar_max_value);
    reader.read(nav, "navigation", "sonar_max_range_m", out.navigation.sonar_max_range_m);
    reader.read(nav, "navigation", "obstacle_trigger_m", out.navigation.obstacle_trigger_m);
    reader.read(nav, "navigation", "balance_band_m", out.navigation.balance_band_m);
    reader.read(nav, "navigation", "no_obstacle_raw", out.navigation.no_obstacle_raw);
  }
  if (const YAML::Node fol = root["following"]) {
    reader.expect_map(fol, "following");
    reader.record(fol, "following");
    reader.check_keys(fol, "following", {"min_pixels", "max_pixels", "reference_image_pixels"});
    reader.read(fol, "following", "min_pixels", out.following.min_pixels);
    reader.read(fol, "following", "max_pixels", out.following.max_pixels);
    reader.read(fol, "following", "reference_image_pixels", out.following.reference_image_pixels);
  }
  if (const YAML::Node per = root["perception"]) {
    reader.expect_map(per, "perception");
    reader.record(per, "perception");
    reader.check_keys(per, "perception", {"produce_masks", "colour_classes"});
    reader.read(per, "perception", "produce_masks", out.perception.produce_masks);
    if (const YAML::Node list = per["colour_classes"]) {
      const std::string key = "perception.colour_classes";
      reader.record(list, key);
      if (!list.IsSequence()) {
        reader.fail(list, key, "must be a list of colour classes");
      }
      out.perception.colour_classes.clear();
      for (std::size_t i = 0; i < list.size(); ++i) {
        out.perception.colour_classes.push_back(
            read_colour_class(reader, list[i], key + "[" + std::to_string(i) + "]"));
      }
    }
  }

  try {
    validate(out);
  } catch (const PolicyConfigError& e) {
    reader.fail_at_line(reader.line_for(e.key()), e.what());
  }
  config = std::move(out);
}

PolicyConfig load_policy_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the policy config file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  PolicyConfig config;
  apply_policy_yaml(root, config, path);
  return config;
}

}  // namespace picket::robot
