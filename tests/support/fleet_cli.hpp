// test support: scripts/picket as the end-to-end tests drive it (the fleet CLI and secure CLI tests), and
// what they read back (status files with json_file.hpp, the current run, whether a process lives)
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "json_file.hpp"
#include "process.hpp"

namespace picket::testing {

// Runs `scripts/picket ARGS...` with its runs under `runs_dir`, this build's binaries and `env` (NAME=value)
// added, for at most `timeout`; returns the exit status (-1: timed out, killed) and all it printed.
std::pair<int, std::string> run_picket(const std::string& runs_dir, const std::vector<std::string>& args,
                                       std::chrono::seconds timeout = std::chrono::seconds(120),
                                       const std::vector<std::string>& env = {});
// Brings the fleet under `runs_dir` down (`picket down --force`) when it goes out of scope, however the test
// ended: no process of a failed test outlives it. Errors on the way down are swallowed (a destructor).
struct FleetGuard {
  std::string runs_dir;
  ~FleetGuard();
};
// The run directory `runs_dir/current` points at; fails the test when there is none.
std::string current_run(const std::string& runs_dir);
// True while process `pid` exists and is not a zombie.
bool alive(int pid);

}  // namespace picket::testing
