// strict typed reading of yaml-cpp nodes: every value knows its key path and line, so any
// problem becomes a ScenarioError naming both
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "picket/scenario/scenario.hpp"

namespace picket::scenario {

class Map;

// one value of the file: the node, its key path ("obstacles[2].size") and its 1-based line
class Value {
 public:
  Value(const std::string* file, YAML::Node node, std::string key, int line);

  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }

  // Throws a ScenarioError at this value's line and key.
  [[noreturn]] void fail(const std::string& message) const;
  // Throws "expected <what>, got <the value as written>".
  [[noreturn]] void expected(const std::string& what) const;

  // A finite number.
  double number() const;
  // A finite number > lower (strict) or >= lower.
  double number_above(double lower) const;
  double number_at_least(double lower) const;
  // A finite number in the open interval (lower, upper).
  double number_between(double lower, double upper) const;
  // A finite number in the closed interval [lower, upper].
  double number_within(double lower, double upper) const;
  // An integer in [lower, upper].
  std::int64_t integer(std::int64_t lower, std::int64_t upper) const;
  // A non-negative integer up to 2^64 - 1 (seeds).
  std::uint64_t unsigned64() const;
  // true or false.
  bool boolean() const;
  // A non-empty plain or quoted string.
  std::string text() const;
  // A sequence; each item is a Value keyed "key[i]".
  std::vector<Value> items() const;
  // A map whose keys must all be in `allowed`.
  Map map(std::vector<std::string_view> allowed) const;

  // A colour: [r, g, b] of integers 0..255, or a name from the palette.
  Color color() const;
  // A point: {x, y} or [x, y].
  Vec2 point() const;
  // A pose: {x, y, yaw_deg} or [x, y] or [x, y, yaw_deg]; yaw is stored in radians.
  Pose2 pose() const;

 private:
  std::string scalar_for_number(const std::string& what) const;
  double number_as(const std::string& what) const;

  const std::string* file_;
  YAML::Node node_;
  std::string key_;
  int line_;
};

// a map checked against its allowed keys: unknown keys (with a suggestion) and duplicates are errors
class Map {
 public:
  Map(const Value& self, std::vector<std::string_view> allowed);

  // The value under `key`, if the file names it.
  std::optional<Value> get(std::string_view key) const;
  // The value under `key`; a missing key is an error at the map's line.
  Value require(std::string_view key) const;
  // Whether the file names `key`.
  bool has(std::string_view key) const { return get(key).has_value(); }
  const Value& self() const { return self_; }

 private:
  Value self_;
  std::vector<std::pair<std::string, Value>> entries_;
};

// The colour a palette name stands for, if it is one.
std::optional<Color> named_color(std::string_view name);
// The palette names, for messages.
std::string color_names();

// Compact rendering of a node as written, for "got '...'" in messages.
std::string describe(const YAML::Node& node);

// Edit distance between two keys, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace picket::scenario
