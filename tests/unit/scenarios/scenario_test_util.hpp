// helpers shared by the scenario tests: inline YAML models and error capture
#pragma once

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "picket/scenario/scenario.hpp"

namespace picket::scenario::test {

// the label every inline model is parsed under
inline const std::string kLabel = "test.yaml";

// Drops the newline right after R"( so that line 1 of the model is its first written line.
inline std::string model(const char* text) {
  std::string out(text);
  if (!out.empty() && out.front() == '\n') out.erase(0, 1);
  return out;
}

inline Scenario parse(const char* text) { return parse_scenario(model(text), kLabel); }

// The ScenarioError that parsing `text` throws; fails the test when it throws none.
inline ScenarioError error_of(const char* text) {
  try {
    (void)parse(text);
  } catch (const ScenarioError& error) {
    return error;
  }
  FAIL("no ScenarioError for:\n" << model(text));
  throw std::logic_error("unreachable");
}

}  // namespace picket::scenario::test

// asserts that `text` fails at `line` naming `key`, with `fragment` somewhere in the message
#define CHECK_SCENARIO_ERROR(text, expected_line, expected_key, fragment)          \
  do {                                                                             \
    const auto scenario_error = ::picket::scenario::test::error_of(text);          \
    INFO(scenario_error.what());                                                   \
    CHECK(scenario_error.file() == ::picket::scenario::test::kLabel);              \
    CHECK(scenario_error.line() == (expected_line));                               \
    CHECK(scenario_error.key() == (expected_key));                                 \
    CHECK_THAT(scenario_error.what(), Catch::Matchers::Contains(fragment));        \
  } while (false)
