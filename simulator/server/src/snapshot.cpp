// --snapshot: one robot's view as PNG files a person can look at
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <stdexcept>

#include "picket/sim/sensors.hpp"
#include "picket/sim/sim_server.hpp"
#include "picket/sim/world.hpp"

namespace picket::sim {

std::vector<std::string> write_snapshot(const scenario::Scenario& scenario, std::uint32_t robot_id,
                                        double at_time_s, const std::string& out_dir) {
  if (!scenario::find_robot(scenario, robot_id)) {
    throw std::invalid_argument("--snapshot " + std::to_string(robot_id) + ": the scenario '" + scenario.name +
                                "' has no robot with that id");
  }
  World world(scenario);
  for (const auto& r : scenario.robots) world.add_robot(r.id, r.start);
  while (world.time_s() < at_time_s) world.step();
  CameraRig camera(world);
  camera.update_scene();
  const CameraView& view = camera.render(robot_id);
  std::filesystem::create_directories(out_dir);
  const int w = view.frame.width_px, h = view.frame.height_px;
  cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(view.frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat depth(h, w, CV_16UC1, const_cast<std::uint16_t*>(view.frame.depth_mm.data()));
  const std::string base = out_dir + "/robot" + std::to_string(robot_id);
  std::vector<std::string> files{base + "_color.png", base + "_depth_mm.png", base + "_depth_view.png"};
  // a depth picture a person can read: near is bright, no reading is black
  cv::Mat view8(h, w, CV_8UC1);
  for (int i = 0; i < w * h; ++i) {
    const std::uint16_t d = view.frame.depth_mm[static_cast<std::size_t>(i)];
    const double max_mm = scenario.camera.max_range_m * 1000.0;
    view8.data[i] = d == 0 ? 0 : static_cast<std::uint8_t>(255.0 * (1.0 - 0.8 * d / max_mm));
  }
  if (!cv::imwrite(files[0], bgr) || !cv::imwrite(files[1], depth) || !cv::imwrite(files[2], view8)) {
    throw std::runtime_error("could not write PNG files into " + out_dir);
  }
  return files;
}

}  // namespace picket::sim
