// the top-down view: arena, walls, obstacles in their colours, robots (oriented) with their 8 sonar
// rays and camera cones, intruders, a line from each robot to the intruder it follows, and text
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include <opencv2/core.hpp>

#include "picket/monitor/run_metrics.hpp"
#include "picket/monitor/truth_frame.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::monitor {

// the Pioneer's sonar ring, so0 (+90 deg, left) .. so7 (-90 deg, right): the one table the sim casts from
using thesis::SonarMount;
using thesis::kPioneerSonars;

// what one frame of the top-down view shows
struct TopDownInput {
  const TruthFrame* truth{nullptr};                            // bodies now (nothing drawn without it)
  std::map<std::uint32_t, std::array<float, 8>> sonar_m;      // newest sonar ranges per robot (+inf: no echo)
  std::map<std::uint32_t, std::string> following;             // robot -> intruder it follows now
  double coverage{kNaN};                                      // coverage so far, for the text
};

// Draws the top-down view of one scenario into a region of a canvas; holds no per-frame state.
class TopDownRenderer {
 public:
  // `area`: the canvas rectangle (pixels) the arena is fitted into, aspect kept.
  TopDownRenderer(const scenario::Scenario& scenario, cv::Rect area);

  // Draws the frame into `canvas` (CV_8UC3, BGR), inside the area given at construction.
  void draw(const TopDownInput& input, cv::Mat& canvas) const;

  // The canvas pixel of a floor point (x east, y north).
  cv::Point to_pixel(double x_m, double y_m) const;
  // Pixels per metre.
  double scale() const { return scale_; }

 private:
  void draw_footprint(cv::Mat& canvas, const Footprint& f, const cv::Scalar& bgr) const;
  void draw_vehicle(cv::Mat& canvas, double x_m, double y_m, double yaw_rad, double length_m, double width_m,
                    const cv::Scalar& fill, const cv::Scalar& edge) const;

  scenario::Scenario scenario_;
  FloorMap floor_;
  cv::Rect area_;
  double scale_{1.0};
  cv::Point origin_;  // pixel of floor (0, size_y)
};

// A scenario colour as OpenCV's BGR.
cv::Scalar to_bgr(const scenario::Color& c);

}  // namespace picket::monitor
