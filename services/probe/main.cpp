// picket-probe: what scripts/picket asks before and after it starts processes. Every answer is one JSON
// object on stdout (exit 0 when "ok", 1 when not), so the command line never parses prose:
//   picket-probe scenario FILE [--robots N]     the loader's verdict and how many robots fit the world
//   picket-probe policy NAME [--config FILE]    whether a robot would accept this policy and config
//   picket-probe truth [--seconds S] [--out F]  reads sim/truth: the last state of every robot, and (--out)
//                                               every frame and every fleet/claims sample as one JSON line
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "picket/robot/policy.hpp"
#include "picket/robot/policy_config.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/sim/world.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/waitset.hpp"

namespace {

using nlohmann::json;

int answer(const json& j) {
  std::cout << j.dump() << std::endl;
  return j.value("ok", false) ? 0 : 1;
}

// Places up to `wanted` robots as the sim would for robots announced in id order without a pose: the
// scenario's own robots at their start poses, then the free spawn points; how many fitted.
int spawn_capacity(picket::sim::World& world, const picket::scenario::Scenario& scenario, int wanted) {
  int placed = 0;
  std::uint32_t id = 0;
  while (placed < wanted) {
    ++id;
    std::optional<picket::scenario::Pose2> pose;
    if (auto spec = picket::scenario::find_robot(scenario, id);
        spec && world.is_pose_free(spec->start, picket::scenario::kPioneerFootprintRadius_m)) {
      pose = spec->start;
    } else {
      pose = world.free_spawn_point();
    }
    if (!pose) break;
    world.add_robot(id, *pose);
    ++placed;
  }
  return placed;
}

int check_scenario(const std::string& file, int wanted) {
  try {
    const picket::scenario::Scenario scenario = picket::scenario::load_scenario(file);
    json ids = json::array();
    for (const auto& r : scenario.robots) ids.push_back(r.id);
    picket::sim::World world(scenario);
    const picket::sim::Rect area = world.inner_area();
    const int capacity = spawn_capacity(world, scenario, wanted);
    return answer({{"ok", true},
                   {"name", scenario.name},
                   {"robots", ids},
                   {"spawn_points", scenario.spawn_points.size()},
                   {"capacity", capacity},
                   {"area", {area.lower.x_m, area.lower.y_m, area.upper.x_m, area.upper.y_m}},
                   {"max_speed_m_s", scenario.physics.max_wheel_speed_rad_s * picket::scenario::kPioneerWheelRadius_m},
                   {"watchdog_s", scenario.physics.watchdog_s}});
  } catch (const picket::scenario::ScenarioError& e) {
    return answer({{"ok", false}, {"file", e.file()}, {"line", e.line()}, {"key", e.key()}, {"error", e.what()}});
  } catch (const std::exception& e) {
    return answer({{"ok", false}, {"file", file}, {"error", e.what()}});
  }
}

int check_policy(const std::string& name, const std::string& config_path) {
  json names = json::array();
  for (const auto& n : picket::robot::policy_names()) names.push_back(n);
  try {
    const picket::robot::PolicyConfig config =
        config_path.empty() ? picket::robot::PolicyConfig{} : picket::robot::load_policy_config(config_path);
    (void)picket::robot::make_policy(name, config);
    return answer({{"ok", true}, {"policy", name}, {"policies", names}});
  } catch (const std::exception& e) {
    return answer({{"ok", false}, {"policy", name}, {"policies", names}, {"error", e.what()}});
  }
}

// one frame of truth as one compact JSON line: t, frame, wall (the sim's wall clock), rx (unix time it
// arrived here), robots {id: [x, y, yaw, speed, online, answered, watchdog_stopped, session, left wheel,
// right wheel (applied, rad/s), frames the sim withheld (injected drops), injected latency (ms), the
// newest frame it answered]},
// intruders {name: [x, y]}, contacts [[a, b]]
json frame_line(const picket_msg_WorldTruth& w) {
  json robots = json::object();
  json intruders = json::object();
  std::map<std::uint32_t, const picket_msg_BodyTruth*> bodies;
  for (std::uint32_t i = 0; i < w.bodies._length; ++i) {
    const picket_msg_BodyTruth& b = w.bodies._buffer[i];
    if (b.kind == picket_msg_BODY_ROBOT) bodies[b.robot_id] = &b;
    if (b.kind == picket_msg_BODY_INTRUDER) intruders[b.name] = {b.x_m, b.y_m};
  }
  for (std::uint32_t i = 0; i < w.robots._length; ++i) {
    const picket_msg_RobotTruth& r = w.robots._buffer[i];
    json row = {nullptr, nullptr, nullptr, nullptr, r.online, r.frames_answered, r.watchdog_stopped, r.session,
                r.left_rad_s, r.right_rad_s, r.frames_dropped, r.injected_latency_ms, r.last_answered_frame};
    if (auto b = bodies.find(r.robot_id); b != bodies.end()) {
      const picket_msg_BodyTruth& body = *b->second;
      row[0] = body.x_m;
      row[1] = body.y_m;
      row[2] = body.yaw_rad;
      row[3] = std::hypot(body.vx_m_s, body.vy_m_s);
    }
    robots[std::to_string(r.robot_id)] = row;
  }
  json contacts = json::array();
  for (std::uint32_t i = 0; i < w.contacts._length; ++i) {
    contacts.push_back({w.contacts._buffer[i].a, w.contacts._buffer[i].b});
  }
  return {{"t", static_cast<double>(w.sim_time_ns) * 1e-9},
          {"frame", w.frame},
          {"wall", w.wall_time_s},
          {"rx", std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()},
          {"robots", robots},
          {"intruders", intruders},
          {"contacts", contacts}};
}

// Reads sim/truth for `seconds` of wall time (forever when 0, until stopped); prints the first and last
// frame's time and the last line (every robot's state) as one JSON object.
int read_truth(double seconds, const std::string& out_path, picket::wire::ShutdownSignal& shutdown) {
  picket::wire::Participant participant;
  picket::wire::Reader<picket_msg_WorldTruth> reader(participant, std::string(picket::wire::kSimTruthTopic),
                                                     picket::wire::Profile::kTruth);
  picket::wire::Reader<picket_msg_Claim> claims(participant, std::string(picket::wire::kFleetClaimsTopic),
                                                picket::wire::Profile::kClaim);
  shutdown.attach(participant.handle(), reader.waitset());
  std::ofstream out;
  if (!out_path.empty()) {
    out.open(out_path, std::ios::app);
    if (!out) return answer({{"ok", false}, {"error", "cannot write " + out_path}});
  }
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(seconds);
  json first, last;
  std::uint64_t frames = 0;
  while (!shutdown.requested() && (seconds <= 0 || std::chrono::steady_clock::now() < deadline)) {
    reader.wait(DDS_MSECS(100));
    auto samples = reader.take(256);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      json line = frame_line(samples[i]);
      if (out.is_open()) out << line.dump() << '\n';
      if (first.is_null()) first = line;
      last = std::move(line);
      ++frames;
    }
    // claims go into the record too (who follows what, when): one line per claim
    auto cs = claims.take(256);
    for (std::size_t i = 0; i < cs.size() && out.is_open(); ++i) {
      if (!cs.info(i).valid_data) continue;
      json sees = json::array();  // the intruders in its view (a teammate able to take a target over)
      for (std::uint32_t k = 0; k < cs[i].sightings._length; ++k) {
        const char* name = cs[i].sightings._buffer[k].intruder;
        sees.push_back(name != nullptr ? name : "");
      }
      out << json{{"claim", cs[i].robot_id},
                  {"t", static_cast<double>(cs[i].sim_time_ns) * 1e-9},
                  {"target", cs[i].target},
                  {"mode", picket::wire::claim_mode_name(cs[i].mode)},
                  {"sees", sees}}
                 .dump()
          << '\n';
    }
    if (out.is_open()) out.flush();
  }
  if (frames == 0) return answer({{"ok", false}, {"frames", 0}, {"error", "no sim/truth arrived"}});
  return answer({{"ok", true},
                 {"frames", frames},
                 {"first_t", first["t"]},
                 {"last_t", last["t"]},
                 {"last_frame", last["frame"]},
                 {"robots", last["robots"]}});
}

}  // namespace

