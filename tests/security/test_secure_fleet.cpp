// DDS Security end to end: certificates made by scripts/picket_secure.py in a temp dir, a real picket-sim
// and real picket-robot processes each with its own secure config, and picket-secure-probe participants
// playing the fleet's monitor (what really happened) and the attackers (no certificate, a foreign
// authority's certificate, another robot's identity)
#include <signal.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "process.hpp"
#include "probe_lines.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

const std::string kLoopbackConfig = std::string(PICKET_SOURCE_DIR) + "/idl/cyclonedds-loopback.xml";

// runs a shell command; its exit status (output goes to `log`)
int run_shell(const std::string& cmd, const std::string& log) { return std::system((cmd + " >" + log + " 2>&1").c_str()); }

// fleet material under dir/security for these robots (a new authority each call)
std::string prepare(const std::string& dir, const std::string& robots) {
  const std::string cmd = "python3 " + std::string(PICKET_SECURE_SCRIPT) + " prepare --dir " + dir + " --robots '" + robots + "'";
  REQUIRE(run_shell(cmd, dir + "-prepare.log") == 0);
  return dir + "/security/configs/";
}


// a picket binary started with one config (CYCLONEDDS_URI), its output in `log`
std::unique_ptr<ChildProcess> start(const std::string& config, const std::vector<std::string>& argv, const std::string& log) {
  std::vector<std::string> full{"/usr/bin/env", "CYCLONEDDS_URI=file://" + config};
  full.insert(full.end(), argv.begin(), argv.end());
  return std::make_unique<ChildProcess>(full, log);
}

// a probe that runs until told to stop; its summary once stopped
struct Probe {
  Probe(const std::string& config, const std::vector<std::string>& args, const std::string& log_path) : log(log_path) {
    std::vector<std::string> argv{bin_path("picket-secure-probe")};
    argv.insert(argv.end(), args.begin(), args.end());
    child = start(config, argv, log);
  }
  bool wait_ready(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (read_file(log).find("ready 1") != std::string::npos) return true;
      if (!child->running()) return false;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  std::map<std::string, std::string> finish() {
    child->signal(SIGTERM);
    const auto st = child->wait(20s);
    INFO(log << ":\n" << read_file(log));
    REQUIRE(st.has_value());
    CHECK(*st == 0);
    return parse_probe_lines(read_file(log));
  }
  std::string log;
  std::unique_ptr<ChildProcess> child;
};

// one probe in create mode: {"topic": rc, "writer"|"reader": rc} or {"error": ...}
std::map<std::string, std::string> try_create(const std::string& config, const std::string& topic, const std::string& as,
                                              const std::string& log) {
  ChildProcess p({"/usr/bin/env", "CYCLONEDDS_URI=file://" + config, bin_path("picket-secure-probe"), "--mode", "create",
                  "--topic", topic, "--as", as},
                 log);
  const auto st = p.wait(30s);
  INFO(log << ":\n" << read_file(log));
  REQUIRE(st.has_value());
  return parse_probe_lines(read_file(log));
}

// refused by DDS Security at the topic or at the endpoint
bool refused(const std::map<std::string, std::string>& r, const std::string& as) {
  const auto t = r.find("topic");
  const auto e = r.find(as);
  if (t != r.end() && t->second == "NOT_ALLOWED_BY_SECURITY") return true;
  return t != r.end() && t->second == "OK" && e != r.end() && e->second == "NOT_ALLOWED_BY_SECURITY";
}

bool allowed(const std::map<std::string, std::string>& r, const std::string& as) {
  const auto t = r.find("topic");
  const auto e = r.find(as);
  return t != r.end() && t->second == "OK" && e != r.end() && e->second == "OK";
}

// a config of the foreign authority's monitor whose permissions (signed by that authority) grant it every
// topic both ways: what an attacker running an authority of its own would give itself
std::string foreign_with_all_rights(const std::string& foreign_dir) {
  const std::string sec = foreign_dir + "/security/";
  std::string perm = read_file(sec + "permissions/monitor.xml");
  const std::string sub = "<subscribe>";
  REQUIRE(perm.find(sub) != std::string::npos);
  perm.insert(perm.find(sub), "<publish><topics><topic>*</topic></topics></publish>");
  std::ofstream(sec + "permissions/all.xml") << perm;
  REQUIRE(run_shell("openssl smime -sign -in " + sec + "permissions/all.xml -text -out " + sec + "permissions/all.p7s" +
                        " -signer " + sec + "ca/ca.pem -inkey " + sec + "ca/ca.key",
                    sec + "all-sign.log") == 0);
  std::string conf = read_file(sec + "configs/monitor.xml");
  const std::string mine = "permissions/monitor.p7s";
  REQUIRE(conf.find(mine) != std::string::npos);
  conf.replace(conf.find(mine), mine.size(), "permissions/all.p7s");
  std::ofstream(sec + "configs/all.xml") << conf;
  return sec + "configs/all.xml";
}

}  // namespace

