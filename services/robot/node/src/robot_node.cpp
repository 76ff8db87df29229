// the robot's loop: wait for a sonar frame, pair it with the newest RGB-D frame, decide, answer
#include "picket/robot/robot_node.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "picket/wire/participant.hpp"

namespace picket::robot {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kNsPerS = 1e9;

std::uint64_t new_session() {
  std::random_device rd;
  const std::uint64_t s = (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ static_cast<std::uint64_t>(::getpid());
  return s == 0 ? 1 : s;
}
}  // namespace

struct RobotNode::Impl {
  Impl(NodeOptions opt, std::unique_ptr<Policy> pol, wire::ShutdownSignal& stop)
      : options(std::move(opt)),
        policy(std::move(pol)),
        shutdown(stop),
        session(new_session()),
        participant(),
        waitset(participant),
        presence_reader(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
        presence_writer(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
        events(participant, std::string(wire::kSimEventsTopic), wire::Profile::kEvent),
        sonar(participant, wire::sonar_topic(options.robot_id), wire::Profile::kSensor),
        rgbd(participant, wire::rgbd_topic(options.robot_id), wire::Profile::kSensor),
        wheels(participant, wire::wheels_topic(options.robot_id), wire::Profile::kCommand),
        claims(participant, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim) {
    sonar.attach_to(waitset.handle());
    events.attach_to(waitset.handle());
    shutdown.attach(participant.handle(), waitset.handle());
  }

  // another live process already announcing this id? (transient-local presence reaches us on match)
  std::optional<std::uint32_t> live_owner_pid() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.startup_check_s));
    while (Clock::now() < deadline) {
      presence_reader.wait(DDS_MSECS(50));
      auto samples = presence_reader.read();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto& info = samples.info(i);
        if (info.valid_data && info.instance_state == DDS_IST_ALIVE && samples[i].robot_id == options.robot_id &&
            samples[i].session != session) {
          return samples[i].pid;
        }
      }
    }
    return std::nullopt;
  }

  void announce() {
    picket_msg_RobotPresence p{};
    p.robot_id = options.robot_id;
    p.session = session;
    p.pid = static_cast<std::uint32_t>(::getpid());
    p.policy = const_cast<char*>(policy_name.c_str());
    if (options.spawn_pose) {
      p.has_pose = true;
      p.x_m = options.spawn_pose->x_m;
      p.y_m = options.spawn_pose->y_m;
      p.yaw_rad = options.spawn_pose->yaw_rad;
    }
    if (!presence_writer.write(p)) throw std::runtime_error("could not announce on fleet/robots");
  }

  void command(std::uint64_t frame, double left, double right) {
    picket_msg_WheelCommand c{};
    c.robot_id = options.robot_id;
    c.session = session;
    c.answers_frame = frame;
    c.left_rad_s = left;
    c.right_rad_s = right;
    wheels.write(c);
  }

  static picket_msg_ClaimMode wire_mode(Mode m) {
    switch (m) {
      case Mode::kNavigate: return picket_msg_MODE_NAVIGATE;
      case Mode::kPursue: return picket_msg_MODE_PURSUE;
      case Mode::kSearch: return picket_msg_MODE_SEARCH;
      case Mode::kStop: return picket_msg_MODE_STOP;
      case Mode::kEscape: return picket_msg_MODE_ESCAPE;
      case Mode::kFailsafe: return picket_msg_MODE_FAILSAFE;
    }
    return picket_msg_MODE_NAVIGATE;
  }

  void claim(const Decision& d, const SonarScan& scan, float decision_us) {
    constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
    const ImageView view = image_view();
    std::vector<picket_msg_Sighting> seen;
    seen.reserve(d.sightings.size());
    for (const ColourSighting& s : d.sightings) {
      if (!s.visible()) continue;
      picket_msg_Sighting m{};
      m.intruder = const_cast<char*>(s.name.c_str());
      m.pixels_left = static_cast<std::uint32_t>(s.pixels_left);
      m.pixels_right = static_cast<std::uint32_t>(s.pixels_right);
      m.distance_m = s.distance_m ? static_cast<float>(*s.distance_m) : kNaNf;
      m.bearing_rad = static_cast<float>(view.bearing_of_column(s.centroid_x_px));
      seen.push_back(m);
    }
    const std::string target = d.target.value_or("");
    picket_msg_Claim c{};
    c.robot_id = options.robot_id;
    c.session = session;
    c.seq = claims_sent++;
    c.frame = d.frame;
    c.sim_time_ns = static_cast<std::int64_t>(std::llround(d.sim_time_s * kNsPerS));
    c.mode = wire_mode(d.mode);
    c.target = const_cast<char*>(target.c_str());
    c.target_distance_m = d.target_distance_m ? static_cast<float>(*d.target_distance_m) : kNaNf;
    c.target_bearing_rad = d.target_bearing_rad ? static_cast<float>(*d.target_bearing_rad) : kNaNf;
    c.has_pose = scan.has_odom;
    c.x_m = scan.odom_x_m;
    c.y_m = scan.odom_y_m;
    c.yaw_rad = scan.odom_yaw_rad;
    c.sightings = {static_cast<uint32_t>(seen.size()), static_cast<uint32_t>(seen.size()), seen.data(), false};
    c.left_rad_s = d.wheels.left_rad_s;
    c.right_rad_s = d.wheels.right_rad_s;
    c.decision_us = decision_us;
    claims.write(c);
  }

  // events about this process: a refusal ends it
  std::optional<int> check_events() {
    auto samples = events.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const picket_msg_SimEvent& e = samples[i];
      if (e.robot_id != options.robot_id || e.session != session) continue;
      if (e.kind == picket_msg_EVENT_DUPLICATE_REFUSED) {
        spdlog::error("the simulator refused this process: {}", e.detail);
        return kExitDuplicate;
      }
      if (e.kind == picket_msg_EVENT_SPAWN_FAILED) {
        spdlog::error("the simulator could not place robot {}: {}", options.robot_id, e.detail);
        return kExitSpawnFailed;
      }
      if (e.kind == picket_msg_EVENT_SPAWNED || e.kind == picket_msg_EVENT_TAKEN_OVER) {
        spdlog::info("{}", e.detail);
      }
    }
    return std::nullopt;
  }

  // keeps the newest RGB-D frame (its loan is held until a newer one arrives)
  void take_rgbd() {
    auto samples = rgbd.take();
    for (std::size_t i = samples.size(); i-- > 0;) {
      if (!samples.info(i).valid_data) continue;
      if (!has_image || samples[i].frame >= image_frame) {
        image_frame = samples[i].frame;
        image_index = i;
        image = std::move(samples);
        has_image = true;
      }
      break;
    }
  }

  ImageView image_view() const {
    ImageView v;
    if (!has_image) return v;
    const picket_msg_RgbdFrame& f = image[image_index];
    const long n = static_cast<long>(f.intrinsics.width_px) * f.intrinsics.height_px;
    if (f.color._length != static_cast<uint32_t>(n * 3)) return v;
    v.width_px = f.intrinsics.width_px;
    v.height_px = f.intrinsics.height_px;
    v.rgb = f.color._buffer;
    v.depth_mm = f.depth_mm._length == static_cast<uint32_t>(n) ? f.depth_mm._buffer : nullptr;
    v.fx_px = std::isfinite(f.intrinsics.fx_px) && f.intrinsics.fx_px > 0.0F ? f.intrinsics.fx_px : 0.0;
    v.cx_px = std::isfinite(f.intrinsics.cx_px) ? f.intrinsics.cx_px : 0.0;
    return v;
  }

  void on_sonar(const picket_msg_SonarScan& s) {
    SonarScan scan;
    for (std::size_t i = 0; i < kSonarCount; ++i) scan.range_m[i] = s.range_m[i];
    scan.frame = s.frame;
    scan.sim_time_s = static_cast<double>(s.sim_time_ns) / kNsPerS;
    scan.has_odom = s.has_odom && std::isfinite(s.odom_x_m) && std::isfinite(s.odom_y_m) && std::isfinite(s.odom_yaw_rad);
    scan.odom_x_m = s.odom_x_m;
    scan.odom_y_m = s.odom_y_m;
    scan.odom_yaw_rad = s.odom_yaw_rad;
    take_rgbd();
    const auto t0 = Clock::now();
    const Decision d = policy->decide(scan, image_view());
    const float us = static_cast<float>(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    command(s.frame, d.wheels.left_rad_s, d.wheels.right_rad_s);
    claim(d, scan, us);
    ++frames_answered;
    if (d.target != last_target) {
      spdlog::info("frame {}: {} -> {}", s.frame, last_target.value_or("nobody"), d.target.value_or("nobody"));
      last_target = d.target;
    }
  }

  int run() {
    policy_name = std::string(policy->name());
    if (auto pid = live_owner_pid()) {
      spdlog::error("robot {} is already live (driven by pid {}); not starting a second one", options.robot_id,
                    *pid);
      return kExitDuplicate;
    }
    announce();
    spdlog::info("robot {} up: policy {}, session {:016x}", options.robot_id, policy_name, session);
    auto last_frame = Clock::now();
    bool failsafe = false;
    bool ever = false;
    std::uint64_t last_answered = 0;
    while (!shutdown.requested()) {
      waitset.wait(DDS_MSECS(100));
      if (auto code = check_events()) return *code;
      auto samples = sonar.take();
      // act on the newest scan only: an old frame is not worth answering
      for (std::size_t i = samples.size(); i-- > 0;) {
        if (!samples.info(i).valid_data) continue;
        if (ever && samples[i].frame == last_answered) break;
        if (failsafe) {
          spdlog::info("sensor frames are back (frame {}); resuming", samples[i].frame);
          failsafe = false;
        }
        on_sonar(samples[i]);
        last_answered = samples[i].frame;
        ever = true;
        last_frame = Clock::now();
        break;
      }
      const double silent_s = std::chrono::duration<double>(Clock::now() - last_frame).count();
      if (!failsafe && silent_s > options.frame_timeout_s) {
        spdlog::warn("no sensor frame for {:.1f} s: commanding zero and waiting for the simulator", silent_s);
        command(last_answered, 0.0, 0.0);
        failsafe = true;
      }
    }
    // a stopping robot commands zero
    command(last_answered, 0.0, 0.0);
    spdlog::info("stopping on signal {} after {} frames; sent a zero command", shutdown.signal_number(),
                 frames_answered);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return kExitOk;
  }

  NodeOptions options;
  std::unique_ptr<Policy> policy;
  wire::ShutdownSignal& shutdown;
  std::uint64_t session;
  std::string policy_name;
  wire::Participant participant;
  wire::WaitSet waitset;
  wire::Reader<picket_msg_RobotPresence> presence_reader;
  wire::Writer<picket_msg_RobotPresence> presence_writer;
  wire::Reader<picket_msg_SimEvent> events;
  wire::Reader<picket_msg_SonarScan> sonar;
  wire::Reader<picket_msg_RgbdFrame> rgbd;
  wire::Writer<picket_msg_WheelCommand> wheels;
  wire::Writer<picket_msg_Claim> claims;
  wire::LoanedSamples<picket_msg_RgbdFrame> image;
  std::size_t image_index{0};
  std::uint64_t image_frame{0};
  bool has_image{false};
  std::uint64_t frames_answered{0};
  std::uint64_t claims_sent{0};
  std::optional<std::string> last_target;
};

RobotNode::RobotNode(NodeOptions options, std::unique_ptr<Policy> policy, wire::ShutdownSignal& shutdown)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(policy), shutdown)) {}
RobotNode::~RobotNode() = default;
int RobotNode::run() { return impl_->run(); }

}  // namespace picket::robot
