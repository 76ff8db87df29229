// lighting robustness: the calibrated HSV classes under dim, bright and tinted light, and the
// thesis's RGB thresholds failing under dim light (its documented weakness, SEED.md Algorithm 2)
#include <catch2/catch.hpp>

#include "picket/robot/colour_segmenter.hpp"
#include "picket/robot/lighting_model.hpp"

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

using test::kBluePaint;
using test::kFloorGrey;
using test::kGreenPaint;
using test::kObstacleBrown;
using test::kRedPaint;
using test::kWallBeige;
using test::TestFrame;

constexpr LightColour kWhite{1.0, 1.0, 1.0};
constexpr LightColour kWarm{1.0, 0.8, 0.6};
constexpr LightColour kCool{0.6, 0.8, 1.0};
constexpr LightColour kTungsten{1.0, 0.7, 0.4};
// the renderer's default light (render::Light): ambient 0.45, directional 0.65
constexpr double kDefaultAmbient = 0.45;
constexpr double kDefaultDirectional = 0.65;
constexpr int kBlob = 12;

// one lighting condition: the default light scaled by `brightness`, a face at `lambert` to it
struct Lighting {
  double brightness{1.0};
  double lambert{1.0};
  LightColour colour{kWhite};
  Rgb8 lit(const Rgb8& albedo) const {
    return shade(albedo, kDefaultAmbient * brightness, colour,
                 kDefaultDirectional * brightness * lambert);
  }
};

// walls, obstacles and floor in three bands, with a blue, a green and a red blob in front
TestFrame scene(const Lighting& light) {
  TestFrame frame(64, 48);
  frame.fill(0, 0, 64, 16, light.lit(kWallBeige), 6000);
  frame.fill(0, 16, 64, 16, light.lit(kObstacleBrown), 4000);
  frame.fill(0, 32, 64, 16, light.lit(kFloorGrey), 2000);
  frame.fill(4, 18, kBlob, kBlob, light.lit(kBluePaint), 3000);
  frame.fill(26, 18, kBlob, kBlob, light.lit(kGreenPaint), 3000);
  frame.fill(48, 18, kBlob, kBlob, light.lit(kRedPaint), 3000);
  return frame;
}

std::vector<ColourSighting> segment(const TestFrame& frame, std::vector<ColourClass> classes) {
  ColourSegmenter seg(std::move(classes));
  std::vector<ColourSighting> out;
  REQUIRE(seg.segment(frame.view(), out));
  return out;
}

std::vector<ColourClass> hsv_classes() {
  return {preset_colour_class("blue", ColourMethod::kHsv),
          preset_colour_class("green", ColourMethod::kHsv),
          preset_colour_class("red", ColourMethod::kHsv)};
}

void check_hsv_finds_exactly_the_blobs(const Lighting& light) {
  INFO("brightness " << light.brightness << " lambert " << light.lambert << " light "
                     << light.colour[0] << "," << light.colour[1] << "," << light.colour[2]);
  const auto out = segment(scene(light), hsv_classes());
  for (const ColourSighting& s : out) {
    INFO(s.name);
    CHECK(s.total_pixels() == kBlob * kBlob);  // the whole blob and not one wall/floor pixel
    CHECK(s.box.width == kBlob);
  }
}

TEST_CASE("shade() is albedo * (ambient + k * light), rounded and clamped", "[perception]") {
  CHECK(shade({100, 100, 100}, 0.5, kWhite, 0.5) == Rgb8{100, 100, 100});
  CHECK(shade({200, 20, 0}, 1.0, kWhite, 1.0) == Rgb8{255, 40, 0});
  CHECK(shade({100, 100, 100}, 0.0, kWarm, 1.0) == Rgb8{100, 80, 60});
  CHECK(shade({10, 10, 10}, 0.25, kWhite, 0.0) == Rgb8{3, 3, 3});
}

TEST_CASE("HSV classes hold from 25 % to 200 % brightness, lit and shadowed faces",
          "[perception][lighting]") {
  for (double brightness : {0.25, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0}) {
    for (double lambert : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      check_hsv_finds_exactly_the_blobs(Lighting{brightness, lambert, kWhite});
    }
  }
}

TEST_CASE("HSV classes hold under tinted light", "[perception][lighting]") {
  for (const LightColour& tint : {kWarm, kCool, kTungsten}) {
    for (double brightness : {0.5, 1.0, 2.0}) {
      for (double lambert : {0.0, 0.5, 1.0}) {
        check_hsv_finds_exactly_the_blobs(Lighting{brightness, lambert, tint});
      }
    }
  }
}

TEST_CASE("HSV classes never match grey or tinted-grey surfaces", "[perception][lighting]") {
  for (const LightColour& tint : {kWhite, kWarm, kCool, kTungsten}) {
    for (double brightness : {0.25, 1.0, 2.0}) {
      const Lighting light{brightness, 1.0, tint};
      TestFrame frame(32, 32);
      frame.fill(0, 0, 32, 8, light.lit(kWallBeige), 5000);
      frame.fill(0, 8, 32, 8, light.lit(kObstacleBrown), 5000);
      frame.fill(0, 16, 32, 8, light.lit(kFloorGrey), 5000);
      frame.fill(0, 24, 32, 8, light.lit({230, 230, 230}), 5000);
      for (const ColourSighting& s : segment(frame, hsv_classes())) {
        INFO(s.name << " brightness " << brightness);
        CHECK_FALSE(s.visible());
      }
    }
  }
}

TEST_CASE("thesis RGB works in full light but fails under dim light", "[perception][lighting]") {
  // the lit face in the default light (factor 1.1): blue b = 253, green g = 231: both found
  {
    const auto out = segment(scene(Lighting{1.0, 1.0, kWhite}), thesis_colour_classes());
    CHECK(out[0].total_pixels() == kBlob * kBlob);
    CHECK(out[1].total_pixels() == kBlob * kBlob);
  }
  // dimmed to 50 % or 25 % (factor <= 0.55): blue b <= 127 < 130, green g <= 116 < 161: lost,
  // while the HSV classes still find every pixel (the case above)
  for (double brightness : {0.25, 0.5}) {
    for (double lambert : {0.0, 0.5, 1.0}) {
      INFO("brightness " << brightness << " lambert " << lambert);
      const Lighting dim{brightness, lambert, kWhite};
      const auto thesis = segment(scene(dim), thesis_colour_classes());
      CHECK_FALSE(thesis[0].visible());
      CHECK_FALSE(thesis[1].visible());
      const auto hsv = segment(scene(dim), hsv_classes());
      CHECK(hsv[0].total_pixels() == kBlob * kBlob);
      CHECK(hsv[1].total_pixels() == kBlob * kBlob);
    }
  }
  // even at full brightness a face in shadow (ambient only, 0.45) loses blue: b = 104 < 130
  const auto shadow = segment(scene(Lighting{1.0, 0.0, kWhite}), thesis_colour_classes());
  CHECK_FALSE(shadow[0].visible());
}

}  // namespace
}  // namespace picket::robot