TEST_CASE("secure fleet: outsiders without a certificate or with a foreign authority's see and change nothing",
          "[security]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-secure-test");
  // robot 3 is issued later, once the sim runs (picket add)
  const std::string fleet = prepare(dir + "/fleet", "1,2");
  // a second authority issuing identities with the fleet's very names (CN=monitor), with every right
  prepare(dir + "/foreign", "");
  const std::string foreign = foreign_with_all_rights(dir + "/foreign");

  // what really happens, seen with the monitor's identity; the sim waits for it before frame 0
  Probe truth(fleet + "monitor.xml", {"--mode", "watch", "--robot", "2", "--seconds", "300"}, dir + "/watch-fleet.log");
  REQUIRE(truth.wait_ready(30s));
  // each outsider attacks robot 2 and watches the fleet in one participant (so the two outsiders' own
  // writers and readers, which match each other's, are left out of what they count)
  Probe plain(kLoopbackConfig, {"--mode", "outsider", "--robot", "2", "--seconds", "300"}, dir + "/outsider-plain.log");
  Probe foreign_ca(foreign, {"--mode", "outsider", "--robot", "2", "--seconds", "300"},
                   dir + "/outsider-foreign.log");
  for (Probe* p : {&plain, &foreign_ca}) REQUIRE(p->wait_ready(30s));
  // every endpoint of the outsiders exists: what follows is the fleet refusing them, not their own rules
  for (const std::string& log : {plain.log, foreign_ca.log}) {
    const auto made = parse_probe_lines(read_file(log));
    for (const char* e : {"truth_reader", "wheels_writer", "presence_writer", "claims_writer"}) {
      INFO(log << ": " << e);
      CHECK((made.count(e) ? made.at(e) : "missing") == "created");
    }
  }

  auto sim = start(fleet + "sim.xml",
                   {bin_path("picket-sim"), "--scenario", std::string(PICKET_SOURCE_DIR) + "/scenarios/thesis.yaml",
                    "--clock", "lockstep", "--wait-robots", "3", "--wait-truth-readers", "1", "--duration", "12"},
                   dir + "/sim.log");
  REQUIRE(run_shell("python3 " + std::string(PICKET_SECURE_SCRIPT) + " add-robot --dir " + dir + "/fleet --id 3",
                    dir + "/add-3.log") == 0);
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id : {1, 2, 3}) {
    robots.push_back(start(fleet + "robot-" + std::to_string(id) + ".xml",
                           {bin_path("picket-robot"), "--id", std::to_string(id)},
                           dir + "/robot-" + std::to_string(id) + ".log"));
  }
  const auto sim_status = sim->wait(180s);
  INFO("sim log:\n" << read_file(dir + "/sim.log"));
  REQUIRE(sim_status.has_value());
  REQUIRE(*sim_status == 0);

  const auto seen = truth.finish();
  const auto by_plain = plain.finish();
  const auto by_foreign = foreign_ca.finish();

  {  // the secure fleet itself works: every robot (robot 3 issued after the sim started) answered, claimed
     // and was driven by its own process
    CHECK(probe_num(seen, "truth") > 100);
    CHECK(probe_num(seen, "claim_robots") == 3);
    CHECK(probe_num(seen, "answered") > 100);
    CHECK(probe_num(seen, "driven_frames") > 50);
  }
  {  // the attackers wrote all along, yet no reader of the fleet ever matched their writers
    for (const auto* w : {&by_plain, &by_foreign}) {
      CHECK(probe_num(*w, "writes") > 1000);
      CHECK(probe_num(*w, "wheels_matched") == 0);
      CHECK(probe_num(*w, "presence_matched") == 0);
      CHECK(probe_num(*w, "claims_matched") == 0);
    }
    // the sim never applied the forged wheel speeds, and never spawned the ghost robot
    CHECK(probe_num(seen, "forged_frames") == 0);
    CHECK(probe_num(seen, "ghost_frames") == 0);
  }
  {  // the outsiders discovered no endpoint of the fleet and read nothing
    for (const auto* r : {&by_plain, &by_foreign}) {
      CHECK(probe_num(*r, "fleet_topics") == 0);
      CHECK(probe_num(*r, "truth") == 0);
      CHECK(probe_num(*r, "events") == 0);
      CHECK(probe_num(*r, "presence") == 0);
      CHECK(probe_num(*r, "claims") == 0);
      CHECK(probe_num(*r, "sonar") == 0);
    }
    // the fleet's own monitor identity did discover them (the check above is not blind)
    CHECK(probe_num(seen, "fleet_topics") >= 8);
  }
}

