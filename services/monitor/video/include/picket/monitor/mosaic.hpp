// the camera strip under the top-down view: each robot's camera image and its segmentation mask
// (the thesis's Fig. 27)
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>


namespace picket::monitor {

// one robot's newest camera image
struct CameraImage {
  std::uint64_t frame{0};           // sensor frame
  int width_px{0};                  // columns
  int height_px{0};                 // rows
  std::vector<std::uint8_t> rgb;    // width*height*3, R G B, row 0 at the top
};

// Draws, left to right, each robot's camera image and its mask (`masks`: BGR images, e.g. from RobotMasks)
// into `strip` (a canvas region), labelled with the robot id (and each mask tile with `mask_label`, what
// made it); robots without an image or mask get a grey tile. Too many robots for legible tiles
// (mosaic_fits) draws a line saying so instead.
void draw_mosaic(cv::Mat& strip, const std::map<std::uint32_t, CameraImage>& images,
                 const std::map<std::uint32_t, cv::Mat>& masks, const std::string& mask_label = "");

// Whether `robots` robots' tiles fit a strip of `strip` pixels legibly (so their images and masks are
// worth reading and computing at all).
bool mosaic_fits(cv::Size strip, std::size_t robots);

}  // namespace picket::monitor
