// inputs built in the tests: sonar scans from raw values, RGB-D frames with painted rectangles
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "picket/robot/image_view.hpp"
#include "picket/robot/lighting_model.hpp"
#include "picket/robot/sonar_scan.hpp"

namespace picket::robot::test {

inline constexpr Rgb8 kBluePaint{20, 40, 230};   // the blue intruder's painted colour
inline constexpr Rgb8 kGreenPaint{20, 210, 40};  // the green intruder's painted colour
inline constexpr Rgb8 kRedPaint{220, 30, 30};    // a third intruder's painted colour
inline constexpr Rgb8 kFloorGrey{110, 110, 110};  // the scenario's floor
inline constexpr Rgb8 kWallBeige{170, 160, 150};  // the scenario's boundary walls
inline constexpr Rgb8 kObstacleBrown{150, 120, 90};  // the scenario's obstacles
inline constexpr double kNoEcho = std::numeric_limits<double>::infinity();

// The range at which a sonar reads exactly `raw`: 5 (1024 - raw) / 1024 is a dyadic number, so
// the conversion back gives `raw` with no rounding; raw 0 -> no echo.
inline double range_for_raw(int raw) {
  return raw <= 0 ? kNoEcho : 5.0 * (1024 - raw) / 1024.0;
}

// a scan whose sensors read the given raw values exactly
inline SonarScan scan_from_raw(const std::array<int, kSonarCount>& raw) {
  SonarScan scan;
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    scan.range_m[i] = range_for_raw(raw[i]);
  }
  return scan;
}

// a scan where nothing echoes
inline SonarScan clear_scan() { return scan_from_raw({0, 0, 0, 0, 0, 0, 0, 0}); }

// an owned RGB-D frame to paint on
struct TestFrame {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> depth;

  TestFrame(int w, int h, Rgb8 background = kFloorGrey, std::uint16_t background_depth_mm = 6000)
      : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3),
        depth(static_cast<std::size_t>(w) * h, background_depth_mm) {
    fill(0, 0, w, h, background, background_depth_mm);
  }

  // paints columns [x, x+w) of rows [y, y+h) with `colour` at `depth_mm`
  void fill(int x, int y, int w, int h, Rgb8 colour, std::uint16_t depth_mm) {
    for (int row = y; row < y + h; ++row) {
      for (int col = x; col < x + w; ++col) {
        const std::size_t i = static_cast<std::size_t>(row) * width + col;
        rgb[3 * i + 0] = colour[0];
        rgb[3 * i + 1] = colour[1];
        rgb[3 * i + 2] = colour[2];
        depth[i] = depth_mm;
      }
    }
  }

  // sets the depth of one pixel
  void set_depth(int x, int y, std::uint16_t depth_mm) {
    depth[static_cast<std::size_t>(y) * width + x] = depth_mm;
  }

  ImageView view() const { return ImageView{width, height, rgb.data(), depth.data()}; }
};

}  // namespace picket::robot::test
