// strict typed reading of yaml-cpp nodes
#include "yaml_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

namespace picket::scenario {
namespace {

// "got '...'" stays readable even when someone pastes a whole section in the wrong place
constexpr std::size_t kMaxDescribedChars = 60;
// a suggestion further than this many edits away is more confusing than helpful
constexpr std::size_t kMaxSuggestionEdits = 3;
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr std::int64_t kMaxColorComponent = 255;

struct NamedColor {
  std::string_view name;
  Color color;
};

// intruder colours match the thesis worlds (blue [20, 40, 230], green [20, 210, 40]); the rest are
// obstacle paints
constexpr std::array<NamedColor, 14> kPalette{{
    {"blue", {20, 40, 230}},
    {"green", {20, 210, 40}},
    {"red", {220, 30, 30}},
    {"yellow", {230, 200, 20}},
    {"orange", {235, 130, 30}},
    {"white", {235, 235, 230}},
    {"black", {25, 25, 25}},
    {"grey", {128, 128, 128}},
    {"gray", {128, 128, 128}},
    {"light_grey", {190, 190, 185}},
    {"dark_grey", {70, 70, 70}},
    {"brown", {120, 80, 45}},
    {"tan", {185, 155, 115}},
    {"brick", {150, 65, 50}},
}};

std::string child_key(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string describe_inner(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return node.Scalar();
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      for (std::size_t i = 0; i < node.size(); ++i) {
        out += (i ? ", " : "") + describe_inner(node[i]);
        if (out.size() > kMaxDescribedChars) break;
      }
      return out + "]";
    }
    case YAML::NodeType::Map: {
      std::string out = "{";
      bool first = true;
      for (const auto& entry : node) {
        out += (first ? "" : ", ") + describe_inner(entry.first) + ": " + describe_inner(entry.second);
        first = false;
        if (out.size() > kMaxDescribedChars) break;
      }
      return out + "}";
    }
    default:
      return "";
  }
}

}  // namespace

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  std::string text = describe_inner(node);
  if (text.size() > kMaxDescribedChars) text = text.substr(0, kMaxDescribedChars) + "...";
  return "'" + text + "'";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<Color> named_color(std::string_view name) {
  for (const auto& entry : kPalette) {
    if (entry.name == name) return entry.color;
  }
  return std::nullopt;
}

std::string color_names() {
  std::string out;
  for (const auto& entry : kPalette) out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

Value::Value(const std::string* file, YAML::Node node, std::string key, int line)
    : file_(file), node_(std::move(node)), key_(std::move(key)), line_(line) {}

void Value::fail(const std::string& message) const { throw ScenarioError(*file_, line_, key_, message); }

void Value::expected(const std::string& what) const {
  const std::string quoted = node_.IsScalar() && is_quoted(node_) ? "the quoted string " : "";
  fail("expected " + what + ", got " + quoted + describe(node_));
}

std::string Value::scalar_for_number(const std::string& what) const {
  // a quoted "5" is a string in YAML; accepting it would hide a typo elsewhere
  if (!node_.IsScalar() || is_quoted(node_)) expected(what);
  std::string text = node_.Scalar();
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  return text;
}

double Value::number_as(const std::string& what) const {
  const std::string text = scalar_for_number(what);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) expected(what);
  return value;
}

double Value::number() const { return number_as("a number"); }

double Value::number_above(double lower) const {
  const std::string what = "a number > " + format_number(lower);
  const double value = number_as(what);
  if (!(value > lower)) expected(what);
  return value;
}

double Value::number_at_least(double lower) const {
  const std::string what = "a number >= " + format_number(lower);
  const double value = number_as(what);
  if (!(value >= lower)) expected(what);
  return value;
}

double Value::number_between(double lower, double upper) const {
  const std::string what = "a number in (" + format_number(lower) + ", " + format_number(upper) + ")";
  const double value = number_as(what);
  if (!(value > lower && value < upper)) expected(what);
  return value;
}

double Value::number_within(double lower, double upper) const {
  const std::string what = "a number in [" + format_number(lower) + ", " + format_number(upper) + "]";
  const double value = number_as(what);
  if (!(value >= lower && value <= upper)) expected(what);
  return value;
}

std::int64_t Value::integer(std::int64_t lower, std::int64_t upper) const {
  const std::string what = "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]";
  const std::string text = scalar_for_number(what);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < lower || value > upper) {
    expected(what);
  }
  return value;
}

std::uint64_t Value::unsigned64() const {
  const std::string what = "a non-negative integer";
  const std::string text = scalar_for_number(what);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) expected(what);
  return value;
}

bool Value::boolean() const {
  if (node_.IsScalar() && !is_quoted(node_)) {
    const std::string& text = node_.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  expected("true or false");
}

std::string Value::text() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) expected("a non-empty string");
  return node_.Scalar();
}

