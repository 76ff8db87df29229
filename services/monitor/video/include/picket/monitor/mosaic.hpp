// the camera strip under the top-down view: each robot's camera image and its segmentation mask
// (the thesis's Fig. 27)
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <opencv2/core.hpp>

#include "picket/scenario/scenario.hpp"

namespace picket::monitor {

// one robot's newest camera image
struct CameraImage {
  std::uint64_t frame{0};           // sensor frame
  int width_px{0};                  // columns
  int height_px{0};                 // rows
  std::vector<std::uint8_t> rgb;    // width*height*3, R G B, row 0 at the top
};

// Marks pixels whose chromaticity is close to one intruder's painted colour (a lighting-tolerant
// colour threshold); returns a BGR image, each match painted in its intruder's colour, black elsewhere.
cv::Mat intruder_mask(const CameraImage& image, const std::vector<scenario::Intruder>& intruders);

// Draws, left to right, each robot's camera image and its mask into `strip` (a canvas region),
// labelled with the robot id; robots without an image get a grey tile.
void draw_mosaic(cv::Mat& strip, const std::map<std::uint32_t, CameraImage>& images,
                 const std::vector<scenario::Intruder>& intruders);

}  // namespace picket::monitor
