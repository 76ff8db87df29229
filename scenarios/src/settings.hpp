// every plain key of a scenario file, declared once: name, member, range, meaning (the member's
// in-class initialiser in scenario.hpp is its default). The loader reads files with these tables;
// validate() checks a Scenario built in code with the same tables and the same relations.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "picket/config/reader.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::scenario {

using config::Key;
using config::Problem;

std::span<const Key<Scenario>> scenario_keys();
std::span<const Key<Arena>> arena_keys();
std::span<const Key<Obstacle>> obstacle_keys();
std::span<const Key<Intruder>> intruder_keys();
std::span<const Key<IntruderMotion>> motion_keys();
std::span<const Key<Lighting>> lighting_keys();
std::span<const Key<SonarSettings>> sonar_keys();
std::span<const Key<CameraSettings>> camera_keys();
std::span<const Key<PhysicsSettings>> physics_keys();
std::span<const Key<ClutterSettings>> clutter_keys();

// the allowed arena edge: `size: [x, y]` is a list, so its range lives here rather than in a table
config::Range arena_size_range();

// Rules between keys of one section; `section` is the section's key path ("sonar").
std::optional<Problem> arena_relations(const Arena& arena, std::string_view section);
std::optional<Problem> sonar_relations(const SonarSettings& sonar, std::string_view section);
std::optional<Problem> camera_relations(const CameraSettings& camera, std::string_view section);
std::optional<Problem> clutter_relations(const ClutterSettings& clutter, std::string_view section);
// Rules between sections: a sensor period no shorter than the physics step.
std::optional<Problem> period_relations(const Scenario& scenario);

}  // namespace picket::scenario
