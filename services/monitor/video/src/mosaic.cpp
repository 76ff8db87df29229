#include "picket/monitor/mosaic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

#include <opencv2/imgproc.hpp>

#include "picket/monitor/top_down.hpp"

namespace picket::monitor {
namespace {

// chromaticity (r, g, b) / (r + g + b) within this L1 distance of an intruder's paint is a match;
// chromaticity does not change when a white light dims, so the mask survives shading
constexpr double kMaxChromaDistance = 0.25;
// darker pixels (sum of channels) have no reliable chromaticity
constexpr int kMinBrightness = 60;
// greyer pixels (max - min channel) are walls and floor, not paint
constexpr int kMinSaturation = 40;
const cv::Scalar kTileEmpty{70, 70, 70};
const cv::Scalar kLabel{255, 255, 255};

std::array<double, 3> chroma(int r, int g, int b) {
  const double sum = std::max(r + g + b, 1);
  return {r / sum, g / sum, b / sum};
}

void label(cv::Mat& tile, const std::string& text) {
  cv::putText(tile, text, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(tile, text, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kLabel, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat intruder_mask(const CameraImage& image, const std::vector<scenario::Intruder>& intruders) {
  cv::Mat mask(std::max(image.height_px, 1), std::max(image.width_px, 1), CV_8UC3, cv::Scalar(0, 0, 0));
  const std::size_t expected = static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px) * 3;
  if (image.width_px <= 0 || image.height_px <= 0 || image.rgb.size() < expected) return mask;
  std::vector<std::array<double, 3>> paints;
  for (const auto& i : intruders) paints.push_back(chroma(i.color.r, i.color.g, i.color.b));
  for (int y = 0; y < image.height_px; ++y) {
    const std::uint8_t* row = image.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width_px) * 3;
    auto* out = mask.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.width_px; ++x) {
      const int r = row[3 * x];
      const int g = row[3 * x + 1];
      const int b = row[3 * x + 2];
      if (r + g + b < kMinBrightness || std::max({r, g, b}) - std::min({r, g, b}) < kMinSaturation) continue;
      const auto c = chroma(r, g, b);
      double best = kMaxChromaDistance;
      int match = -1;
      for (std::size_t k = 0; k < paints.size(); ++k) {
        const double d = std::abs(c[0] - paints[k][0]) + std::abs(c[1] - paints[k][1]) + std::abs(c[2] - paints[k][2]);
        if (d < best) {
          best = d;
          match = static_cast<int>(k);
        }
      }
      if (match >= 0) {
        const auto& paint = intruders[static_cast<std::size_t>(match)].color;
        out[x] = cv::Vec3b(paint.b, paint.g, paint.r);
      }
    }
  }
  return mask;
}

void draw_mosaic(cv::Mat& strip, const std::map<std::uint32_t, CameraImage>& images,
                 const std::vector<scenario::Intruder>& intruders) {
  strip.setTo(cv::Scalar(30, 30, 30));
  if (images.empty()) {
    label(strip, "no camera images");
    return;
  }
  // two tiles (image, mask) per robot, 4:3, as wide as the strip allows
  const int count = static_cast<int>(images.size());
  const int tile_w = std::min(strip.cols / (2 * count), strip.rows * 4 / 3);
  const int tile_h = tile_w * 3 / 4;
  if (tile_w < 8 || tile_h < 6) return;
  int x = (strip.cols - 2 * count * tile_w) / 2;
  const int y = (strip.rows - tile_h) / 2;
  for (const auto& [id, image] : images) {
    cv::Mat cam_tile = strip(cv::Rect(x, y, tile_w, tile_h));
    cv::Mat mask_tile = strip(cv::Rect(x + tile_w, y, tile_w, tile_h));
    const std::size_t expected = static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px) * 3;
    if (image.width_px > 0 && image.height_px > 0 && image.rgb.size() >= expected) {
      const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      cv::resize(bgr, cam_tile, cam_tile.size(), 0, 0, cv::INTER_AREA);
      cv::resize(intruder_mask(image, intruders), mask_tile, mask_tile.size(), 0, 0, cv::INTER_NEAREST);
    } else {
      cam_tile.setTo(kTileEmpty);
      mask_tile.setTo(kTileEmpty);
    }
    label(cam_tile, "robot " + std::to_string(id));
    label(mask_tile, "mask " + std::to_string(id));
    cv::rectangle(strip, cv::Rect(x, y, 2 * tile_w, tile_h), {0, 0, 0}, 1);
    x += 2 * tile_w;
  }
}

}  // namespace picket::monitor
