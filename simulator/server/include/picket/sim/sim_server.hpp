// picket-sim's server: the ODE world on the wire (sensors out, commands in, truth and events) under
// one of two clocks
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "picket/scenario/scenario.hpp"
#include "picket/sim/sensor_faults.hpp"
#include "picket/wire/waitset.hpp"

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

// the whole run's counters, returned by run() (and used by tests and benchmarks)
struct RunStats {
  std::uint64_t frames{0};           // sensor frames published
  double sim_time_s{0.0};            // sim time reached
  double wall_time_s{0.0};           // wall time spent stepping
  double rtf{0.0};                   // sim_time_s / wall_time_s
  std::uint64_t late_frames{0};      // lockstep: robot-frames stepped without an answer
  std::uint64_t rejected{0};         // commands rejected (non-finite)
  std::uint64_t clamped{0};          // commands clamped
  std::uint64_t foreign{0};          // commands refused: not from the robot's owner
  double mean_frame_cost_ms{0.0};    // wall time per frame spent in physics, sensors and publishing
};

class SimServer {
 public:
  // Builds the world and the DDS entities; throws with a message a user can act on.
  SimServer(scenario::Scenario scenario, ServerOptions options, wire::ShutdownSignal& shutdown);
  ~SimServer();
  SimServer(const SimServer&) = delete;
  SimServer& operator=(const SimServer&) = delete;

  // Runs until shutdown or the duration; returns the run's counters.
  RunStats run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Renders robot `robot_id`'s camera at sim time `at_time_s` (the scenario's robots placed at their
// start poses, stepped with zero commands) and writes robot<ID>_color.png, robot<ID>_depth_mm.png
// (16-bit, mm) and robot<ID>_depth_view.png (8-bit, near is bright) into `out_dir`; returns the files.
std::vector<std::string> write_snapshot(const scenario::Scenario& scenario, std::uint32_t robot_id,
                                        double at_time_s, const std::string& out_dir);

}  // namespace picket::sim
