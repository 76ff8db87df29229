// the camera renderer's lighting model for one surface, used to calibrate and test colour classes
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace picket::robot {

// an 8-bit R G B triple
using Rgb8 = std::array<std::uint8_t, 3>;
// a light colour, 0..1 per channel (1,1,1 = white)
using LightColour = std::array<double, 3>;

// Shades a painted colour as the renderer does: albedo * (ambient + k * light_colour) per channel,
// rounded and clamped to 0..255; k is the directional intensity times the Lambert factor.
inline Rgb8 shade(const Rgb8& albedo, double ambient, const LightColour& light_colour, double k) {
  Rgb8 out{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double lit = albedo[c] * (ambient + k * light_colour[c]);
    out[c] = static_cast<std::uint8_t>(std::clamp(std::lround(lit), 0L, 255L));
  }
  return out;
}

}  // namespace picket::robot
