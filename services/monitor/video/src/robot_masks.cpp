#include "picket/monitor/robot_masks.hpp"

#include <algorithm>
#include <functional>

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
                       const std::vector<scenario::Intruder>& intruders)
    : policy_name_(policy), intruders_(intruders) {
  config.perception.produce_masks = true;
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
  robot::SonarScan sonar;  // no echoes, no pose: the decision is thrown away, only the masks are drawn
  sonar.range_m.fill(std::numeric_limits<double>::infinity());
  sonar.frame = image.frame;
  (void)policy_->decide(sonar, view);
  const auto masks = policy_->masks();
  const auto classes = policy_->mask_classes();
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
  return "the robots' own perception (policy '" + policy_name_ + "', classes " + classes +
         ") run on each camera image the monitor received";
}

}  // namespace picket::monitor
