// picket-truth-hash: runs picket-sim in lockstep on a scenario with N robots answered by
// picket-responder, and prints the run's truth hash (body poses of every frame, as the determinism
// test computes it) and its behaviour hash (contacts, views, robot counters, events). Two runs of one
// build print the same numbers; a refactor that keeps behaviour keeps them.
#include <cstdio>
#include <thread>

#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

int main(int argc, char** argv) {
  std::string scenario_path;
  int robots = 4;
  double duration_s = 20.0;
  bool cameras = false;
  double left = 2.5, right = 3.0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--scenario") scenario_path = value();
      else if (a == "--robots") robots = std::stoi(value());
      else if (a == "--duration") duration_s = std::stod(value());
      else if (a == "--cameras") cameras = true;
      else if (a == "--left") left = std::stod(value());
      else if (a == "--right") right = std::stod(value());
      else throw std::invalid_argument("unknown option " + a);
    }
    if (scenario_path.empty()) throw std::invalid_argument("--scenario FILE is required");
    if (robots < 1 || robots > 64) throw std::invalid_argument("--robots must be 1..64");
    if (!(duration_s > 0.0 && duration_s <= 3600.0)) throw std::invalid_argument("--duration must be in (0, 3600] s");
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "picket-truth-hash: %s\nusage: picket-truth-hash --scenario FILE [--robots N] [--duration S] "
                 "[--cameras] [--left RAD_S] [--right RAD_S]\n",
                 e.what());
    return 64;
  }
  try {
    isolate_dds();
    std::vector<std::string> args{"--clock", "lockstep", "--wait-robots", std::to_string(robots), "--duration",
                                  std::to_string(duration_s)};
    if (!cameras) args.push_back("--no-cameras");
    SimProcess sim(read_file(scenario_path), args);
    picket::wire::Participant participant;
    Observer obs(participant);
    if (!obs.wait_matched(20s)) throw std::runtime_error("the sim's truth writer never matched; log in " + sim.dir());
    ChildProcess responder({bin_path("picket-responder"), "--first", "1", "--robots", std::to_string(robots),
                            "--left", std::to_string(left), "--right", std::to_string(right)},
                           sim.dir() + "/responder.log");
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<int> rc;
    while (!(rc = sim.process().wait(50ms))) {
      obs.poll();
      if (std::chrono::steady_clock::now() - t0 > 600s) throw std::runtime_error("the sim did not finish in 600 s");
    }
    if (*rc != 0) throw std::runtime_error("picket-sim exited " + std::to_string(*rc) + "; log in " + sim.dir());
    std::this_thread::sleep_for(200ms);
    obs.poll();
    std::printf("truth hash %016llx behaviour hash %016llx frames %zu events %zu\n",
                static_cast<unsigned long long>(obs.truth_hash()), static_cast<unsigned long long>(obs.behaviour_hash()),
                obs.truths().size(), obs.events().size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "picket-truth-hash: %s\n", e.what());
    return 1;
  }
}
