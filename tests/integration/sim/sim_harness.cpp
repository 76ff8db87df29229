#include "sim_harness.hpp"

#include "picket/wire/sample.hpp"

#include <unistd.h>

#include <fstream>
#include <thread>

namespace picket::testing {

SimProcess::SimProcess(const std::string& scenario_yaml, const std::vector<std::string>& args)
    : dir_(make_temp_dir("picket-sim-test")) {
  const std::string path = dir_ + "/scenario.yaml";
  std::ofstream(path) << scenario_yaml;
  std::vector<std::string> argv{bin_path("picket-sim"), "--scenario", path};
  argv.insert(argv.end(), args.begin(), args.end());
  child_ = std::make_unique<ChildProcess>(argv, dir_ + "/sim.log");
}

Observer::Observer(const wire::Participant& participant)
    : truth_(participant, std::string(wire::kSimTruthTopic), wire::Profile::kTruth),
      events_reader_(participant, std::string(wire::kSimEventsTopic), wire::Profile::kEvent) {}

void Observer::poll() {
  {
    auto s = events_reader_.take(256);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.info(i).valid_data) continue;
      events_.push_back({s[i].kind, s[i].robot_id, s[i].session, std::string(wire::view(s[i].subject)),
                         std::string(wire::view(s[i].detail)), static_cast<double>(s[i].sim_time_ns) * 1e-9});
    }
  }
  auto s = truth_.take(256);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.info(i).valid_data) continue;
    SeenTruth t;
    t.frame = s[i].frame;
    t.sim_time_s = static_cast<double>(s[i].sim_time_ns) * 1e-9;
    for (const picket_msg_BodyTruth& bt : wire::view(s[i].bodies)) {
      t.bodies[std::string(wire::view(bt.name))] = {bt.x_m, bt.y_m, bt.yaw_rad, bt.vx_m_s, bt.vy_m_s};
    }
    for (const picket_msg_RobotTruth& r : wire::view(s[i].robots)) t.robots[r.robot_id] = r;
    for (const picket_msg_ContactTruth& c : wire::view(s[i].contacts)) {
      t.contacts.emplace_back(wire::view(c.a), wire::view(c.b));
    }
    for (const picket_msg_CameraTruth& ct : wire::view(s[i].views)) {
      t.views.emplace_back(ct.robot_id, wire::view(ct.intruder), ct.pixels);
    }
    t.rtf = s[i].rtf;
    truths_.push_back(std::move(t));
  }
}

std::optional<SeenEvent> Observer::wait_event(picket_msg_EventKind kind, std::uint32_t robot_id,
                                              std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t checked = 0;
  for (;;) {
    poll();
    for (; checked < events_.size(); ++checked) {
      const SeenEvent& e = events_[checked];
      if (e.kind == kind && (robot_id == 0 || e.robot_id == robot_id)) return e;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

std::optional<SeenTruth> Observer::wait_truth_time(double t_s, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    poll();
    if (!truths_.empty() && truths_.back().sim_time_s >= t_s - 1e-9) return truths_.back();
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

bool Observer::wait_matched(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (truth_.matched_publications().empty()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

namespace {

// FNV-1a, fed piece by piece
class Fnv1a {
 public:
  void mix(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= b[i];
      h_ *= 1099511628211ULL;
    }
  }
  template <class T>
  void value(const T& v) {
    mix(&v, sizeof v);
  }
  void text(const std::string& s) { mix(s.data(), s.size()); }
  std::uint64_t digest() const { return h_; }

 private:
  std::uint64_t h_{1469598103934665603ULL};
};

}  // namespace

std::uint64_t Observer::truth_hash() const {
  Fnv1a h;
  for (const SeenTruth& t : truths_) {
    h.value(t.frame);
    for (const auto& [name, v] : t.bodies) {
      h.text(name);
      h.mix(v.data(), sizeof(double) * v.size());
    }
  }
  return h.digest();
}

std::uint64_t Observer::behaviour_hash() const {
  Fnv1a h;
  for (const SeenTruth& t : truths_) {
    h.value(t.frame);
    for (const auto& [a, b] : t.contacts) {
      h.text(a);
      h.text(b);
    }
    for (const auto& [robot, intruder, pixels] : t.views) {
      h.value(robot);
      h.text(intruder);
      h.value(pixels);
    }
    for (const auto& [id, r] : t.robots) {
      h.value(id);
      h.value(r.online);
      h.value(r.frames_published);
      h.value(r.frames_answered);
      h.value(r.frames_late);
      h.value(r.last_answered_frame);
      h.value(r.commands_rejected);
      h.value(r.commands_clamped);
      h.value(r.watchdog_stopped);
      h.value(r.left_rad_s);
      h.value(r.right_rad_s);
    }
  }
  for (const SeenEvent& e : events_) {
    h.value(e.kind);
    h.value(e.robot_id);
    h.text(e.subject);
    h.value(e.sim_time_s);
  }
  return h.digest();
}

FakeRobot::FakeRobot(const wire::Participant& participant, std::uint32_t id, std::uint64_t session)
    : id_(id),
      session_(session),
      presence_(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
      wheels_(participant, wire::wheels_topic(id), wire::Profile::kCommand),
      sonar_(participant, wire::sonar_topic(id), wire::Profile::kSensor) {}

void FakeRobot::announce() {
  picket_msg_RobotPresence p{};
  p.robot_id = id_;
  p.session = session_;
  p.pid = static_cast<std::uint32_t>(::getpid());
  const std::string policy = "test";
  wire::assign(p.policy, policy);
  presence_.write(p);
}

void FakeRobot::command(std::uint64_t frame, double left, double right) {
  picket_msg_WheelCommand c{};
  c.robot_id = id_;
  c.session = session_;
  c.answers_frame = frame;
  c.left_rad_s = left;
  c.right_rad_s = right;
  wheels_.write(c);
}

std::optional<std::uint64_t> FakeRobot::newest_frame() {
  auto s = sonar_.take();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.info(i).valid_data && (!newest_ || s[i].frame > *newest_)) newest_ = s[i].frame;
  }
  return newest_;
}

}  // namespace picket::testing
