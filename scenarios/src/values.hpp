// scenario values beyond plain numbers: colours, points and poses, read with the strict reader
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "picket/config/reader.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::scenario {

// A colour: [r, g, b] of integers 0..255, or a name from the palette.
Color read_color(const config::Value& value);
// A point: {x, y} or [x, y].
Vec2 read_point(const config::Value& value);
// A pose: {x, y, yaw_deg} or [x, y] or [x, y, yaw_deg]; yaw is stored in radians.
Pose2 read_pose(const config::Value& value);

// The colour a palette name stands for, if it is one.
std::optional<Color> named_color(std::string_view name);
// The palette names, for messages.
std::string color_names();

}  // namespace picket::scenario
