// sensor faults the sim injects on request (the kernel here has no netem): a delay before a robot's
// frames are sent and a share of its frames withheld (pure logic: the spec, per robot)
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace picket::sim {

// one robot's injected faults
struct SensorFault {
  double latency_ms{0.0};  // each frame is sent this long (wall time) after it was sensed
  double drop_pct{0.0};    // this share of frames is never sent, 0..100
  bool operator==(const SensorFault&) const = default;
};

// The faults of every robot: a default for all and per-robot values.
//
// A spec is comma-separated `[ID:]VALUE` items ("40", "3:200", "all:20,3:200"; a bare VALUE means all).
// A fault file has one `latency_ms SPEC` or `drop_pct SPEC` per line ('#' starts a comment); it replaces
// every fault when it changes.
class SensorFaults {
 public:
  static constexpr double kMaxLatencyMs = 10'000.0;  // beyond this a robot would only ever see stale frames
  // Sets latency (ms) from a spec; throws std::invalid_argument naming `origin` and what is wrong.
  void set_latency(const std::string& spec, const std::string& origin);
  // Sets the drop share (percent) from a spec; throws like set_latency.
  void set_drop(const std::string& spec, const std::string& origin);
  // Parses a fault file's text; throws std::invalid_argument "<origin>:<line>: ..." on the first bad line.
  static SensorFaults parse_file(const std::string& text, const std::string& origin);

  // The faults of robot `robot_id` (its own values where given, else the default).
  SensorFault for_robot(std::uint32_t robot_id) const;
  // True when no robot has any fault.
  bool none() const;
  // "latency 3:200 ms, drop all:10 %" (for logs and events); "none" without faults.
  std::string describe() const;

  bool operator==(const SensorFaults&) const = default;

 private:
  // one robot's own values, where given
  struct Override {
    std::optional<double> latency_ms;
    std::optional<double> drop_pct;
    bool operator==(const Override&) const = default;
  };
  SensorFault all_;
  std::map<std::uint32_t, Override> robots_;
};

// True when robot `robot_id`'s frame `frame` is withheld at `drop_pct` percent: deterministic from the
// scenario seed, the robot and the frame, so the same frames drop in every run.
bool frame_withheld(std::uint64_t scenario_seed, std::uint32_t robot_id, std::uint64_t frame, double drop_pct);

// The whole text of a file; throws std::invalid_argument "<path>: cannot be read".
std::string read_text(const std::string& path);

// The fault file, re-read when its modification time changes; a bad file keeps the faults in force.
class FaultFileWatch {
 public:
  explicit FaultFileWatch(std::string path) : path_(std::move(path)) {}
  // what a check found
  struct Change {
    std::optional<SensorFaults> faults;  // new faults that replace `current`
    std::string error;                   // why a changed file was not applied (empty: no error)
  };
  // Checks the file: nothing when there is none, it did not change since the last check, or it says what
  // `current` says; else its faults, or why they cannot be applied.
  Change poll(const SensorFaults& current);

 private:
  std::string path_;
  std::filesystem::file_time_type mtime_{};
};

}  // namespace picket::sim
