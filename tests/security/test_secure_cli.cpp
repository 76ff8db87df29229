// `picket up --secure` end to end: the fleet CLI makes an authority and an identity per process, the fleet
// comes up healthy (its health check reads the recorder's truth record, the recorder having its own
// read-only identity), `picket add` issues robot 5 a new identity and it drives, an outsider without a
// certificate on the fleet's own tag sees and changes nothing, resume / sim restart / status work, and
// `down` leaves no process behind
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "fleet_cli.hpp"
#include "probe_lines.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

const std::string kLoopbackConfig = std::string(PICKET_SOURCE_DIR) + "/idl/cyclonedds-loopback.xml";

std::pair<int, std::string> run_cli(const std::string& runs_dir, std::vector<std::string> args) {
  // a secure fleet's handshakes are slow on a loaded machine: a functional test, not a timing one
  return run_picket(runs_dir, args, 300s, {"PICKET_HEALTH_TIMEOUT=120"});
}

bool exists(const std::string& path) {
  struct stat sb {};
  return ::stat(path.c_str(), &sb) == 0;
}

// the robots online in the monitor's status.json
int online(const std::string& run) {
  const json st = read_json(run + "/status.json");
  int n = 0;
  if (!st.contains("robots") || !st["robots"].is_object()) return 0;
  for (const auto& [id, r] : st["robots"].items()) n += r.is_object() && r.value("online", false) ? 1 : 0;
  return n;
}

template <class Pred>
bool wait_until(Pred pred, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

// the truth record's frames (the recorder's truth.jsonl) from byte `offset` on
std::vector<json> truth_frames(const std::string& run, std::size_t offset = 0) {
  std::vector<json> out;
  std::ifstream in(run + "/truth.jsonl");
  in.seekg(static_cast<std::streamoff>(offset));
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("\"robots\"") == std::string::npos) continue;
    try {
      out.push_back(json::parse(line));
    } catch (const json::exception&) {
    }
  }
  return out;
}

std::size_t file_size(const std::string& path) {
  struct stat sb {};
  return ::stat(path.c_str(), &sb) == 0 ? static_cast<std::size_t>(sb.st_size) : 0;
}

}  // namespace