std::vector<Value> Value::items() const {
  if (!node_.IsSequence()) expected("a list");
  std::vector<Value> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    // a null item carries no mark of its own; the list's line is the best we have
    const int item_line = item.IsNull() ? line_ : line_of(item);
    out.emplace_back(file_, item, key_ + "[" + std::to_string(i) + "]", item_line);
  }
  return out;
}

Map Value::map(std::vector<std::string_view> allowed) const { return Map(*this, std::move(allowed)); }

Color Value::color() const {
  const std::string what = "a colour [r, g, b] of integers 0..255 or one of: " + color_names();
  if (node_.IsScalar() && !is_quoted(node_)) {
    if (const auto named = named_color(node_.Scalar())) return *named;
    expected(what);
  }
  if (!node_.IsSequence() || node_.size() != 3) expected(what);
  const std::vector<Value> parts = items();
  Color out;
  out.r = static_cast<std::uint8_t>(parts[0].integer(0, kMaxColorComponent));
  out.g = static_cast<std::uint8_t>(parts[1].integer(0, kMaxColorComponent));
  out.b = static_cast<std::uint8_t>(parts[2].integer(0, kMaxColorComponent));
  return out;
}

Vec2 Value::point() const {
  if (node_.IsMap()) {
    const Map fields = map({"x", "y"});
    return Vec2{fields.require("x").number(), fields.require("y").number()};
  }
  if (!node_.IsSequence() || node_.size() != 2) expected("a point {x, y} or [x, y] in metres");
  const std::vector<Value> parts = items();
  return Vec2{parts[0].number(), parts[1].number()};
}

Pose2 Value::pose() const {
  Pose2 out;
  if (node_.IsMap()) {
    const Map fields = map({"x", "y", "yaw_deg"});
    out.x_m = fields.require("x").number();
    out.y_m = fields.require("y").number();
    if (const auto yaw = fields.get("yaw_deg")) out.yaw_rad = yaw->number() * kDegToRad;
    return out;
  }
  if (!node_.IsSequence() || node_.size() < 2 || node_.size() > 3) {
    expected("a pose {x, y, yaw_deg} or [x, y, yaw_deg]");
  }
  const std::vector<Value> parts = items();
  out.x_m = parts[0].number();
  out.y_m = parts[1].number();
  if (parts.size() == 3) out.yaw_rad = parts[2].number() * kDegToRad;
  return out;
}

Map::Map(const Value& self, std::vector<std::string_view> allowed) : self_(self) {
  if (!self.node().IsMap()) {
    std::string keys;
    for (const auto key : allowed) keys += (keys.empty() ? "" : ", ") + std::string(key);
    self.expected("a map with keys " + keys);
  }
  for (const auto& entry : self.node()) {
    const int key_line = line_of(entry.first);
    if (!entry.first.IsScalar()) {
      throw ScenarioError(self.file(), key_line, self.key(), "expected a plain key, got " + describe(entry.first));
    }
    const std::string name = entry.first.Scalar();
    const std::string path = child_key(self.key(), name);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string message = "unknown key";
      std::string_view closest;
      std::size_t closest_edits = kMaxSuggestionEdits + 1;
      // a key written without its unit suffix ("yaw" for "yaw_deg") is the likeliest slip
      for (const auto candidate : allowed) {
        if (candidate.starts_with(name + "_")) {
          closest = candidate;
          closest_edits = 0;
          break;
        }
      }
      for (const auto candidate : allowed) {
        const std::size_t edits = edit_distance(name, candidate);
        if (edits < closest_edits && edits < std::max(name.size(), candidate.size())) {
          closest = candidate;
          closest_edits = edits;
        }
      }
      if (!closest.empty()) message += " (did you mean '" + std::string(closest) + "'?)";
      std::string keys;
      for (const auto key : allowed) keys += (keys.empty() ? "" : ", ") + std::string(key);
      throw ScenarioError(self.file(), key_line, path, message + "; valid keys here: " + keys);
    }
    for (const auto& seen : entries_) {
      if (seen.first == name) {
        throw ScenarioError(self.file(), key_line, path,
                            "duplicate key (first given at line " + std::to_string(seen.second.line()) + ")");
      }
    }
    // a null value has no mark of its own; point at its key
    const int value_line = entry.second.IsNull() ? key_line : line_of(entry.second);
    entries_.emplace_back(name, Value(&self.file(), entry.second, path, value_line));
  }
}

std::optional<Value> Map::get(std::string_view key) const {
  for (const auto& entry : entries_) {
    if (entry.first == key) return entry.second;
  }
  return std::nullopt;
}

Value Map::require(std::string_view key) const {
  if (auto value = get(key)) return *value;
  throw ScenarioError(self_.file(), self_.line(), child_key(self_.key(), key), "missing required key");
}

}  // namespace picket::scenario
