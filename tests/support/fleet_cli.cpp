#include "fleet_cli.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>

namespace picket::testing {

std::pair<int, std::string> run_picket(const std::string& runs_dir, const std::vector<std::string>& args,
                                       std::chrono::seconds timeout, const std::vector<std::string>& env) {
  const std::string out = runs_dir + "/cli.out";
  std::vector<std::string> argv{"/usr/bin/env", "PICKET_RUNS_DIR=" + runs_dir,
                                "PICKET_BUILD_DIR=" + std::string(PICKET_BINARY_DIR)};
  argv.insert(argv.end(), env.begin(), env.end());
  argv.insert(argv.end(), {"bash", std::string(PICKET_SOURCE_DIR) + "/scripts/picket"});
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, out);
  const auto st = p.wait(timeout);
  return {st.value_or(-1), read_file(out)};
}

FleetGuard::~FleetGuard() {
  try {
    run_picket(runs_dir, {"down", "--force"});
  } catch (...) {
  }
}

std::string current_run(const std::string& runs_dir) {
  char buf[4096];
  const ssize_t n = ::readlink((runs_dir + "/current").c_str(), buf, sizeof buf - 1);
  REQUIRE(n > 0);
  return std::string(buf, static_cast<std::size_t>(n));
}

bool alive(int pid) {
  const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return false;
  const char state = stat[stat.rfind(')') + 2];
  return state != 'Z' && state != 'X';
}

}  // namespace picket::testing
