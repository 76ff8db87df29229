// how picket-sim's server runs (its command line as values), and the checks a typed value must pass
// (pure logic)
#pragma once

#include <string>

#include "picket/sim/sensor_faults.hpp"

namespace picket::sim {

enum class ClockMode {
  kRealtime,  // paced to the wall clock (times rtf); a slow robot drops frames
  kLockstep,  // frame k waits for every live robot's answer to k (or a wall timeout)
};

// how the server runs; defaults are the command line's
struct ServerOptions {
  ClockMode clock{ClockMode::kRealtime};  // which clock
  double rtf{1.0};                        // realtime: target sim seconds per wall second
  double duration_s{0.0};                 // stop after this much sim time; 0 = run until stopped
  int wait_robots{0};                     // lockstep: hold frame 0 until this many robots are online
  double wait_robots_timeout_s{60.0};     // ... or until this much wall time passed
  int wait_truth_readers{0};              // hold frame 0 until this many sim/truth readers (a monitor) match
  double wait_truth_readers_timeout_s{60.0};  // ... or until this much wall time passed
  double lockstep_timeout_s{1.0};         // lockstep: wall time to wait for a frame's answers
  double progress_period_s{5.0};          // wall seconds between progress lines
  bool cameras{true};                     // render and publish RGB-D (scenario camera.enabled too)
  unsigned sensor_threads{0};             // threads reading sensors (0: one per hardware thread); same bits

  SensorFaults faults;                    // sensor latency and frame drops injected from the start
  std::string fault_file;                 // re-read when it changes (about once a second); replaces `faults`
};

// Checks options a user typed: finite, in range; throws std::invalid_argument naming the option.
void validate(const ServerOptions& options);

}  // namespace picket::sim
