// colour classes: how a pixel is judged to belong to one intruder
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace picket::robot {

// how a class tests a pixel
enum class ColourMethod {
  kThesisRgb,  // strict per-channel RGB bounds, as the thesis's Fig. 18-19
  kHsv,        // inclusive HSV box (OpenCV 8-bit: H 0..180, S and V 0..255)
};

// "thesis_rgb" / "hsv"
std::string_view to_string(ColourMethod method);
// parses "thesis_rgb" / "hsv"; nullopt for anything else
std::optional<ColourMethod> parse_colour_method(std::string_view text);

// the thesis's form `value > above && value < below` (both strict); -1 / 256 = unbounded
struct ChannelBounds {
  int above{-1};  // exclusive lower bound
  int below{256};  // exclusive upper bound
  bool contains(int value) const { return value > above && value < below; }
};

// strict bounds on each RGB channel
struct RgbBounds {
  ChannelBounds r;  // red
  ChannelBounds g;  // green
  ChannelBounds b;  // blue
  bool contains(std::uint8_t red, std::uint8_t green, std::uint8_t blue) const {
    return r.contains(red) && g.contains(green) && b.contains(blue);
  }
};

// inclusive HSV box; the hue range wraps through 0 when h_min > h_max (red)
struct HsvBounds {
  int h_min{0};    // hue, 0..180
  int h_max{180};  // hue, 0..180
  int s_min{0};    // saturation, 0..255: a floor keeps grey walls out
  int s_max{255};  // saturation
  int v_min{0};    // value, 0..255: a floor keeps black noise out
  int v_max{255};  // value
  bool contains(std::uint8_t hue, std::uint8_t sat, std::uint8_t val) const {
    const bool hue_in = h_min <= h_max ? (hue >= h_min && hue <= h_max)
                                       : (hue >= h_min || hue <= h_max);
    return hue_in && sat >= s_min && sat <= s_max && val >= v_min && val <= v_max;
  }
};

// one intruder's colour: its name and the test its pixels pass
struct ColourClass {
  std::string name;                              // intruder name, e.g. "blue"
  ColourMethod method{ColourMethod::kThesisRgb}; // which of the two bounds applies
  RgbBounds rgb;                                 // used by kThesisRgb
  HsvBounds hsv;                                 // used by kHsv
  // true when the pixel (RGB, and its HSV for kHsv) belongs to this class
  bool matches(const std::uint8_t* rgb_pixel, const std::uint8_t* hsv_pixel) const {
    return method == ColourMethod::kThesisRgb
               ? rgb.contains(rgb_pixel[0], rgb_pixel[1], rgb_pixel[2])
               : hsv.contains(hsv_pixel[0], hsv_pixel[1], hsv_pixel[2]);
  }
};

// The thesis's RGB thresholds (Fig. 18 lines 176, 188): blue `b > 130 && r < 134 && g < 134`,
// green `g > 161 && r < 116 && b < 116`; nullopt for any other name.
std::optional<RgbBounds> thesis_rgb_preset(std::string_view name);

// Calibrated HSV boxes for the painted colours blue [20,40,230], green [20,210,40], red
// [220,30,30] and yellow [230,200,20] (see colour_class.cpp for the calibration); nullopt for any
// other name.
std::optional<HsvBounds> hsv_preset(std::string_view name);

// A class from the presets: thesis RGB bounds and HSV box both filled where a preset exists;
// throws std::invalid_argument if the method has no preset for that name.
ColourClass preset_colour_class(std::string_view name, ColourMethod method);

// the thesis's two intruders, blue then green, with its RGB thresholds
std::vector<ColourClass> thesis_colour_classes();

}  // namespace picket::robot
