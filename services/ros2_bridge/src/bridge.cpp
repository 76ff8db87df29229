// the bridge: sim frames and truth in (fleet side), ROS 2 samples out (ROS side); with --drive, cmd_vel in
// (ROS side) and robot N's wheel commands out (fleet side), one answering each of its frames.
// Threads: a robot's sonar scans and RGB-D frames are converted and written in a data-available listener,
// on the Cyclone receive thread that delivered them (no hand-over to another thread, whose wake-up is what
// a loaded machine delays; robots are not queued behind each other in one loop). The main loop takes
// truth, events and cmd_vel, creates robots and reports. What both touch is atomic or under a mutex.
#include "picket/ros2_bridge/bridge.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "picket/ros2/types.hpp"
#include "picket/ros2_bridge/convert.hpp"
#include "picket/ros2_bridge/messages.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"

namespace picket::ros2_bridge {

namespace {
using Clock = std::chrono::steady_clock;
// what a picket-robot-like process announces as its "policy" on fleet/robots when the bridge drives it
constexpr const char* kDrivePolicy = "ros2-cmd_vel";
// ROS-side writers keep only the newest sample of a topic: a slow subscriber gets the newest, never a
// backlog; tf carries every robot in one message per truth frame
constexpr std::int32_t kRosDepth = 1;

std::uint64_t new_session() {
  std::random_device rd;
  const std::uint64_t s = (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ static_cast<std::uint64_t>(::getpid());
  return s == 0 ? 1 : s;
}

// The QoS of every ROS-facing writer: reliable (a ROS default subscriber, reliable, matches only a
// reliable writer; a sensor-data one, best effort, matches it too), volatile (both subscribers are),
// keep-last-1 and a zero blocking time, so a slow or stuck subscriber costs a failed (counted) write,
// never a blocked bridge.
wire::Qos ros_writer_qos() {
  wire::Qos q;
  dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, 0);
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, kRosDepth);
  return q;
}
// /tf_static as tf2's static broadcaster offers it: reliable, transient-local, keep-last-1 (its one message
// holds every static transform), so a listener that starts later still gets it
wire::Qos ros_static_qos() {
  wire::Qos q = ros_writer_qos();
  dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  return q;
}
// cmd_vel's reader: best effort, so it matches every publisher (a reliable reader never sees a best-effort
// writer, as teleop tools set up with sensor-data QoS are); newest Twist wins
wire::Qos ros_cmd_vel_qos() {
  wire::Qos q;
  dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

// a writer on the ROS side (its own QoS, not one of picket's profiles); write() never throws
template <class T>
class RosWriter : public wire::Entity {
 public:
  RosWriter(dds_entity_t participant, const std::string& topic, bool latched = false) : name_(topic) {
    const wire::Qos qos = latched ? ros_static_qos() : ros_writer_qos();
    topic_ = wire::Entity(wire::check(
        dds_create_topic(participant, wire::TypeSupport<T>::descriptor(), topic.c_str(), qos.get(), nullptr),
        "dds_create_topic", topic));
    handle_ = wire::check(dds_create_writer(participant, topic_.handle(), qos.get(), nullptr), "dds_create_writer",
                          topic);
  }
  bool write(const T& sample) noexcept {
    if (dds_write(handle_, &sample) < 0) {
      failed_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    written_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
  // read by the main loop's summary while a listener writes
  std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const { return failed_.load(std::memory_order_relaxed); }

 private:
  std::string name_;
  wire::Entity topic_;
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> failed_{0};
};

// one robot's readers on the fleet side and writers on the ROS side
struct RobotBridge {
  RobotBridge(const wire::Participant& fleet, dds_entity_t ros, std::uint32_t robot_id)
      : id(robot_id),
        sonar(fleet, wire::sonar_topic(id), wire::Profile::kSensor),
        rgbd(fleet, wire::rgbd_topic(id), wire::Profile::kSensor),
        image(ros, dds_topic(robot_name(id, "camera/image_raw"))),
        info(ros, dds_topic(robot_name(id, "camera/camera_info"))),
        depth(ros, dds_topic(robot_name(id, "camera/depth/image_raw"))),
        depth_info(ros, dds_topic(robot_name(id, "camera/depth/camera_info"))),
        odom(ros, dds_topic(robot_name(id, "odom"))) {
    for (std::size_t i = 0; i < kSonars; ++i) {
      ranges.push_back(std::make_unique<RosWriter<ros2::Range>>(ros, dds_topic(robot_name(id, "sonar/" + sonar_name(i)))));
    }
  }
  std::uint64_t failed_writes() const {
    std::uint64_t n = image.failed() + info.failed() + depth.failed() + depth_info.failed() + odom.failed();
    for (const auto& r : ranges) n += r->failed();
    return n;
  }

  std::uint32_t id;
  void* owner{nullptr};  // the Bridge::Impl whose listeners take this robot's samples
  wire::Reader<picket_msg_SonarScan> sonar;
  wire::Reader<picket_msg_RgbdFrame> rgbd;
  std::vector<std::unique_ptr<RosWriter<ros2::Range>>> ranges;
  RosWriter<ros2::Image> image;
  RosWriter<ros2::CameraInfo> info;
  RosWriter<ros2::Image> depth;
  RosWriter<ros2::CameraInfo> depth_info;
  RosWriter<ros2::Odometry> odom;
  // written by the listeners, read by the summary
  std::atomic<std::uint64_t> scans{0};
  std::atomic<std::uint64_t> frames{0};
  std::atomic<std::uint64_t> malformed{0};  // RGB-D frames whose buffers do not match their size: not published
  bool listening{false};                    // main thread only
};

// why a fleet-side sample was not bridged
enum class FleetRefusal : std::uint8_t { kNotTheSim, kBeforeSim, kUnknownWriter };
constexpr std::size_t kFleetRefusalCount = 3;
const char* fleet_refusal_name(FleetRefusal r) {
  switch (r) {
    case FleetRefusal::kNotTheSim: return "not_the_sim";
    case FleetRefusal::kBeforeSim: return "before_sim";
    case FleetRefusal::kUnknownWriter: return "unknown_writer";
  }
  return "?";
}

// creates the ROS-side domain with its own (untagged, loopback) config, then its participant
dds_entity_t create_ros_domain(dds_domainid_t domain, const std::string& config) {
  const dds_entity_t d = dds_create_domain(domain, config.c_str());
  if (d < 0) {
    throw std::runtime_error("could not create the ROS-side DDS domain " + std::to_string(domain) + " with config '" +
                             config + "': " + wire::return_code_name(d) +
                             (d == DDS_RETCODE_PRECONDITION_NOT_MET ? " (that domain is in use in this process)" : ""));
  }
  return d;
}
}  // namespace

struct Bridge::Impl {
  Impl(BridgeOptions opt, wire::ShutdownSignal& stop)
      : options(std::move(opt)),
        shutdown(stop),
        fleet(options.fleet_domain),
        ros_domain(create_ros_domain(options.ros_domain, options.ros_config)),
        ros(wire::check(dds_create_participant(options.ros_domain, nullptr, nullptr), "dds_create_participant",
                        "ROS domain " + std::to_string(options.ros_domain))),
        waitset(wire::check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "dds_create_waitset", "bridge")),
        truth(fleet, std::string(wire::kSimTruthTopic), wire::Profile::kTruth),
        events(fleet, std::string(wire::kSimEventsTopic), wire::Profile::kEvent),
        tf(ros.handle(), dds_topic("tf")),
        tf_static(ros.handle(), dds_topic("tf_static"), true),
        clock(ros.handle(), dds_topic("clock")),
        statics(options.sensors) {
    for (auto& n : fleet_refused) n.store(0, std::memory_order_relaxed);
    truth.attach_to(waitset.handle());
    events.attach_to(waitset.handle());
    shutdown.attach(fleet.handle(), waitset.handle());
    if (options.drive) {
      session = new_session();
      presence_reader.emplace(fleet, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence);
      presence_writer.emplace(fleet, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence);
      wheels.emplace(fleet, wire::wheels_topic(*options.drive), wire::Profile::kCommand);
      const std::string topic = dds_topic(robot_name(*options.drive, "cmd_vel"));
      const wire::Qos q = ros_cmd_vel_qos();
      cmd_vel_topic = wire::Entity(wire::check(
          dds_create_topic(ros.handle(), wire::TypeSupport<ros2::Twist>::descriptor(), topic.c_str(), q.get(), nullptr),
          "dds_create_topic", topic));
      cmd_vel = wire::Entity(
          wire::check(dds_create_reader(ros.handle(), cmd_vel_topic.handle(), q.get(), nullptr), "dds_create_reader", topic));
      cmd_vel_cond = wire::Entity(
          wire::check(dds_create_readcondition(cmd_vel.handle(), DDS_ANY_STATE), "dds_create_readcondition", topic));
      wire::check(dds_waitset_attach(waitset.handle(), cmd_vel_cond.handle(), 0), "dds_waitset_attach", topic);
      robot(*options.drive);  // its frames are answered from the first one on
    }
  }

  // every listener is gone before any member they use (writers, mutexes, options) is
  ~Impl() { unlisten_all(); }

  // the bridge of robot `id`, created when first seen (main thread only)
  RobotBridge& robot(std::uint32_t id) {
    auto it = robots.find(id);
    if (it != robots.end()) return *it->second;
    auto r = std::make_unique<RobotBridge>(fleet, ros.handle(), id);
    r->owner = this;
    // its sensors' poses on /tf_static: the latched message grows by this robot's transforms
    statics.add_robot(id, last_sim_ns);
    tf_static.write(statics.message());
    spdlog::info("robot {}: bridging to rt/{}/...", id, robot_name(id, "").substr(0, robot_name(id, "").size() - 1));
    RobotBridge& rb = *robots.emplace(id, std::move(r)).first->second;
    if (listening) listen(rb);
    return rb;
  }

  // ---- the sensor listeners (Cyclone's receive threads; Cyclone runs one reader's listener at a time)
  static void on_sonar(dds_entity_t, void* arg) {
    auto* rb = static_cast<RobotBridge*>(arg);
    static_cast<Impl*>(rb->owner)->take_sonar(*rb);
  }
  static void on_rgbd(dds_entity_t, void* arg) {
    auto* rb = static_cast<RobotBridge*>(arg);
    static_cast<Impl*>(rb->owner)->take_rgbd(*rb);
  }
  // set only once the RobotBridge is whole (a listener set in its constructor could run before its writers
  // exist) and, with --drive, once the robot's ownership is settled (run())
  void listen(RobotBridge& rb) {
    for (auto [reader, fn] : {std::pair{rb.sonar.handle(), &on_sonar}, std::pair{rb.rgbd.handle(), &on_rgbd}}) {
      dds_listener_t* l = dds_create_listener(&rb);
      dds_lset_data_available(l, fn);
      const dds_return_t rc = dds_set_listener(reader, l);
      dds_delete_listener(l);
      wire::check(rc, "dds_set_listener", "robot " + std::to_string(rb.id));
    }
    rb.listening = true;
    // what arrived before is taken with the next sample (taking it here would race the listener on the
    // reader's identity cache)
  }
  // dds_set_listener(nullptr) returns once a call in progress has finished
  void unlisten_all() noexcept {
    for (auto& [id, rb] : robots) {
      if (!rb->listening) continue;
      (void)dds_set_listener(rb->sonar.handle(), nullptr);
      (void)dds_set_listener(rb->rgbd.handle(), nullptr);
      rb->listening = false;
    }
    listening = false;
  }

  // ---- identity: frames and truth count only from the sim (the participant writing sim/truth)
  template <class T>
  std::optional<wire::Guid> sender_of(const wire::Reader<T>& reader, const dds_sample_info_t& info) const {
    const auto who = reader.publication_identity(info.publication_handle);
    if (!who) return std::nullopt;
    return who->participant;
  }
  bool sim_alive() const {
    if (!sim) return false;
    for (dds_instance_handle_t h : truth.matched_publications()) {
      if (auto who = truth.publication_identity(h); who && who->participant == *sim) return true;
    }
    return false;
  }
  // the followed sim, for the listeners (the main loop is the only writer of `sim`)
  std::optional<wire::Guid> followed_sim() const {
    std::lock_guard lock(sim_mutex);
    return sim;
  }
  template <class T>
  bool from_sim(const wire::Reader<T>& reader, const dds_sample_info_t& info) {
    const auto sender = sender_of(reader, info);
    const auto followed = followed_sim();
    std::optional<FleetRefusal> why;
    if (!sender) {
      why = FleetRefusal::kUnknownWriter;
    } else if (!followed) {
      why = FleetRefusal::kBeforeSim;
    } else if (*sender != *followed) {
      why = FleetRefusal::kNotTheSim;
    }
    if (!why) return true;
    fleet_refused[static_cast<std::size_t>(*why)].fetch_add(1, std::memory_order_relaxed);
    std::lock_guard lock(refusal_log_mutex);
    if (wall_s() - refusal_logged_s >= options.report_period_s) {
      refusal_logged_s = wall_s();
      spdlog::warn("refused a sample on {} ({}; from participant {}): only the simulator's are bridged",
                   reader.topic_name(), fleet_refusal_name(*why), sender ? wire::guid_text(*sender) : "unknown");
    }
    return false;
  }

  // ---- ground truth: odometry per robot, one tf message, the clock
  void take_truth() {
    auto samples = truth.take(256);
    std::optional<std::size_t> newest;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const auto sender = sender_of(truth, samples.info(i));
      if (sender && (!sim || (*sender != *sim && !sim_alive()))) {
        spdlog::info("{} the simulator participant {}", sim ? "following a new" : "following", wire::guid_text(*sender));
        std::lock_guard lock(sim_mutex);
        sim = sender;
      }
      if (!from_sim(truth, samples.info(i))) continue;
      if (!newest || samples[i].frame >= samples[*newest].frame) newest = i;
    }
    if (!newest) return;
    const picket_msg_WorldTruth& w = samples[*newest];
    last_sim_ns = w.sim_time_ns;
    for (const picket_msg_RobotTruth& r : wire::view(w.robots)) robot(r.robot_id);
    const TruthMessages m(w);
    for (const TruthMessages::RobotOdometry& o : m.odometry) robot(o.robot_id).odom.write(o.odom);
    if (m.has_tf()) tf.write(m.tf);
    clock.write(m.clock);
  }

  // ---- sensors
  void take_sonar(RobotBridge& rb) {
    auto samples = rb.sonar.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data || !from_sim(rb.sonar, samples.info(i))) continue;
      const picket_msg_SonarScan& s = samples[i];
      if (options.drive && rb.id == *options.drive) answer(s.frame);
      const SonarMessages m(s, options.sensors.sonar);
      for (std::size_t k = 0; k < kSonars; ++k) rb.ranges[k]->write(m.ranges[k]);
      rb.scans.fetch_add(1, std::memory_order_relaxed);
    }
  }

  void take_rgbd(RobotBridge& rb) {
    auto samples = rb.rgbd.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data || !from_sim(rb.rgbd, samples.info(i))) continue;
      const CameraMessages m(samples[i]);
      if (!m.ok()) {
        if (rb.malformed.fetch_add(1, std::memory_order_relaxed) == 0) spdlog::warn("not published: {}", m.error());
        continue;
      }
      rb.image.write(m.color);
      rb.info.write(m.info);
      rb.depth.write(m.depth);
      rb.depth_info.write(m.info);
      rb.frames.fetch_add(1, std::memory_order_relaxed);
    }
  }

  // ---- driving robot N: presence, the sim's word about it, cmd_vel -> the wheels
  std::optional<std::uint32_t> live_owner_pid() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.startup_check_s));
    while (Clock::now() < deadline) {
      presence_reader->wait(DDS_MSECS(50));
      auto samples = presence_reader->read();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto& info = samples.info(i);
        if (info.valid_data && info.instance_state == DDS_IST_ALIVE && samples[i].robot_id == *options.drive &&
            samples[i].session != session) {
          return samples[i].pid;
        }
      }
    }
    return std::nullopt;
  }

  void announce() {
    picket_msg_RobotPresence p{};
    p.robot_id = *options.drive;
    p.session = session;
    p.pid = static_cast<std::uint32_t>(::getpid());
    wire::assign(p.policy, kDrivePolicy);
    if (!presence_writer->write(p)) throw std::runtime_error("could not announce on fleet/robots");
  }

  // events about the driven robot: a refusal ends the bridge (as it ends a robot); taken only from the sim
  // once one is followed
  std::optional<int> check_events() {
    auto samples = events.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const picket_msg_SimEvent& e = samples[i];
      if (!options.drive || e.robot_id != *options.drive || e.session != session) continue;
      const auto sender = sender_of(events, samples.info(i));
      if (sim && sim_alive() && (!sender || *sender != *sim)) {
        ++foreign_events;
        continue;
      }
      switch (e.kind) {
        case picket_msg_EVENT_SPAWNED:
        case picket_msg_EVENT_TAKEN_OVER:
          spdlog::info("driving robot {} from rt/{}: {}", *options.drive, robot_name(*options.drive, "cmd_vel"),
                       wire::view(e.detail));
          break;
        case picket_msg_EVENT_DUPLICATE_REFUSED:
          spdlog::error("the simulator refused this bridge as robot {}'s driver: {}", *options.drive, wire::view(e.detail));
          return kExitDuplicate;
        case picket_msg_EVENT_SPAWN_FAILED:
          spdlog::error("the simulator could not place robot {}: {}", *options.drive, wire::view(e.detail));
          return kExitSpawnFailed;
        default: break;
      }
    }
    return std::nullopt;
  }

  void take_cmd_vel() {
    std::array<void*, 16> ptrs{};
    std::array<dds_sample_info_t, 16> infos{};
    const dds_return_t n = dds_take(cmd_vel.handle(), ptrs.data(), infos.data(), ptrs.size(), ptrs.size());
    if (n <= 0) return;
    wire::LoanedSamples<ros2::Twist> samples(cmd_vel.handle(), std::vector<void*>(ptrs.begin(), ptrs.begin() + n),
                                             std::vector<dds_sample_info_t>(infos.begin(), infos.begin() + n),
                                             static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const ros2::Twist& t = samples[i];
      const WheelCommand w = wheels_from_twist(
          {t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z}, drive_base);
      ++twists[static_cast<std::size_t>(w.verdict)];
      if (refused(w.verdict)) {
        if (wall_s() - twist_logged_s >= options.report_period_s) {
          twist_logged_s = wall_s();
          spdlog::warn("refused a cmd_vel Twist ({}: linear.x {} angular.z {}); wheels unchanged; {} refused so far",
                       twist_verdict_name(w.verdict), t.linear.x, t.angular.z, twists_refused());
        }
        continue;
      }
      std::lock_guard lock(drive_mutex);
      left = w.left_rad_s;
      right = w.right_rad_s;
      last_twist = Clock::now();
      has_twist = true;
    }
  }
  std::uint64_t twists_refused() const {
    return twists[static_cast<std::size_t>(TwistVerdict::kNonFinite)] + twists[static_cast<std::size_t>(TwistVerdict::kAbsurd)];
  }

  // the standing wheel speeds: the newest Twist's while younger than the cmd_vel timeout, else zero (the
  // sim's watchdog stops the wheels on top of this when the bridge itself goes silent); on the driven
  // robot's sonar listener
  void answer(std::uint64_t frame) {
    std::lock_guard lock(drive_mutex);
    const bool fresh = has_twist && std::chrono::duration<double>(Clock::now() - last_twist).count() <=
                                        options.cmd_vel_timeout_s;
    if (!fresh && has_twist) {
      has_twist = false;
      spdlog::info("no cmd_vel for {:.2f} s: robot {} commanded zero", options.cmd_vel_timeout_s, *options.drive);
    }
    command(frame, fresh ? left : 0.0, fresh ? right : 0.0);
  }
  // under drive_mutex
  void command(std::uint64_t frame, double l, double r) {
    picket_msg_WheelCommand c{};
    c.robot_id = *options.drive;
    c.session = session;
    c.answers_frame = frame;
    c.left_rad_s = l;
    c.right_rad_s = r;
    wheels->write(c);
    last_answered = frame;
  }

  double wall_s() const { return std::chrono::duration<double>(Clock::now() - started).count(); }

  void report(bool final_line) {
    if (!final_line && wall_s() - reported_s < options.report_period_s) return;
    reported_s = wall_s();
    std::uint64_t scans = 0, frames = 0, failed = tf.failed() + tf_static.failed() + clock.failed(), malformed = 0;
    for (const auto& [id, r] : robots) {
      scans += r->scans.load(std::memory_order_relaxed);
      frames += r->frames.load(std::memory_order_relaxed);
      failed += r->failed_writes();
      malformed += r->malformed.load(std::memory_order_relaxed);
    }
    spdlog::info("{}robots {}, sonar scans {}, camera frames {}, tf {}, failed ROS writes {}, malformed frames {}, "
                 "refused fleet samples: not_the_sim {} before_sim {} unknown_writer {}",
                 final_line ? "final: " : "", robots.size(), scans, frames, tf.written(), failed, malformed,
                 fleet_refused[0].load(), fleet_refused[1].load(), fleet_refused[2].load());
    if (options.drive) {
      spdlog::info("{}cmd_vel for robot {}: accepted {}, saturated {}, refused non_finite {}, absurd {}; foreign events {}",
                   final_line ? "final: " : "", *options.drive, twists[0], twists[1], twists[2], twists[3], foreign_events);
    }
  }

  int run() {
    if (options.drive) {
      if (auto pid = live_owner_pid()) {
        spdlog::error("robot {} is already driven by a live process (pid {}); stop it first to drive it from ROS",
                      *options.drive, *pid);
        return kExitDuplicate;
      }
      announce();
      spdlog::info("announced robot {} (session {:016x}); cmd_vel on rt/{}", *options.drive, session,
                   robot_name(*options.drive, "cmd_vel"));
    }
    spdlog::info("bridging fleet domain {} to ROS_DOMAIN_ID {}", options.fleet_domain, options.ros_domain);
    listening = true;
    for (auto& [id, r] : robots) listen(*r);
    while (!shutdown.requested()) {
      (void)dds_waitset_wait(waitset.handle(), nullptr, 0, DDS_MSECS(100));
      if (auto code = check_events()) {
        unlisten_all();
        return *code;
      }
      if (options.drive) take_cmd_vel();
      take_truth();
      report(false);
    }
    unlisten_all();  // no frame is answered after the last zero command
    if (options.drive) {
      std::lock_guard lock(drive_mutex);
      command(last_answered, 0.0, 0.0);
      (void)wheels->wait_for_acks(DDS_MSECS(500));
    }
    report(true);
    return kExitOk;
  }

  BridgeOptions options;
  wire::ShutdownSignal& shutdown;
  wire::Participant fleet;
  wire::Entity ros_domain;
  wire::Entity ros;
  wire::Entity waitset;
  wire::Reader<picket_msg_WorldTruth> truth;
  wire::Reader<picket_msg_SimEvent> events;
  RosWriter<ros2::TFMessage> tf;
  RosWriter<ros2::TFMessage> tf_static;
  RosWriter<ros2::Clock> clock;
  StaticTransforms statics;
  std::int64_t last_sim_ns{0};  // the newest truth frame's sim time (stamps the static transforms)
  std::map<std::uint32_t, std::unique_ptr<RobotBridge>> robots;
  bool listening{false};  // robots' listeners are set (run() has started); main thread only
  mutable std::mutex sim_mutex;
  std::optional<wire::Guid> sim;  // written by the main loop under sim_mutex
  std::array<std::atomic<std::uint64_t>, kFleetRefusalCount> fleet_refused;
  std::mutex refusal_log_mutex;
  double refusal_logged_s{-1e300};
  // driving (the standing command: cmd_vel writes it on the main loop, the sonar listener answers with it)
  std::mutex drive_mutex;
  const DiffDrive drive_base{pioneer_drive()};
  std::uint64_t session{0};
  std::optional<wire::Reader<picket_msg_RobotPresence>> presence_reader;
  std::optional<wire::Writer<picket_msg_RobotPresence>> presence_writer;
  std::optional<wire::Writer<picket_msg_WheelCommand>> wheels;
  wire::Entity cmd_vel_topic;
  wire::Entity cmd_vel;
  wire::Entity cmd_vel_cond;
  double left{0.0};
  double right{0.0};
  bool has_twist{false};
  Clock::time_point last_twist{};
  std::uint64_t last_answered{0};
  std::array<std::uint64_t, kTwistVerdictCount> twists{};
  std::uint64_t foreign_events{0};
  double twist_logged_s{-1e300};
  Clock::time_point started{Clock::now()};
  double reported_s{0.0};
};

Bridge::Bridge(BridgeOptions options, wire::ShutdownSignal& shutdown)
    : impl_(std::make_unique<Impl>(std::move(options), shutdown)) {}
Bridge::~Bridge() = default;
int Bridge::run() { return impl_->run(); }

}  // namespace picket::ros2_bridge
