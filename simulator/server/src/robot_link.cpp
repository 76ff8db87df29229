#include "robot_link.hpp"

#include "wire_convert.hpp"

namespace picket::sim {

void RobotLink::send_sonar(const picket_msg_SonarScan& scan) {
  ledger.on_published(scan.frame, dds_time());
  sonar.write(scan);
}

void RobotLink::send_rgbd(std::uint64_t frame, std::int64_t sim_time_ns, const picket_msg_CameraIntrinsics& intrinsics,
                          std::span<const std::uint8_t> rgb, std::span<const std::uint16_t> depth_mm) {
  rgbd.write(to_rgbd_sample(robot_id, frame, sim_time_ns, intrinsics, rgb, depth_mm));
}

void RobotLink::send_or_hold(const picket_msg_SonarScan& scan, const picket_msg_CameraIntrinsics& intrinsics,
                             const render::Frame* image, double latency_ms) {
  if (latency_ms <= 0.0) {
    if (image != nullptr) send_rgbd(scan.frame, scan.sim_time_ns, intrinsics, image->rgb, image->depth_mm);
    send_sonar(scan);
    return;
  }
  DelayedFrame d;
  d.due = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double, std::milli>(latency_ms));
  d.sonar = scan;
  d.frame = scan.frame;
  d.sim_time_ns = scan.sim_time_ns;
  if (image != nullptr) {
    d.has_rgbd = true;
    d.intrinsics = intrinsics;
    d.rgb = image->rgb;
    d.depth_mm = image->depth_mm;
  }
  delayed.push_back(std::move(d));
}

std::optional<std::chrono::steady_clock::time_point> RobotLink::send_due(std::chrono::steady_clock::time_point now) {
  while (!delayed.empty() && delayed.front().due <= now) {
    const DelayedFrame& d = delayed.front();
    if (d.has_rgbd) send_rgbd(d.frame, d.sim_time_ns, d.intrinsics, d.rgb, d.depth_mm);
    send_sonar(d.sonar);
    delayed.pop_front();
  }
  if (delayed.empty()) return std::nullopt;
  return delayed.front().due;
}

}  // namespace picket::sim
