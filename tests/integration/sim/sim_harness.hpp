// integration-test harness: a real picket-sim child process, and a test-side observer / fake robot
// that talk to it over real DDS
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "picket/wire/participant.hpp"
#include "process.hpp"

namespace picket::testing {

// a picket-sim process on a scenario written to a temp dir
class SimProcess {
 public:
  SimProcess(const std::string& scenario_yaml, const std::vector<std::string>& args);
  ChildProcess& process() { return *child_; }
  const std::string& dir() const { return dir_; }
  std::string log() const { return read_file(dir_ + "/sim.log"); }

 private:
  std::string dir_;
  std::unique_ptr<ChildProcess> child_;
};

// one event as the test keeps it
struct SeenEvent {
  picket_msg_EventKind kind;
  std::uint32_t robot_id;
  std::uint64_t session;
  std::string subject;
  std::string detail;
  double sim_time_s;
};

// one truth sample, reduced to what the tests check
struct SeenTruth {
  std::uint64_t frame{0};
  double sim_time_s{0};
  std::map<std::string, std::array<double, 5>> bodies;  // name -> x, y, yaw, vx, vy
  std::map<std::uint32_t, picket_msg_RobotTruth> robots;
  std::vector<std::pair<std::string, std::string>> contacts;             // touching pairs
  std::vector<std::tuple<std::uint32_t, std::string, std::uint32_t>> views;  // robot, intruder, pixels
  double rtf{0};
};

// watches sim/truth and sim/events
class Observer {
 public:
  explicit Observer(const wire::Participant& participant);
  // Takes whatever arrived.
  void poll();
  // Polls until an event of `kind` for `robot_id` (0 = any) arrives or `timeout`; returns it.
  std::optional<SeenEvent> wait_event(picket_msg_EventKind kind, std::uint32_t robot_id,
                                      std::chrono::milliseconds timeout);
  // Polls until a truth sample with frame >= `frame` (or sim time >= `t_s`) arrives.
  std::optional<SeenTruth> wait_truth_time(double t_s, std::chrono::milliseconds timeout);
  const std::vector<SeenEvent>& events() const { return events_; }
  const std::vector<SeenTruth>& truths() const { return truths_; }
  // Waits until the sim's truth writer is matched (so no frame is published before we listen).
  bool wait_matched(std::chrono::milliseconds timeout);
  // FNV-1a over every body pose of every truth sample, in frame order.
  std::uint64_t truth_hash() const;
  // FNV-1a over what a lockstep run decides beyond poses: contacts, camera views, each robot's
  // deterministic counters and applied speeds, and every event's kind, robot, subject and time (not
  // sessions, pids or latencies, which differ from run to run).
  std::uint64_t behaviour_hash() const;

 private:
  wire::Reader<picket_msg_WorldTruth> truth_;
  wire::Reader<picket_msg_SimEvent> events_reader_;
  std::vector<SeenEvent> events_;
  std::vector<SeenTruth> truths_;
};

// a robot played by the test: announces an id and sends whatever commands the test wants
class FakeRobot {
 public:
  FakeRobot(const wire::Participant& participant, std::uint32_t id, std::uint64_t session);
  void announce();
  void command(std::uint64_t frame, double left, double right);
  // The newest sonar frame number received (nullopt before any).
  std::optional<std::uint64_t> newest_frame();
  std::uint64_t session() const { return session_; }

 private:
  std::uint32_t id_;
  std::uint64_t session_;
  wire::Writer<picket_msg_RobotPresence> presence_;
  wire::Writer<picket_msg_WheelCommand> wheels_;
  wire::Reader<picket_msg_SonarScan> sonar_;
  std::optional<std::uint64_t> newest_;
};

}  // namespace picket::testing
