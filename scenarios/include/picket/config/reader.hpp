// the strict configuration reader shared by the scenario loader and the robot's policy config:
// every value knows its file, key path and line, so any problem becomes a ConfigError naming all
// three. One set of rules for every file: numbers are unquoted, booleans are true/false (not
// yes/no), a key appears once per map, a file holds one YAML document, and YAML tags (!!str 5) are
// refused. Plain keys are declared once in a key table (name, member, range, meaning); the same
// table reads a file and checks a struct built in code.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "picket/config/error.hpp"

namespace picket::config {

// the allowed values of a number: finite, and within lower..upper (each bound open or closed)
struct Range {
  double lower{-std::numeric_limits<double>::infinity()};  // lowest allowed (see lower_open)
  double upper{std::numeric_limits<double>::infinity()};   // highest allowed (see upper_open)
  bool lower_open{false};                                   // lower itself is refused
  bool upper_open{false};                                   // upper itself is refused
  std::string_view reason;  // why the range is what it is, appended to the message when refused

  // Whether `value` is finite and inside the range.
  bool contains(double value) const;
  // The range as a message says it: "> 0", ">= 0", "in [0, 90]", "in (0, 180)", "" for any.
  std::string text() const;
  // This range with `why` as its reason.
  constexpr Range because(std::string_view why) const {
    Range out = *this;
    out.reason = why;
    return out;
  }
};

// Any finite number.
constexpr Range any() { return Range{}; }
// A number > lower.
constexpr Range above(double lower) { return Range{lower, std::numeric_limits<double>::infinity(), true, false, {}}; }
// A number >= lower.
constexpr Range at_least(double lower) { return Range{lower, std::numeric_limits<double>::infinity(), false, false, {}}; }
// A number in the closed interval [lower, upper].
constexpr Range within(double lower, double upper) { return Range{lower, upper, false, false, {}}; }
// A number in the open interval (lower, upper).
constexpr Range between(double lower, double upper) { return Range{lower, upper, true, true, {}}; }
// A number in the half-open interval (lower, upper].
constexpr Range above_up_to(double lower, double upper) { return Range{lower, upper, true, false, {}}; }

// a value that breaks a rule: its dotted key path and what is wrong (with the value)
struct Problem {
  std::string key;      // dotted path, "physics.step_s"
  std::string message;  // "expected a number > 0, got -1"
};

// Formats a number the way messages show it (%.6g).
std::string format_number(double value);

class Map;

// one value of the file: the node, its key path ("obstacles[2].size") and its 1-based line
class Value {
 public:
  Value(std::shared_ptr<const std::string> file, YAML::Node node, std::string key, int line);

  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }
  // Whether the file leaves this value empty (`key:` with nothing after it).
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }

  // Throws a ConfigError at this value's line and key.
  [[noreturn]] void fail(const std::string& message) const;
  // Throws "expected <what>, got <the value as written>".
  [[noreturn]] void expected(const std::string& what) const;
  // Throws the problem at this value's line (the problem's key replaces this value's).
  [[noreturn]] void fail(const Problem& problem) const;

  // A finite number.
  double number() const;
  // A finite number inside `range`.
  double number(const Range& range) const;
  // An integer inside `range` (bounds rounded inwards).
  std::int64_t integer(const Range& range) const;
  // An integer in [lower, upper]; `reason` says why when it is outside.
  std::int64_t integer(std::int64_t lower, std::int64_t upper, std::string_view reason = {}) const;
  // A non-negative integer up to 2^64 - 1 (seeds).
  std::uint64_t unsigned64() const;
  // true or false (not yes/no/on/off: YAML 1.2 and a typo-proof file).
  bool boolean() const;
  // A non-empty plain or quoted string.
  std::string text() const;
  // A sequence; each item is a Value keyed "key[i]".
  std::vector<Value> items() const;
  // A map whose keys must all be in `allowed`.
  Map map(std::vector<std::string_view> allowed) const;

 private:
  friend class Map;
  std::string scalar_for_number(const std::string& what) const;
  double number_as(const std::string& what) const;

  std::shared_ptr<const std::string> file_;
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
  // The value under `key` if named, else the map itself: where a problem with `key` is reported.
  Value where(std::string_view key) const { return get(key).value_or(self_); }
  // Throws the problem at the line of its last key component in this map (or the map's line).
  [[noreturn]] void fail(const Problem& problem) const;
  const Value& self() const { return self_; }

 private:
  Value self_;
  std::vector<std::pair<std::string, Value>> entries_;
};

