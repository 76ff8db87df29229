// the thesis's main loop (its Fig. 11-13, code Fig. 16-20): navigation when an obstacle is near,
// otherwise segmentation, probability of danger and pixel-balance following
#pragma once

#include "picket/robot/colour_segmenter.hpp"
#include "picket/robot/danger_selector.hpp"
#include "picket/robot/policy.hpp"

namespace picket::robot {

// Obstacle mode and pursuit exclude each other, as in the thesis: the image is only looked at
// when every raw sonar value is below 700, and following then corrects navigation's wheel speeds.
class ThesisPolicy final : public Policy {
 public:
  // throws PolicyConfigError for a bad config
  explicit ThesisPolicy(const PolicyConfig& config);

  std::string_view name() const override { return "thesis"; }
  Decision decide(const SonarScan& sonar, const ImageView& image) override;
  std::span<const cv::Mat> masks() const override { return segmenter_.masks(); }
  std::span<const ColourClass> mask_classes() const override { return segmenter_.classes(); }
  Segmentation segment(const ImageView& image) const override;  // policy_segment.cpp
  std::uint64_t bad_frames() const override { return bad_frames_; }
  // the validated configuration
  const PolicyConfig& config() const { return config_; }

 private:
  PolicyConfig config_;
  ColourSegmenter segmenter_;
  DangerSelector selector_;
  std::uint64_t bad_frames_{0};
};

}  // namespace picket::robot
