// a deterministic image pattern per frame number, so a receiver can check every byte
#pragma once

#include <cstdint>
#include <vector>

namespace picket::testing {

inline void fill_pattern(std::uint64_t frame, int width, int height, std::vector<std::uint8_t>& color,
                         std::vector<std::uint16_t>& depth) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  color.resize(n * 3);
  depth.resize(n);
  std::uint64_t s = frame * 0x9E3779B97F4A7C15ULL + 1;
  for (std::size_t i = 0; i < n; ++i) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    color[3 * i] = static_cast<std::uint8_t>(s);
    color[3 * i + 1] = static_cast<std::uint8_t>(s >> 8);
    color[3 * i + 2] = static_cast<std::uint8_t>(s >> 16);
    depth[i] = static_cast<std::uint16_t>(s >> 24);
  }
}

}  // namespace picket::testing
