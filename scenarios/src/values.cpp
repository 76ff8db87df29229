// colours, points and poses of a scenario file
#include "values.hpp"

#include <array>
#include <cstdint>
#include <numbers>
#include <vector>

namespace picket::scenario {
namespace {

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

}  // namespace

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

Color read_color(const config::Value& value) {
  const std::string what = "a colour [r, g, b] of integers 0..255 or one of: " + color_names();
  const YAML::Node& node = value.node();
  if (node.IsScalar() && node.Tag() != "!") {
    if (const auto named = named_color(node.Scalar())) return *named;
    value.expected(what);
  }
  if (!node.IsSequence() || node.size() != 3) value.expected(what);
  const std::vector<config::Value> parts = value.items();
  Color out;
  out.r = static_cast<std::uint8_t>(parts[0].integer(0, kMaxColorComponent));
  out.g = static_cast<std::uint8_t>(parts[1].integer(0, kMaxColorComponent));
  out.b = static_cast<std::uint8_t>(parts[2].integer(0, kMaxColorComponent));
  return out;
}

Vec2 read_point(const config::Value& value) {
  if (value.node().IsMap()) {
    const config::Map fields = value.map({"x", "y"});
    return Vec2{fields.require("x").number(), fields.require("y").number()};
  }
  if (!value.node().IsSequence() || value.node().size() != 2) value.expected("a point {x, y} or [x, y] in metres");
  const std::vector<config::Value> parts = value.items();
  return Vec2{parts[0].number(), parts[1].number()};
}

Pose2 read_pose(const config::Value& value) {
  Pose2 out;
  if (value.node().IsMap()) {
    const config::Map fields = value.map({"x", "y", "yaw_deg"});
    out.x_m = fields.require("x").number();
    out.y_m = fields.require("y").number();
    if (const auto yaw = fields.get("yaw_deg")) out.yaw_rad = yaw->number() * kDegToRad;
    return out;
  }
  if (!value.node().IsSequence() || value.node().size() < 2 || value.node().size() > 3) {
    value.expected("a pose {x, y, yaw_deg} or [x, y, yaw_deg]");
  }
  const std::vector<config::Value> parts = value.items();
  out.x_m = parts[0].number();
  out.y_m = parts[1].number();
  if (parts.size() == 3) out.yaw_rad = parts[2].number() * kDegToRad;
  return out;
}

}  // namespace picket::scenario