TEST_CASE("picket up --secure: every process has its own identity, add issues one, outsiders see nothing, down "
          "leaves nothing", "[security][fleet][integration]") {
  const std::string runs = make_temp_dir("picket-secure-cli");
  FleetGuard guard{runs};
  {  // bad combinations are refused before anything starts
    auto [rc_p, out_p] = run_cli(runs, {"up", "--protection", "sign", "--scenario", "thesis"});
    CHECK(rc_p == 2);
    CHECK_THAT(out_p, Catch::Contains("--protection needs --secure"));
    CHECK(run_cli(runs, {"up", "--secure", "--protection", "cleartext"}).first == 2);
    CHECK_FALSE(exists(runs + "/current"));
  }
  auto [rc, out] = run_cli(runs, {"up", "--secure", "--scenario", "thesis", "--duration", "0", "--no-video"});
  INFO(out);
  REQUIRE(rc == 0);
  CHECK_THAT(out, Catch::Contains("DDS Security on (topics encrypt"));
  const std::string run = current_run(runs);
  const json procs = read_json(run + "/procs.json");
  REQUIRE(procs["meta"]["secure"].is_object());
  CHECK(procs["meta"]["secure"]["protection"] == "encrypt");
  // each process runs with its own config (its own identity and grant)
  for (const auto& p : procs["processes"]) {
    const std::string name = p["name"].get<std::string>();
    INFO(name);
    REQUIRE(p["dds_config"].is_string());
    CHECK(p["dds_config"].get<std::string>() == run + "/security/configs/" + name + ".xml");
    CHECK_THAT(read_file(p["dds_config"].get<std::string>()),
               Catch::Contains("identities/" + name + ".pem") && Catch::Contains("permissions/" + name + ".p7s"));
  }
  REQUIRE(wait_until([&] { return online(run) == 4; }, 120s));

  // picket add: robot 5 gets a new identity from the fleet's authority, exactly its rights, and drives
  auto [rc_add, out_add] = run_cli(runs, {"add"});
  INFO(out_add);
  REQUIRE(rc_add == 0);
  CHECK_THAT(out_add, Catch::Contains("robot 5 started"));
  CHECK(exists(run + "/security/identities/robot-5.pem"));
  const std::string perm5 = read_file(run + "/security/permissions/robot-5.xml");
  CHECK_THAT(perm5, Catch::Contains("CN=robot-5") && Catch::Contains("<topic>robot/5/wheels</topic>"));
  CHECK_THAT(perm5, !Catch::Contains("robot/1/wheels"));
  CHECK(exists(run + "/security/permissions/robot-5.p7s"));
  {
    const json p2 = read_json(run + "/procs.json");
    bool found = false;
    for (const auto& p : p2["processes"]) {
      if (p["name"] == "robot-5") found = p["dds_config"] == run + "/security/configs/robot-5.xml";
    }
    CHECK(found);
  }
  CHECK(wait_until([&] {
    for (const json& f : truth_frames(run)) {
      if (!f["robots"].contains("5")) continue;
      const json& r = f["robots"]["5"];
      if (r[4].get<bool>() && r[5].get<long>() > 0 && (r[8].get<double>() != 0.0 || r[9].get<double>() != 0.0)) {
        return true;
      }
    }
    return false;
  }, 20s));

  // an outsider without a certificate, on the fleet's own tag, attacks robot 1 and watches
  const std::string tag = procs["meta"]["dds_tag"].get<std::string>();
  const std::size_t truth_at = file_size(run + "/truth.jsonl");
  ChildProcess outsider({"/usr/bin/env", "CYCLONEDDS_URI=file://" + kLoopbackConfig, "PICKET_DDS_TAG=" + tag,
                         bin_path("picket-secure-probe"), "--mode", "outsider", "--robot", "1", "--seconds", "300"},
                        runs + "/outsider.log");
  REQUIRE(wait_until([&] { return read_file(runs + "/outsider.log").find("ready 1") != std::string::npos; }, 30s));
  std::this_thread::sleep_for(6s);
  outsider.signal(SIGTERM);
  REQUIRE(outsider.wait(20s) == 0);
  const auto seen = parse_probe_lines(read_file(runs + "/outsider.log"));
  INFO("outsider:\n" << read_file(runs + "/outsider.log"));
  CHECK(seen.at("wheels_writer") == "created");
  CHECK(probe_num(seen, "writes") > 100);
  for (const char* key : {"fleet_topics", "truth", "events", "presence", "claims", "sonar", "wheels_matched",
                          "presence_matched", "claims_matched"}) {
    INFO(key);
    CHECK(probe_num(seen, key) == 0);
  }
  {  // meanwhile the fleet ran, and robot 1 never got the forged speeds
    const auto frames = truth_frames(run, truth_at);
    CHECK(frames.size() > 20);
    int forged = 0;
    for (const json& f : frames) {
      if (f["robots"].contains("1") && f["robots"]["1"][8].get<double>() == -1.234567) ++forged;
      CHECK_FALSE(f["robots"].contains("77"));
    }
    CHECK(forged == 0);
  }

  // another fleet asking for this tag, from another runs dir (so not from our procs.json), is refused: the
  // tag check finds the secure fleet's processes, which a probe without its certificate cannot see
  {
    const std::string other = make_temp_dir("picket-secure-cli-other");
    const std::string out_tag = other + "/cli.out";
    ChildProcess p({"/usr/bin/env", "PICKET_RUNS_DIR=" + other, "PICKET_BUILD_DIR=" + std::string(PICKET_BINARY_DIR),
                    "PICKET_DDS_TAG=" + tag, "bash", std::string(PICKET_SOURCE_DIR) + "/scripts/picket", "up",
                    "--scenario", "thesis"},
                   out_tag);
    const auto st = p.wait(120s);
    INFO(read_file(out_tag));
    CHECK(st == 2);
    CHECK_THAT(read_file(out_tag), Catch::Contains("PICKET_DDS_TAG=" + tag + " is in use by picket-"));
  }

  // status says the fleet is secure; a killed robot resumes with its own identity; the sim restarts
  auto [rc_st, out_st] = run_cli(runs, {"status"});
  INFO(out_st);
  CHECK(rc_st == 0);
  CHECK_THAT(out_st, Catch::Contains("secure (encrypt)"));
  REQUIRE(run_cli(runs, {"kill", "2", "--signal", "KILL"}).first == 0);
  auto [rc_res, out_res] = run_cli(runs, {"resume", "2"});
  INFO(out_res);
  CHECK(rc_res == 0);
  auto [rc_sim, out_sim] = run_cli(runs, {"sim", "restart"});
  INFO(out_sim);
  CHECK(rc_sim == 0);
  CHECK_THAT(out_sim, Catch::Contains("robots [1, 2, 3, 4, 5] answering again"));

  // down leaves nothing behind
  auto [rc_down, out_down] = run_cli(runs, {"down"});
  INFO(out_down);
  CHECK(rc_down == 0);
  for (const auto& p : read_json(run + "/procs.json")["processes"]) {
    INFO(p["name"].get<std::string>());
    CHECK_FALSE(alive(p["pid"].get<int>()));
  }
}
