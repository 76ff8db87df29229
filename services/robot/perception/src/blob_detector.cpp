// HSV (or RGB) masks per class, 8-connected components, per-blob statistics and depth percentile
#include "picket/robot/blob_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace picket::robot {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
constexpr std::uint8_t kMaskOn = 255;

// writes the class's binary mask of `image` (RGB for thesis classes, HSV for HSV classes)
void class_mask(const ColourClass& colour, const cv::Mat& rgb, const cv::Mat& hsv, cv::Mat& mask) {
  mask.create(rgb.rows, rgb.cols, CV_8UC1);
  const cv::Mat& source = colour.method == ColourMethod::kHsv ? hsv : rgb;
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* row = source.ptr<std::uint8_t>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    if (colour.method == ColourMethod::kHsv) {
      const HsvBounds b = colour.hsv;
      for (int x = 0; x < rgb.cols; ++x) out[x] = b.contains(row[3 * x], row[3 * x + 1], row[3 * x + 2]) ? kMaskOn : 0;
    } else {
      const RgbBounds b = colour.rgb;
      for (int x = 0; x < rgb.cols; ++x) out[x] = b.contains(row[3 * x], row[3 * x + 1], row[3 * x + 2]) ? kMaskOn : 0;
    }
  }
}

}  // namespace

BlobDetector::BlobDetector(std::vector<ColourClass> classes, BlobDetectorConfig config)
    : classes_(std::move(classes)), config_(config), masks_(classes_.size()) {}

bool BlobDetector::detect(const ImageView& image, std::vector<ColourSighting>& out) {
  out.clear();
  if (!image.valid()) {
    for (cv::Mat& m : masks_) m.release();
    return false;
  }
  const int width = image.width_px;
  const int height = image.height_px;
  // a header over the caller's buffer: nothing here writes through it
  const cv::Mat rgb(height, width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb));
  const bool needs_hsv = std::any_of(classes_.begin(), classes_.end(),
                                     [](const ColourClass& c) { return c.method == ColourMethod::kHsv; });
  if (needs_hsv) cv::cvtColor(rgb, hsv_, cv::COLOR_RGB2HSV);
  const double scale = static_cast<double>(image.pixel_count()) / config_.reference_pixels;
  const int min_pixels = std::max(1, static_cast<int>(std::lround(config_.min_blob_pixels * scale)));
  const int half_width = width / 2;

  for (std::size_t c = 0; c < classes_.size(); ++c) {
    class_mask(classes_[c], rgb, hsv_, mask_);
    if (config_.produce_masks) mask_.copyTo(masks_[c]);
    const int labels = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);
    if (labels <= 1) continue;
    // per label: pixels left/right of the middle and its depth readings
    if (depths_.size() < static_cast<std::size_t>(labels)) depths_.resize(static_cast<std::size_t>(labels));
    std::vector<int> left(static_cast<std::size_t>(labels), 0);
    for (int l = 1; l < labels; ++l) depths_[static_cast<std::size_t>(l)].clear();
    for (int y = 0; y < height; ++y) {
      const int* lab = labels_.ptr<int>(y);
      const std::uint16_t* depth_row = image.depth_mm != nullptr ? image.depth_mm + static_cast<std::ptrdiff_t>(y) * width : nullptr;
      for (int x = 0; x < width; ++x) {
        const int l = lab[x];
        if (l == 0) continue;
        if (x < half_width) ++left[static_cast<std::size_t>(l)];
        if (depth_row != nullptr && depth_row[x] != 0) depths_[static_cast<std::size_t>(l)].push_back(depth_row[x]);
      }
    }
    const std::size_t first = out.size();
    for (int l = 1; l < labels; ++l) {
      const int area = stats_.at<int>(l, cv::CC_STAT_AREA);
      if (area < min_pixels) continue;  // a speck
      ColourSighting s;
      s.name = classes_[c].name;
      s.pixels_left = left[static_cast<std::size_t>(l)];
      s.pixels_right = area - s.pixels_left;
      s.centroid_x_px = centroids_.at<double>(l, 0);
      s.centroid_y_px = centroids_.at<double>(l, 1);
      s.box = PixelBox{stats_.at<int>(l, cv::CC_STAT_LEFT), stats_.at<int>(l, cv::CC_STAT_TOP),
                       stats_.at<int>(l, cv::CC_STAT_WIDTH), stats_.at<int>(l, cv::CC_STAT_HEIGHT)};
      std::vector<unsigned>& d = depths_[static_cast<std::size_t>(l)];
      if (!d.empty()) {
        const auto k = static_cast<std::size_t>(config_.depth_percentile * static_cast<double>(d.size() - 1));
        std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
        s.distance_m = d[k] / kMillimetresPerMetre;
      }
      out.push_back(std::move(s));
    }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
              [](const ColourSighting& a, const ColourSighting& b) { return a.centroid_x_px < b.centroid_x_px; });
  }
  return true;
}

}  // namespace picket::robot
