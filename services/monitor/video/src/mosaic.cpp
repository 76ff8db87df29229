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

const cv::Scalar kTileEmpty{70, 70, 70};
const cv::Scalar kLabel{255, 255, 255};

// the narrowest tile still worth drawing (a label's first characters, a readable mask)
constexpr int kMinTileWidth = 32;

void label(cv::Mat& tile, const std::string& text, int baseline_y = 14) {
  cv::putText(tile, text, {4, baseline_y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(tile, text, {4, baseline_y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kLabel, 1, cv::LINE_AA);
}

// two tiles (image, mask) per robot, 4:3, as wide as the strip allows
int tile_width(cv::Size strip, std::size_t robots) {
  if (robots == 0) return 0;
  return std::min(strip.width / (2 * static_cast<int>(std::min<std::size_t>(robots, 1 << 20))), strip.height * 4 / 3);
}

}  // namespace

bool mosaic_fits(cv::Size strip, std::size_t robots) { return tile_width(strip, robots) >= kMinTileWidth; }

void draw_mosaic(cv::Mat& strip, const std::map<std::uint32_t, CameraImage>& images,
                 const std::map<std::uint32_t, cv::Mat>& masks, const std::string& mask_label) {
  strip.setTo(cv::Scalar(30, 30, 30));
  if (images.empty()) {
    label(strip, "no camera images");
    return;
  }
  if (!mosaic_fits(strip.size(), images.size())) {
    label(strip, std::to_string(images.size()) + " robots: too many for camera and mask tiles");
    return;
  }
  const int count = static_cast<int>(images.size());
  const int tile_w = tile_width(strip.size(), images.size());
  const int tile_h = tile_w * 3 / 4;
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
      const auto m = masks.find(id);
      if (m != masks.end() && !m->second.empty() && m->second.type() == CV_8UC3) {
        cv::resize(m->second, mask_tile, mask_tile.size(), 0, 0, cv::INTER_NEAREST);
      } else {
        mask_tile.setTo(kTileEmpty);
      }
    } else {
      cam_tile.setTo(kTileEmpty);
      mask_tile.setTo(kTileEmpty);
    }
    label(cam_tile, "robot " + std::to_string(id));
    label(mask_tile, "mask " + std::to_string(id));
    if (!mask_label.empty()) label(mask_tile, mask_label, tile_h - 5);  // which policy and config made it
    cv::rectangle(strip, cv::Rect(x, y, 2 * tile_w, tile_h), {0, 0, 0}, 1);
    x += 2 * tile_w;
  }
}

}  // namespace picket::monitor
