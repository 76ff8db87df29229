// sensor faults the sim injects on request (the kernel here has no netem): a delay before a robot's
// frames are sent and a share of its frames withheld (pure logic: the spec, per robot)
#pragma once

#include <cstdint>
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

}  // namespace picket::sim