int main(int argc, char** argv) {
  picket::wire::ShutdownSignal shutdown;
  CLI::App app{"picket-probe: checks before a fleet starts, and the truth of a running one, as JSON"};
  app.require_subcommand(1);
  std::string file, name, config, out;
  int robots = 256;
  double seconds = 1.0;
  CLI::App* sc = app.add_subcommand("scenario", "load a scenario and count the robots that fit");
  sc->add_option("file", file, "scenario YAML")->required();
  sc->add_option("--robots", robots, "how many robots to try to place")->check(CLI::Range(0, 100000));
  CLI::App* pc = app.add_subcommand("policy", "would a robot accept this policy and config");
  pc->add_option("name", name, "policy name")->required();
  pc->add_option("--config", config, "robot config YAML");
  CLI::App* tc = app.add_subcommand("truth", "read sim/truth");
  tc->add_option("--seconds", seconds, "wall seconds to listen (0: until stopped)")->check(CLI::NonNegativeNumber);
  tc->add_option("--out", out, "append every frame as a JSON line here");
  CLI11_PARSE(app, argc, argv);
  // logs on stderr only: stdout is the JSON answer
  picket::wire::init_logging("picket-probe", std::nullopt, "warn");
  try {
    if (*sc) return check_scenario(file, robots);
    if (*pc) return check_policy(name, config);
    picket::wire::ensure_loopback_config();
    return read_truth(seconds, out, shutdown);
  } catch (const std::exception& e) {
    return answer({{"ok", false}, {"error", e.what()}});
  }
}
