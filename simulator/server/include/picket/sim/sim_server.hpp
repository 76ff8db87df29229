// picket-sim's server: the ODE world on the wire (sensors out, commands in, truth and events) under
// one of two clocks
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "picket/scenario/scenario.hpp"
#include "picket/sim/server_options.hpp"
#include "picket/wire/waitset.hpp"

namespace picket::sim {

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
