// the thesis's Algorithm 2: colour segmentation of the camera image into per-intruder sightings,
// split into a left and a right half, with each intruder's nearest depth (its 3.4, Fig. 18-19)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "picket/robot/colour_class.hpp"
#include "picket/robot/image_view.hpp"

namespace picket::robot {

// an axis-aligned pixel rectangle, inclusive of its first row and column
struct PixelBox {
  int x{0};       // leftmost column
  int y{0};       // top row
  int width{0};   // columns
  int height{0};  // rows
};

// what one colour class found in one frame
struct ColourSighting {
  std::string name;                 // the colour class (intruder) name
  int pixels_left{0};               // matching pixels with column < width / 2
  int pixels_right{0};              // matching pixels with column >= width / 2
  double centroid_x_px{0.0};        // mean column of the matching pixels (0 if none)
  double centroid_y_px{0.0};        // mean row of the matching pixels (0 if none)
  PixelBox box;                     // bounding box of the matching pixels (empty if none)
  std::optional<double> distance_m; // smallest non-zero depth over the matching pixels

  // all matching pixels
  int total_pixels() const { return pixels_left + pixels_right; }
  // true when at least one pixel matched
  bool visible() const { return total_pixels() > 0; }
};

// what to look for and what to output
struct PerceptionConfig {
  std::vector<ColourClass> colour_classes{thesis_colour_classes()};  // one per intruder, in order
  bool produce_masks{false};  // also write a binary mask per class (for the monitor's mosaic)
};

// Segments frames for a fixed list of colour classes, reusing its buffers from frame to frame.
class ColourSegmenter {
 public:
  // segments for config.colour_classes, with masks if config.produce_masks
  explicit ColourSegmenter(const PerceptionConfig& config)
      : ColourSegmenter(config.colour_classes, config.produce_masks) {}
  // `produce_masks`: also write one binary CV_8U mask (255 = match) per class for the monitor
  explicit ColourSegmenter(std::vector<ColourClass> classes, bool produce_masks = false);

  // Fills `out` with one sighting per class (in class order); returns false, with every sighting
  // empty, when the view is unusable. Never throws on a bad frame; the view is never written.
  bool segment(const ImageView& image, std::vector<ColourSighting>& out);

  // the classes, in the order of the sightings
  const std::vector<ColourClass>& classes() const { return classes_; }
  // one mask per class from the last segment() call (empty Mats unless masks were asked for)
  const std::vector<cv::Mat>& masks() const { return masks_; }

 private:
  std::vector<ColourClass> classes_;
  bool produce_masks_{false};
  bool needs_hsv_{false};
  cv::Mat hsv_;
  std::vector<cv::Mat> masks_;
};

}  // namespace picket::robot
