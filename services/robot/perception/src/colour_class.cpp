// colour presets: the thesis's RGB thresholds and the calibrated HSV boxes
#include "picket/robot/colour_class.hpp"

#include <stdexcept>
#include <string>

namespace picket::robot {
namespace {

// thesis Fig. 18 line 176 (and Fig. 19): `b > 130 && r < 134 && g < 134`
constexpr RgbBounds kThesisBlue{{-1, 134}, {-1, 134}, {130, 256}};
// thesis Fig. 18 line 188 (and Fig. 19): `b < 116 && r < 116 && g > 161`
constexpr RgbBounds kThesisGreen{{-1, 116}, {161, 256}, {-1, 116}};

// HSV calibration (OpenCV 8-bit HSV of an RGB image: H = hue/2, S = 255 (max-min)/max, V = max).
// The painted colours blue [20,40,230], green [20,210,40] and red [220,30,30] were shaded with the
// renderer's model (lighting_model.hpp: albedo * (ambient + k * light), rounded, clamped to 255)
// at ambient 0.45 s and k = 0.65 s lambert for s = 0.25..2.0 (25 %..200 % of the default light)
// and lambert 0..1, under white light and under six tints of the directional light ((1,.8,.6),
// (.6,.8,1), (.8,1,.8), (1,.75,1), (1,.7,.4), (.4,.7,1)). Observed:
//   blue  H 114..118  S 211..241  V >= 26
//   green H  61..66   S 211..236  V >= 24
//   red   H 179..1    S 189..233  V >= 25
// while the scenario's surfaces (walls [170,160,150], floor [110,110,110], obstacles [150,120,90],
// grey, white) never exceed S 110 under the same lights, and S 106 where their hue is near red's.
// So: S >= 150 separates paint from every grey or tinted-grey surface with ~40 of margin each
// side, V >= 20 drops black noise, and the hue boxes leave >= 8 of margin around what was seen.
constexpr int kHsvMinSaturation = 150;
constexpr int kHsvMinValue = 20;
constexpr HsvBounds kHsvBlue{100, 130, kHsvMinSaturation, 255, kHsvMinValue, 255};
constexpr HsvBounds kHsvGreen{45, 85, kHsvMinSaturation, 255, kHsvMinValue, 255};
constexpr HsvBounds kHsvRed{172, 8, kHsvMinSaturation, 255, kHsvMinValue, 255};  // wraps through 0
// yellow [230,200,20] under the same lights: H 21..33 (S >= 150); brown [120,80,45] reaches H 18,
// tan [185,155,115] H 15 and brick [150,65,50] H 9 at S >= 150, so the box starts at 20 (orange
// [235,130,30], H 12..30, cannot be told from yellow by hue: never paint both)
constexpr HsvBounds kHsvYellow{20, 38, kHsvMinSaturation, 255, kHsvMinValue, 255};

}  // namespace

std::string_view to_string(ColourMethod method) {
  switch (method) {
    case ColourMethod::kThesisRgb:
      return "thesis_rgb";
    case ColourMethod::kHsv:
      return "hsv";
  }
  return "unknown";
}

std::optional<ColourMethod> parse_colour_method(std::string_view text) {
  if (text == "thesis_rgb") {
    return ColourMethod::kThesisRgb;
  }
  if (text == "hsv") {
    return ColourMethod::kHsv;
  }
  return std::nullopt;
}

std::optional<RgbBounds> thesis_rgb_preset(std::string_view name) {
  if (name == "blue") {
    return kThesisBlue;
  }
  if (name == "green") {
    return kThesisGreen;
  }
  return std::nullopt;
}

std::optional<HsvBounds> hsv_preset(std::string_view name) {
  if (name == "blue") {
    return kHsvBlue;
  }
  if (name == "green") {
    return kHsvGreen;
  }
  if (name == "red") {
    return kHsvRed;
  }
  if (name == "yellow") {
    return kHsvYellow;
  }
  return std::nullopt;
}

ColourClass preset_colour_class(std::string_view name, ColourMethod method) {
  ColourClass out;
  out.name = std::string(name);
  out.method = method;
  const auto rgb = thesis_rgb_preset(name);
  const auto hsv = hsv_preset(name);
  if ((method == ColourMethod::kThesisRgb && !rgb) || (method == ColourMethod::kHsv && !hsv)) {
    throw std::invalid_argument("no " + std::string(to_string(method)) + " preset for colour '" +
                                std::string(name) + "' (presets: thesis_rgb blue, green; hsv blue, "
                                "green, red, yellow)");
  }
  if (rgb) {
    out.rgb = *rgb;
  }
  if (hsv) {
    out.hsv = *hsv;
  }
  return out;
}

std::vector<ColourClass> thesis_colour_classes() {
  return {preset_colour_class("blue", ColourMethod::kThesisRgb),
          preset_colour_class("green", ColourMethod::kThesisRgb)};
}

}  // namespace picket::robot
