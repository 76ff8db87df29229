// the thesis's Fig. 18-19 loops, generalised: one tight pass per colour class
#include "picket/robot/colour_segmenter.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace picket::robot {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
constexpr std::uint8_t kMaskOn = 255;
constexpr std::uint8_t kMaskOff = 0;

// what one pass gathers for one class
struct Accumulator {
  int left{0};
  int right{0};
  long sum_x{0};
  long sum_y{0};
  int min_x{0};
  int min_y{0};
  int max_x{-1};
  int max_y{-1};
  unsigned min_depth_mm{0};  // 0 = no reading seen yet
};

// One pass over a 3-channel image (RGB or HSV) for one class. Everything the loop reads per pixel
// lives in locals or in `match`'s copy of the bounds, so the byte writes to the mask cannot force
// them to be reloaded.
template <typename Match>
Accumulator accumulate(const cv::Mat& image, const std::uint16_t* depth_mm, int half_width,
                       cv::Mat* mask, Match match) {
  const int width = image.cols;
  const int height = image.rows;
  int left = 0;
  int right = 0;
  long sum_x = 0;
  long sum_y = 0;
  int min_x = width;
  int min_y = height;
  int max_x = -1;
  int max_y = -1;
  unsigned min_depth = 0;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    const std::uint16_t* depth_row =
        depth_mm != nullptr ? depth_mm + static_cast<std::ptrdiff_t>(y) * width : nullptr;
    std::uint8_t* mask_row = mask != nullptr ? mask->ptr<std::uint8_t>(y) : nullptr;
    int row_count = 0;
    for (int x = 0; x < width; ++x) {
      const bool hit = match(row + 3 * x);
      if (mask_row != nullptr) {
        mask_row[x] = hit ? kMaskOn : kMaskOff;
      }
      if (!hit) {
        continue;
      }
      // thesis line 155: `image_half_width = image_width / 2` splits the halves
      if (x < half_width) {
        ++left;
      } else {
        ++right;
      }
      ++row_count;
      sum_x += x;
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
      // thesis lines 180-183: the nearest depth over the class's pixels; 0 (no reading) skipped
      if (depth_row != nullptr) {
        const unsigned depth = depth_row[x];
        if (depth != 0 && (min_depth == 0 || depth < min_depth)) {
          min_depth = depth;
        }
      }
    }
    if (row_count > 0) {
      sum_y += static_cast<long>(row_count) * y;
      min_y = std::min(min_y, y);
      max_y = y;
    }
  }
  return Accumulator{left, right, sum_x, sum_y, min_x, min_y, max_x, max_y, min_depth};
}

void clear(ColourSighting& s, const std::string& name) {
  s.name = name;
  s.pixels_left = 0;
  s.pixels_right = 0;
  s.centroid_x_px = 0.0;
  s.centroid_y_px = 0.0;
  s.box = PixelBox{};
  s.distance_m.reset();
}

}  // namespace

ColourSegmenter::ColourSegmenter(std::vector<ColourClass> classes, bool produce_masks)
    : classes_(std::move(classes)), produce_masks_(produce_masks), masks_(classes_.size()) {
  needs_hsv_ = std::any_of(classes_.begin(), classes_.end(), [](const ColourClass& c) {
    return c.method == ColourMethod::kHsv;
  });
}

bool ColourSegmenter::segment(const ImageView& image, std::vector<ColourSighting>& out) {
  out.resize(classes_.size());
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    clear(out[c], classes_[c].name);
  }
  if (!image.valid()) {
    for (cv::Mat& mask : masks_) {
      mask.release();
    }
    return false;
  }
  const int width = image.width_px;
  const int height = image.height_px;
  // a header over the caller's buffer: no copy, and nothing here writes through it
  const cv::Mat rgb(height, width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb));
  if (needs_hsv_) {
    cv::cvtColor(rgb, hsv_, cv::COLOR_RGB2HSV);  // once per frame, H in 0..180
  }
  const int half_width = width / 2;

  for (std::size_t c = 0; c < classes_.size(); ++c) {
    const ColourClass& colour = classes_[c];
    cv::Mat* mask = nullptr;
    if (produce_masks_) {
      masks_[c].create(height, width, CV_8UC1);
      mask = &masks_[c];
    }
    Accumulator a;
    if (colour.method == ColourMethod::kThesisRgb) {
      const RgbBounds bounds = colour.rgb;
      a = accumulate(rgb, image.depth_mm, half_width, mask, [bounds](const std::uint8_t* p) {
        return bounds.contains(p[0], p[1], p[2]);
      });
    } else {
      const HsvBounds bounds = colour.hsv;
      a = accumulate(hsv_, image.depth_mm, half_width, mask, [bounds](const std::uint8_t* p) {
        return bounds.contains(p[0], p[1], p[2]);
      });
    }

    ColourSighting& s = out[c];
    s.pixels_left = a.left;
    s.pixels_right = a.right;
    const int total = a.left + a.right;
    if (total == 0) {
      continue;
    }
    s.centroid_x_px = static_cast<double>(a.sum_x) / total;
    s.centroid_y_px = static_cast<double>(a.sum_y) / total;
    s.box = PixelBox{a.min_x, a.min_y, a.max_x - a.min_x + 1, a.max_y - a.min_y + 1};
    if (a.min_depth_mm != 0) {
      s.distance_m = a.min_depth_mm / kMillimetresPerMetre;
    }
  }
  return true;
}

}  // namespace picket::robot
