#include "picket/monitor/plot_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <thread>

extern char** environ;

namespace picket::monitor {

std::vector<std::string> list_plots(const std::filesystem::path& run_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(run_dir, ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == ".png") out.push_back(entry.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// how one interpreter's run ended
struct Attempt {
  bool started{false};  // the interpreter could be started
  int status{0};        // waitpid status when it ran
  bool timed_out{false};
  std::string error;    // why it could not be started or waited for
};

// Runs `python script run_dir` with the log file, until it exits or the deadline passes.
Attempt run_with(const std::string& python, const std::string& script, const std::string& run_dir,
                 const std::string& log_path, bool truncate_log, std::chrono::steady_clock::time_point deadline) {
  Attempt a;
  // posix_spawn, not fork: the monitor has DDS threads; and the child gets back the signals that
  // the monitor's shutdown watcher blocks
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | (truncate_log ? O_TRUNC : O_APPEND), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  std::string python_arg = python;
  std::string script_arg = script;
  std::string dir_arg = run_dir;
  char* argv[] = {python_arg.data(), script_arg.data(), dir_arg.data(), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    a.error = rc == ENOENT ? python + " is not installed" : "could not start " + python + ": " + std::strerror(rc);
    return a;
  }
  a.started = true;
  for (;;) {
    const pid_t r = waitpid(pid, &a.status, WNOHANG);
    if (r == pid) return a;
    if (r < 0 && errno != EINTR) {
      a.error = std::string("waitpid failed: ") + std::strerror(errno);
      return a;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &a.status, 0);
      a.timed_out = true;
      return a;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// the interpreters tried in turn: $PICKET_PYTHON, python3 on PATH, and the system's (where Debian's
// python3-matplotlib lives when PATH leads to another python first, e.g. pyenv)
std::vector<std::string> interpreters() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("PICKET_PYTHON"); env != nullptr && *env != '\0') out.emplace_back(env);
  for (const char* p : {"python3", "/usr/bin/python3"}) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.emplace_back(p);
  }
  return out;
}

}  // namespace

PlotOutcome run_plot_script(const std::filesystem::path& script, const std::filesystem::path& run_dir,
                            std::chrono::seconds timeout) {
  PlotOutcome out;
  std::error_code ec;
  if (!std::filesystem::exists(script, ec)) {
    out.note = "the plot script " + script.string() + " does not exist";
    return out;
  }
  const std::string log_path = (run_dir / "plots.log").string();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool first = true;
  bool any_python = false;
  for (const std::string& python : interpreters()) {
    const Attempt a = run_with(python, script.string(), run_dir.string(), log_path, first, deadline);
    first = false;
    if (!a.started) continue;
    any_python = true;
    if (a.timed_out) {
      out.note = "the plot script took longer than " + std::to_string(timeout.count()) + " s and was stopped";
      break;
    }
    if (!a.error.empty()) {
      out.note = a.error;
      break;
    }
    if (WIFEXITED(a.status) && WEXITSTATUS(a.status) == kPlotExitNoMatplotlib) continue;  // try the next python
    if (WIFEXITED(a.status) && WEXITSTATUS(a.status) == 0) {
      out.ok = true;
      out.note.clear();
    } else {
      const int code = WIFEXITED(a.status) ? WEXITSTATUS(a.status) : 128 + WTERMSIG(a.status);
      out.note = "the plot script failed (" + python + ", status " + std::to_string(code) + "); see plots.log";
    }
    out.plots = list_plots(run_dir);
    return out;
  }
  if (out.note.empty()) {
    out.note = any_python ? "no python3 here has matplotlib (install python3-matplotlib), so no plots were drawn"
                          : "python3 is not installed here, so no plots were drawn";
  }
  out.plots = list_plots(run_dir);
  return out;
}

}  // namespace picket::monitor
