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
