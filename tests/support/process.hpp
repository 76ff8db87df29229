// test support: child processes with a hard time bound, and DDS isolation per test
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace picket::testing {

// Gives this test process (and the children it starts) a DDS discovery tag of its own, so parallel
// ctest runs never see each other; returns the tag.
std::string isolate_dds();

// A unique empty temporary directory for one test.
std::string make_temp_dir(const std::string& prefix);

// Path of a built picket binary (the build tree's bin/, or PICKET_BIN_DIR/name).
std::string bin_path(const std::string& name);

// a child process; killed (SIGKILL) and reaped on destruction whatever happened
class ChildProcess {
 public:
  // Starts `argv[0]` with the arguments; stdout/stderr go to `log_file` when given.
  explicit ChildProcess(const std::vector<std::string>& argv, const std::string& log_file = "");
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Sends `sig` (no-op when already reaped).
  void signal(int sig);
  // Waits up to `timeout` for exit; returns the exit status (128+signal if killed), nullopt on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  // True while the process has not exited.
  bool running();

 private:
  pid_t pid_{-1};
  std::optional<int> status_;
};

// Reads a whole file ("" when missing).
std::string read_file(const std::string& path);

}  // namespace picket::testing
