// picket-probe: what scripts/picket asks before and after it starts processes. Every answer is one JSON
// object on stdout (exit 0 when "ok", 1 when not), so the command line never parses prose:
//   picket-probe scenario FILE [--robots N]     the loader's verdict and how many robots fit the world
//   picket-probe policy NAME [--config FILE]    whether a robot would accept this policy and config
//   picket-probe truth [--seconds S] [--out F]  reads sim/truth: the last state of every robot, and (--out)
//                                               every frame and every fleet/claims sample as one JSON line
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "picket/robot/policy.hpp"
#include "picket/robot/policy_config.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/sim/world.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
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
  for (const picket_msg_BodyTruth& b : picket::wire::view(w.bodies)) {
    if (b.kind == picket_msg_BODY_ROBOT) bodies[b.robot_id] = &b;
    if (b.kind == picket_msg_BODY_INTRUDER) intruders[std::string(picket::wire::view(b.name))] = {b.x_m, b.y_m};
  }
  for (const picket_msg_RobotTruth& r : picket::wire::view(w.robots)) {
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
  for (const picket_msg_ContactTruth& c : picket::wire::view(w.contacts)) {
    contacts.push_back({std::string(picket::wire::view(c.a)), std::string(picket::wire::view(c.b))});
  }
  return {{"t", static_cast<double>(w.sim_time_ns) * 1e-9},
          {"frame", w.frame},
          {"wall", w.wall_time_s},
          {"rx", std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()},
          {"robots", robots},
          {"intruders", intruders},
          {"contacts", contacts}};
}

// The truth record's file: whole lines or nothing. A line the disk refuses (full: ENOSPC) is cut back to
// the last whole line and counted, and the recorder goes on; the first line written again is
// {"lost": {"frames", "claims", "from_t", "to_t", "error"}} (sim times of the frames lost), so the record
// says where it has a hole. An ofstream would stay failed for good after one refused flush.
class RecordFile {
 public:
  bool open(const std::string& path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    return fd_ >= 0;
  }
  ~RecordFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  RecordFile() = default;
  RecordFile(const RecordFile&) = delete;
  RecordFile& operator=(const RecordFile&) = delete;
  bool is_open() const { return fd_ >= 0; }

  // one frame line (`t` its sim time) or claim line
  void line(const std::string& text, bool frame, double t) {
    if (lost_frames_ + lost_claims_ > 0) {
      const json lost = {{"lost", {{"frames", lost_frames_}, {"claims", lost_claims_}, {"from_t", from_t_},
                                   {"to_t", to_t_}, {"error", error_}}}};
      if (!put(lost.dump() + "\n")) return count(frame, t);
      std::fprintf(stderr, "picket-probe: writing the truth record again: %llu frames (sim %.2f-%.2f s) and %llu "
                   "claims lost\n", static_cast<unsigned long long>(lost_frames_), from_t_, to_t_,
                   static_cast<unsigned long long>(lost_claims_));
      lost_frames_ = lost_claims_ = 0;
    }
    if (!put(text + "\n")) count(frame, t);
  }

 private:
  bool put(const std::string& data) {
    const off_t end = ::lseek(fd_, 0, SEEK_END);
    const ssize_t n = ::write(fd_, data.data(), data.size());
    if (n == static_cast<ssize_t>(data.size())) return true;
    error_ = n < 0 ? std::strerror(errno) : "short write";
    if (n > 0 && end >= 0 && ::ftruncate(fd_, end) != 0) error_ += "; the cut line could not be removed";
    return false;
  }
  void count(bool frame, double t) {
    if (lost_frames_ + lost_claims_ == 0) {
      std::fprintf(stderr, "picket-probe: cannot write the truth record (%s): counting what is lost\n",
                   error_.c_str());
    }
    if (frame) {
      if (lost_frames_ == 0) from_t_ = t;
      to_t_ = t;
      ++lost_frames_;
    } else {
      ++lost_claims_;
    }
  }
  int fd_{-1};
  std::uint64_t lost_frames_{0}, lost_claims_{0};
  double from_t_{0.0}, to_t_{0.0};
  std::string error_;
};

// Reads sim/truth for `seconds` of wall time (forever when 0, until stopped); prints the first and last
// frame's time and the last line (every robot's state) as one JSON object.
int read_truth(double seconds, const std::string& out_path, picket::wire::ShutdownSignal& shutdown) {
  picket::wire::Participant participant;
  picket::wire::Reader<picket_msg_WorldTruth> reader(participant, std::string(picket::wire::kSimTruthTopic),
                                                     picket::wire::Profile::kTruth);
  picket::wire::Reader<picket_msg_Claim> claims(participant, std::string(picket::wire::kFleetTelemetryTopic),
                                                picket::wire::Profile::kClaim);
  shutdown.attach(participant.handle(), reader.waitset());
  RecordFile out;
  if (!out_path.empty() && !out.open(out_path)) {
    return answer({{"ok", false}, {"error", "cannot write " + out_path + ": " + std::strerror(errno)}});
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
      if (out.is_open()) out.line(line.dump(), true, line["t"].get<double>());
      if (first.is_null()) first = line;
      last = std::move(line);
      ++frames;
    }
    // claims go into the record too (who follows what, when): one line per claim
    auto cs = claims.take(256);
    for (std::size_t i = 0; i < cs.size() && out.is_open(); ++i) {
      if (!cs.info(i).valid_data) continue;
      json sees = json::array();  // the intruders in its view (a teammate able to take a target over)
      for (const picket_msg_Sighting& s : picket::wire::view(cs[i].sightings)) {
        sees.push_back(std::string(picket::wire::view(s.intruder)));
      }
      out.line(json{{"claim", cs[i].robot_id},
                    {"t", static_cast<double>(cs[i].sim_time_ns) * 1e-9},
                    {"target", cs[i].target},
                    {"mode", picket::wire::claim_mode_name(cs[i].mode)},
                    {"sees", sees}}
                   .dump(),
               false, 0.0);
    }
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