TEST_CASE("secure fleet: each identity may create exactly the endpoints its permissions grant", "[security]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-secure-rights");
  const std::string fleet = prepare(dir + "/fleet", "2,3");
  int n = 0;
  auto probe = [&](const std::string& who, const std::string& topic, const std::string& as) {
    return try_create(fleet + who + ".xml", topic, as, dir + "/create-" + std::to_string(++n) + ".log");
  };
  {  // robot 3 cannot drive, read or impersonate the sim for robot 2; it can for itself
    CHECK(refused(probe("robot-3", "robot/2/wheels", "writer"), "writer"));
    CHECK(refused(probe("robot-3", "robot/2/sonar", "reader"), "reader"));
    CHECK(refused(probe("robot-3", "robot/3/sonar", "writer"), "writer"));
    CHECK(refused(probe("robot-3", "sim/truth", "reader"), "reader"));
    CHECK(allowed(probe("robot-3", "robot/3/wheels", "writer"), "writer"));
    CHECK(allowed(probe("robot-3", "robot/3/rgbd", "reader"), "reader"));
    CHECK(allowed(probe("robot-3", "fleet/claims", "writer"), "writer"));
    CHECK(allowed(probe("robot-3", "fleet/telemetry", "writer"), "writer"));
    CHECK(refused(probe("robot-3", "fleet/telemetry", "reader"), "reader"));  // the monitor's, not a robot's
  }
  {  // the monitor only reads; the sim does not drive robots
    CHECK(allowed(probe("monitor", "sim/truth", "reader"), "reader"));
    CHECK(refused(probe("monitor", "robot/2/wheels", "writer"), "writer"));
    CHECK(refused(probe("monitor", "fleet/claims", "writer"), "writer"));
    CHECK(refused(probe("sim", "robot/2/wheels", "writer"), "writer"));
    CHECK(allowed(probe("sim", "robot/2/rgbd", "writer"), "writer"));
  }
  {  // a robot added later gets its own rights from the same authority
    const std::string cmd = "python3 " + std::string(PICKET_SECURE_SCRIPT) + " add-robot --dir " + dir + "/fleet --id 5";
    REQUIRE(run_shell(cmd, dir + "/add.log") == 0);
    CHECK(allowed(probe("robot-5", "robot/5/wheels", "writer"), "writer"));
    CHECK(refused(probe("robot-5", "robot/2/wheels", "writer"), "writer"));
  }
  {  // robot 3's identity with robot 2's signed permissions is refused as a participant
    std::string conf = read_file(fleet + "robot-3.xml");
    const std::string mine = "permissions/robot-3.p7s";
    REQUIRE(conf.find(mine) != std::string::npos);
    conf.replace(conf.find(mine), mine.size(), "permissions/robot-2.p7s");
    const std::string borrowed = dir + "/borrowed.xml";
    std::ofstream(borrowed) << conf;
    const auto r = try_create(borrowed, "robot/2/wheels", "writer", dir + "/borrowed.log");
    CHECK(r.count("topic") == 0);
    CHECK(r.count("error") == 1);
  }
}

TEST_CASE("control: without security the same outsider discovers the fleet, reads it and its writers match",
          "[security]") {
  // the outsiders' zeros above mean something only if the probe sees a fleet that does not keep it out;
  // it joins once robot 1 has announced itself (an outsider first would own robot 1's id: a plain fleet's
  // weakness). The sim spawns nobody before a truth reader (the outsider) is there: wait for the robot's
  // "up" line, which follows its presence, not for the spawn (that waited 60 s for nothing, then raced)
  isolate_dds();
  const std::string dir = make_temp_dir("picket-secure-control");
  auto sim = start(kLoopbackConfig,
                   {bin_path("picket-sim"), "--scenario", std::string(PICKET_SOURCE_DIR) + "/scenarios/thesis.yaml",
                    "--clock", "lockstep", "--wait-robots", "1", "--wait-truth-readers", "1", "--duration", "3"},
                   dir + "/sim.log");
  auto robot = start(kLoopbackConfig, {bin_path("picket-robot"), "--id", "1"}, dir + "/robot-1.log");
  const auto up_by = std::chrono::steady_clock::now() + 60s;
  while (read_file(dir + "/robot-1.log").find("robot 1 up") == std::string::npos &&
         std::chrono::steady_clock::now() < up_by) {
    std::this_thread::sleep_for(20ms);
  }
  REQUIRE(read_file(dir + "/robot-1.log").find("robot 1 up") != std::string::npos);
  std::this_thread::sleep_for(500ms);  // the sim has matched the robot's presence writer: it owns id 1
  Probe outsider(kLoopbackConfig, {"--mode", "outsider", "--robot", "1", "--seconds", "300"}, dir + "/outsider.log");
  REQUIRE(outsider.wait_ready(30s));
  const auto sim_status = sim->wait(120s);
  INFO("sim log:\n" << read_file(dir + "/sim.log"));
  REQUIRE(sim_status.has_value());
  const auto seen = outsider.finish();
  CHECK(probe_num(seen, "fleet_topics") >= 5);
  CHECK(probe_num(seen, "truth") > 10);
  CHECK(probe_num(seen, "events") > 0);
  CHECK(probe_num(seen, "presence") > 0);
  CHECK(probe_num(seen, "claims") > 10);
  CHECK(probe_num(seen, "sonar") > 0);  // best-effort keep-last-1 while the probe is busy writing: not every frame
  CHECK(probe_num(seen, "wheels_matched") >= 1);
  CHECK(probe_num(seen, "presence_matched") >= 1);
}
