#include "picket/monitor/robot_masks.hpp"

#include <algorithm>
#include <functional>
#include <utility>

namespace picket::monitor {
namespace {

// BGR colours for classes no intruder of the scenario is named after
cv::Scalar colour_of_name(const std::string& name) {
  if (name == "blue") return {230, 40, 20};
  if (name == "green") return {40, 210, 20};
  if (name == "yellow") return {20, 220, 230};
  if (name == "red") return {20, 20, 220};
  if (name == "orange") return {0, 140, 255};
  if (name == "purple" || name == "magenta") return {200, 40, 200};
  if (name == "cyan") return {230, 220, 20};
  const auto h = std::hash<std::string>{}(name);  // a stable colour of its own, never black
  return {static_cast<double>(80 + h % 176), static_cast<double>(80 + (h >> 8) % 176),
          static_cast<double>(80 + (h >> 16) % 176)};
}

}  // namespace

RobotMasks::RobotMasks(const std::string& policy, robot::PolicyConfig config,
                       const std::vector<scenario::Intruder>& intruders, std::string config_name)
    : policy_name_(policy), config_name_(std::move(config_name)), intruders_(intruders) {
  policy_ = robot::make_policy(policy, config);
}

cv::Mat RobotMasks::mask(const CameraImage& image) {
  cv::Mat out(std::max(image.height_px, 1), std::max(image.width_px, 1), CV_8UC3, cv::Scalar(0, 0, 0));
  const std::size_t expected = static_cast<std::size_t>(std::max(image.width_px, 0)) *
                               static_cast<std::size_t>(std::max(image.height_px, 0)) * 3;
  if (image.width_px <= 0 || image.height_px <= 0 || image.rgb.size() < expected) return out;
  robot::ImageView view;
  view.width_px = image.width_px;
  view.height_px = image.height_px;
  view.rgb = image.rgb.data();
  const robot::Segmentation seg = policy_->segment(view);  // the perception alone: no decision
  if (!seg.image_valid) return out;
  const auto& masks = seg.masks;
  const auto& classes = seg.classes;
  for (std::size_t k = 0; k < masks.size() && k < classes.size(); ++k) {
    const cv::Mat& m = masks[k];
    if (m.empty() || m.rows != out.rows || m.cols != out.cols || m.type() != CV_8U) continue;
    cv::Scalar colour = colour_of_name(classes[k].name);
    for (const auto& i : intruders_) {
      if (i.name == classes[k].name) colour = cv::Scalar(i.color.b, i.color.g, i.color.r);
    }
    out.setTo(colour, m);
  }
  return out;
}

std::string RobotMasks::note() const {
  std::string classes;
  for (const auto& c : policy_->mask_classes()) classes += (classes.empty() ? "" : ", ") + c.name;
  return "the robots' own segmentation (policy '" + policy_name_ + "', " + config_name_ + ", classes " + classes +
         ") of each camera image the monitor received, without the rest of the decision";
}

}  // namespace picket::monitor