// Parses `text` as one YAML document; `label` names it in errors. Refuses a YAML syntax error, a
// second document and any YAML tag. An empty text gives a null root.
Value parse_document(const std::string& text, const std::string& label);

// Adopts a node parsed elsewhere (one document) under `label`, refusing any YAML tag in it.
Value adopt_document(const YAML::Node& root, const std::string& label);

// Reads and parses the file at `path` (errors name the path; "cannot open" when it is missing).
Value load_document(const std::filesystem::path& path);

// Compact rendering of a node as written, for "got '...'" in messages.
std::string describe(const YAML::Node& node);

// Edit distance between two keys, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

// Joins a section and a key: join("physics", "step_s") == "physics.step_s"; join("", k) == k.
std::string join(std::string_view section, std::string_view key);

// ---- key tables ----

// one plain key of a config struct S: its name in the file, the member it sets, the values it may
// take and what it means. The member's in-class initialiser is its default.
template <typename S>
struct Key {
  using Member = std::variant<double S::*, int S::*, bool S::*, std::uint64_t S::*, std::uint32_t S::*>;
  std::string_view name;     // key in the file
  Member member;             // the field it sets
  Range range;               // allowed values (numbers and integers; ignored for bools and seeds)
  std::string_view meaning;  // one line: what the key does, with its unit
};

// `extra` (keys the caller reads by hand), followed by the names of a table's keys.
template <typename S>
std::vector<std::string_view> key_names(std::span<const Key<S>> table, std::vector<std::string_view> extra = {}) {
  std::vector<std::string_view> out = std::move(extra);
  out.reserve(out.size() + table.size());
  for (const Key<S>& key : table) out.push_back(key.name);
  return out;
}

// Sets `out`'s members from the keys of `map` that the table names; a value of the wrong type or
// out of its range throws at its line.
template <typename S>
void read_keys(const Map& map, std::span<const Key<S>> table, S& out) {
  for (const Key<S>& key : table) {
    const std::optional<Value> value = map.get(key.name);
    if (!value) continue;
    std::visit(
        [&](auto member) {
          using Field = std::remove_reference_t<decltype(out.*member)>;
          if constexpr (std::is_same_v<Field, double>) {
            out.*member = value->number(key.range);
          } else if constexpr (std::is_same_v<Field, bool>) {
            out.*member = value->boolean();
          } else if constexpr (std::is_same_v<Field, std::uint64_t>) {
            out.*member = value->unsigned64();
          } else {
            out.*member = static_cast<Field>(value->integer(key.range));
          }
        },
        key.member);
  }
}

// The first member of `in` outside its key's range (a struct built in code), as a Problem keyed
// "section.name"; nullopt when all are inside.
template <typename S>
std::optional<Problem> check_keys(std::span<const Key<S>> table, const S& in, std::string_view section) {
  for (const Key<S>& key : table) {
    std::optional<double> number;
    bool integral = false;
    std::visit(
        [&](auto member) {
          using Field = std::remove_cvref_t<decltype(in.*member)>;
          if constexpr (std::is_same_v<Field, double> || std::is_same_v<Field, int>) {
            number = static_cast<double>(in.*member);
            integral = std::is_same_v<Field, int>;
          }
        },
        key.member);
    if (number && !key.range.contains(*number)) {
      std::string message = std::string(integral ? "expected an integer " : "expected a number ") +
                            key.range.text() + ", got " + format_number(*number);
      if (!key.range.reason.empty()) message += ": " + std::string(key.range.reason);
      return Problem{join(section, key.name), std::move(message)};
    }
  }
  return std::nullopt;
}

}  // namespace picket::config
