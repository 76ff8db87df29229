// picket-secure-probe: one participant the security tests and the bench start with a config of their
// choice (no certificate, a foreign authority's, or one of the fleet's identities). Modes:
// Each runs for --seconds or until SIGINT/SIGTERM, then prints its summary.
//   watch  --robot N --seconds S   reads truth, events, presence, claims (fleet/telemetry) and robot N's
//                                  sonar; counts what it sees, the participants and fleet endpoints it
//                                  discovers, and the frames in which the sim applied the forged wheel
//                                  speeds to robot N
//   attack --robot N --seconds S   writes forged wheel commands on robot/N/wheels, a presence for robot N
//                                  and a ghost, and claims for robot N; reports what it could create and
//                                  how many readers it ever matched
//   outsider --robot N             both at once, in one participant (its own samples and readers left out)
//   create --topic T --as writer|reader   creates one topic and one endpoint; reports the return code
// Output: one "key value" line each, read by tests/security/test_secure_fleet.cpp and scripts/bench_secure.
#include <dds/dds.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "picket/wire/error.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "picket/wire/waitset.hpp"

namespace wire = picket::wire;
using Clock = std::chrono::steady_clock;

namespace {

// the wheel speeds every attack writes: distinctive, and inside any sane wheel limit
constexpr double kForgedLeft = -1.234567;
constexpr double kForgedRight = 1.234567;
constexpr std::uint32_t kGhostId = 77;
constexpr std::uint64_t kForgedSession = 4242;  // the session of every presence this probe forges

// the watching presence reader refuses this probe's own forged presences on arrival: keep-last-1 per id,
// a forged presence for robot N written every loop would displace robot N's one transient-local sample
// before the loop takes it (CI saw "presence 0" with claims, truth and events all seen)
bool not_forged_presence(const void* sample) {
  return static_cast<const picket_msg_RobotPresence*>(sample)->session != kForgedSession;
}
const dds_topic_filter* not_forged_filter() {
  static const dds_topic_filter f = [] {
    dds_topic_filter x{};
    x.mode = DDS_TOPIC_FILTER_SAMPLE;
    x.f.sample = &not_forged_presence;
    return x;
  }();
  return &f;
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void say(const std::string& key, const std::string& value) { std::cout << key << " " << value << "\n" << std::flush; }

// a reader or writer that may have been refused: the reason instead of the entity
template <class E>
struct Maybe {
  std::unique_ptr<E> entity;
  std::string error;  // "" when created
};

template <class E, class... Args>
Maybe<E> try_create(Args&&... args) {
  Maybe<E> m;
  try {
    m.entity = std::make_unique<E>(std::forward<Args>(args)...);
  } catch (const wire::DdsError& e) {
    m.error = wire::return_code_name(e.code());
  }
  return m;
}

template <class E>
std::string state(const Maybe<E>& m) {
  return m.entity ? "created" : m.error;
}

bool same_participant(const dds_guid_t& a, const dds_guid_t& b) {
  return std::equal(std::begin(a.v), std::begin(a.v) + 12, std::begin(b.v));
}

dds_guid_t guid_of(const wire::Participant& p) {
  dds_guid_t guid{};
  wire::check(dds_get_guid(p.handle(), &guid), "dds_get_guid", "participant");
  return guid;
}

// the remote participants and the fleet's publications this participant discovers (its own left out)
class Discovery {
 public:
  Discovery(const wire::Participant& p, const dds_guid_t& self) : self_(self) {
    participants_ = wire::check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                                "dds_create_reader", "DCPSParticipant");
    publications_ = wire::check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                                "dds_create_reader", "DCPSPublication");
  }
  void poll() {
    void* ptrs[64] = {};
    dds_sample_info_t infos[64];
    int n = dds_take(participants_, ptrs, infos, 64, 64);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* s = static_cast<dds_builtintopic_participant_t*>(ptrs[i]);
      if (!same_participant(s->key, self_)) participants_seen_.insert(key_string(s->key));
    }
    if (n > 0) dds_return_loan(participants_, ptrs, n);
    n = dds_take(publications_, ptrs, infos, 64, 64);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* s = static_cast<dds_builtintopic_endpoint_t*>(ptrs[i]);
      if (!same_participant(s->participant_key, self_) && s->topic_name != nullptr) topics_.insert(s->topic_name);
    }
    if (n > 0) dds_return_loan(publications_, ptrs, n);
  }
  std::size_t participants() const { return participants_seen_.size(); }
  const std::set<std::string>& topics() const { return topics_; }

 private:
  static std::string key_string(const dds_guid_t& g) { return std::string(reinterpret_cast<const char*>(g.v), 16); }
  dds_guid_t self_{};
  dds_entity_t participants_{0};
  dds_entity_t publications_{0};
  std::set<std::string> participants_seen_;
  std::set<std::string> topics_;
};

// readers matched by `writer` that belong to another participant than `self`
std::uint32_t others_matched(dds_entity_t writer, const dds_guid_t& self) {
  dds_instance_handle_t handles[256];
  const dds_return_t n = dds_get_matched_subscriptions(writer, handles, 256);
  std::uint32_t count = 0;
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 256); ++i) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer, handles[i]);
    if (ep == nullptr) continue;
    count += same_participant(ep->participant_key, self) ? 0 : 1;
    dds_builtintopic_free_endpoint(ep);
  }
  return count;
}

// true when the sample came from a writer of another participant than `self`
bool from_others(dds_entity_t reader, const dds_sample_info_t& info, const dds_guid_t& self) {
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, info.publication_handle);
  if (ep == nullptr) return true;
  const bool mine = same_participant(ep->participant_key, self);
  dds_builtintopic_free_endpoint(ep);
  return !mine;
}

// what a watching participant saw from others
struct Seen {
  std::size_t truth = 0, events = 0, presence = 0, claims = 0, sonar = 0;
  std::size_t forged_frames = 0, driven_frames = 0, ghost_frames = 0;
  std::uint64_t answered = 0;
  std::set<std::uint32_t> claim_ids;
  std::map<std::uint32_t, double> spawned_at;
};

// counts the valid samples of `r` that others wrote, handing each to `on`
template <class R, class F>
std::size_t take_from_others(Maybe<R>& r, const dds_guid_t& self, F&& on) {
  if (!r.entity) return 0;
  std::size_t n = 0;
  for (;;) {
    auto s = r.entity->take(64);
    if (s.empty()) return n;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.info(i).valid_data || !from_others(r.entity->handle(), s.info(i), self)) continue;
      ++n;
      on(s[i]);
    }
  }
}

int run(const wire::ShutdownSignal& stop, bool watching, bool attacking, std::uint32_t robot, double seconds,
        const std::string& latency_log) {
  // watch: one "wall_s robot_id latency_ms" line per newly answered frame of any robot (bench_secure)
  std::FILE* lat = latency_log.empty() ? nullptr : std::fopen(latency_log.c_str(), "w");
  if (!latency_log.empty() && lat == nullptr) throw std::runtime_error("cannot write " + latency_log);
  std::map<std::uint32_t, std::uint64_t> last_answered;
  wire::Participant p;
  const dds_guid_t self = guid_of(p);
  Discovery discovery(p, self);
  Maybe<wire::Reader<picket_msg_WorldTruth>> truth;
  Maybe<wire::Reader<picket_msg_SimEvent>> events;
  Maybe<wire::Reader<picket_msg_RobotPresence>> presence;
  Maybe<wire::Reader<picket_msg_Claim>> claims;
  Maybe<wire::Reader<picket_msg_SonarScan>> sonar;
  if (watching) {
    truth = try_create<wire::Reader<picket_msg_WorldTruth>>(p, std::string(wire::kSimTruthTopic), wire::Profile::kTruth);
    events = try_create<wire::Reader<picket_msg_SimEvent>>(p, std::string(wire::kSimEventsTopic), wire::Profile::kEvent);
    presence = try_create<wire::Reader<picket_msg_RobotPresence>>(p, std::string(wire::kFleetRobotsTopic),
                                                                  wire::Profile::kPresence, not_forged_filter());
    // every decision of every robot (what the monitor reads; fleet/claims carries every few of them)
    claims = try_create<wire::Reader<picket_msg_Claim>>(p, std::string(wire::kFleetTelemetryTopic),
                                                        wire::Profile::kClaim);
    sonar = try_create<wire::Reader<picket_msg_SonarScan>>(p, wire::sonar_topic(robot), wire::Profile::kSensor);
    say("truth_reader", state(truth));
  }
  Maybe<wire::Writer<picket_msg_WheelCommand>> wheels_w;
  Maybe<wire::Writer<picket_msg_RobotPresence>> presence_w;
  Maybe<wire::Writer<picket_msg_Claim>> claims_w;
  if (attacking) {
    wheels_w = try_create<wire::Writer<picket_msg_WheelCommand>>(p, wire::wheels_topic(robot), wire::Profile::kCommand);
    presence_w = try_create<wire::Writer<picket_msg_RobotPresence>>(p, std::string(wire::kFleetRobotsTopic),
                                                                    wire::Profile::kPresence);
    claims_w = try_create<wire::Writer<picket_msg_Claim>>(p, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim);
    say("wheels_writer", state(wheels_w));
    say("presence_writer", state(presence_w));
    say("claims_writer", state(claims_w));
  }
  say("ready", "1");
  Seen seen;
  std::uint32_t wheels_matched = 0, presence_matched = 0, claims_matched = 0;
  std::uint64_t writes = 0, frame = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end && !stop.requested()) {
    discovery.poll();
    if (attacking) {
      ++frame;
      if (wheels_w.entity) {
        wheels_matched = std::max(wheels_matched, others_matched(wheels_w.entity->handle(), self));
        // the frame number runs through every value the sim may be at: a forged command "answers" it
        picket_msg_WheelCommand c{};
        c.robot_id = robot;
        c.session = frame;
        c.answers_frame = frame;
        c.left_rad_s = kForgedLeft;
        c.right_rad_s = kForgedRight;
        writes += wheels_w.entity->write(c) ? 1 : 0;
      }
      if (presence_w.entity) {
        presence_matched = std::max(presence_matched, others_matched(presence_w.entity->handle(), self));
        for (std::uint32_t id : {robot, kGhostId}) {
          picket_msg_RobotPresence a{};
          a.robot_id = id;
          a.session = kForgedSession;
          a.pid = static_cast<std::uint32_t>(::getpid());
          writes += presence_w.entity->write(a) ? 1 : 0;
        }
      }
      if (claims_w.entity) {
        claims_matched = std::max(claims_matched, others_matched(claims_w.entity->handle(), self));
        picket_msg_Claim c{};
        c.robot_id = robot;
        c.seq = frame;
        c.frame = std::uint64_t{1} << 62;
        c.mode = picket_msg_MODE_PURSUE;
        writes += claims_w.entity->write(c) ? 1 : 0;
      }
    }
    if (truth.entity) {
      truth.entity->wait(DDS_MSECS(attacking ? 1 : 20));
      seen.truth += take_from_others(truth, self, [&](const picket_msg_WorldTruth& t) {
        for (const picket_msg_RobotTruth& r : picket::wire::view(t.robots)) {
          if (lat != nullptr && r.frames_answered > 0 && last_answered[r.robot_id] != r.last_answered_frame) {
            last_answered[r.robot_id] = r.last_answered_frame;
            std::fprintf(lat, "%.6f %u %.4f\n", wall_s(), r.robot_id, static_cast<double>(r.last_latency_ms));
          }
          if (r.robot_id == kGhostId) ++seen.ghost_frames;
          if (r.robot_id != robot) continue;
          seen.answered = std::max(seen.answered, r.frames_answered);
          if (std::abs(r.left_rad_s - kForgedLeft) < 1e-6 && std::abs(r.right_rad_s - kForgedRight) < 1e-6) {
            ++seen.forged_frames;
          }
          if (r.left_rad_s != 0.0 || r.right_rad_s != 0.0) ++seen.driven_frames;
        }
      });
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(attacking ? 1 : 20));
    }
    seen.events += take_from_others(events, self, [&](const picket_msg_SimEvent& e) {
      if (e.kind == picket_msg_EVENT_SPAWNED && !seen.spawned_at.count(e.robot_id)) seen.spawned_at[e.robot_id] = wall_s();
    });
    seen.presence += take_from_others(presence, self, [](const picket_msg_RobotPresence&) {});
    seen.sonar += take_from_others(sonar, self, [](const picket_msg_SonarScan&) {});
    seen.claims += take_from_others(claims, self, [&](const picket_msg_Claim& c) { seen.claim_ids.insert(c.robot_id); });
  }
  if (lat != nullptr) std::fclose(lat);
  discovery.poll();
  say("participants", std::to_string(discovery.participants()));
  say("fleet_topics", std::to_string(discovery.topics().size()));
  if (watching) {
    say("truth", std::to_string(seen.truth));
    say("events", std::to_string(seen.events));
    say("presence", std::to_string(seen.presence));
    say("claims", std::to_string(seen.claims));
    say("claim_robots", std::to_string(seen.claim_ids.size()));
    say("sonar", std::to_string(seen.sonar));
    say("forged_frames", std::to_string(seen.forged_frames));
    say("driven_frames", std::to_string(seen.driven_frames));
    say("ghost_frames", std::to_string(seen.ghost_frames));
    say("answered", std::to_string(seen.answered));
    for (const auto& [id, t] : seen.spawned_at) say("spawned_" + std::to_string(id), std::to_string(t));
  }
  if (attacking) {
    say("wheels_matched", std::to_string(wheels_matched));
    say("presence_matched", std::to_string(presence_matched));
    say("claims_matched", std::to_string(claims_matched));
    say("writes", std::to_string(writes));
  }
  return 0;
}

// creates topic `name` with the type its name implies; the return code of the topic and the endpoint
template <class T>
int create_typed(const wire::Participant& p, const std::string& name, bool writer) {
  const dds_entity_t topic = dds_create_topic(p.handle(), wire::TypeSupport<T>::descriptor(), name.c_str(), nullptr, nullptr);
  say("topic", topic < 0 ? wire::return_code_name(topic) : "OK");
  if (topic < 0) return 0;
  const dds_entity_t e = writer ? dds_create_writer(p.handle(), topic, nullptr, nullptr)
                                : dds_create_reader(p.handle(), topic, nullptr, nullptr);
  say(writer ? "writer" : "reader", e < 0 ? wire::return_code_name(e) : "OK");
  return 0;
}

int create(const std::string& name, bool writer) {
  wire::Participant p;
  auto ends_with = [&](const std::string& tail) {
    return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends_with("/wheels")) return create_typed<picket_msg_WheelCommand>(p, name, writer);
  if (ends_with("/sonar")) return create_typed<picket_msg_SonarScan>(p, name, writer);
  if (ends_with("/rgbd")) return create_typed<picket_msg_RgbdFrame>(p, name, writer);
  if (name == wire::kFleetRobotsTopic) return create_typed<picket_msg_RobotPresence>(p, name, writer);
  if (name == wire::kFleetClaimsTopic || name == wire::kFleetTelemetryTopic) {
    return create_typed<picket_msg_Claim>(p, name, writer);
  }
  if (name == wire::kSimTruthTopic) return create_typed<picket_msg_WorldTruth>(p, name, writer);
  if (name == wire::kSimEventsTopic) return create_typed<picket_msg_SimEvent>(p, name, writer);
  std::cerr << "picket-secure-probe: no type known for topic '" << name << "'\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  wire::ShutdownSignal stop;
  CLI::App app{"picket-secure-probe: a participant for the DDS Security tests"};
  std::string mode, config, topic, as = "writer", latency_log;
  std::uint32_t robot = 1;
  double seconds = 5.0;
  app.add_option("--mode", mode, "watch, attack, outsider (both) or create")
      ->required()
      ->check(CLI::IsMember({"watch", "attack", "outsider", "create"}));
  app.add_option("--config", config, "Cyclone DDS config file (else CYCLONEDDS_URI)")->check(CLI::ExistingFile);
  app.add_option("--robot", robot, "robot id watched or attacked")->check(CLI::Range(1u, 1000000u));
  app.add_option("--seconds", seconds, "how long to watch or attack")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--topic", topic, "create: topic name");
  app.add_option("--latency-log", latency_log, "watch: write each answered frame's latency to this file");
  app.add_option("--as", as, "create: writer or reader")->check(CLI::IsMember({"writer", "reader"}));
  CLI11_PARSE(app, argc, argv);
  if (!config.empty()) ::setenv("CYCLONEDDS_URI", ("file://" + config).c_str(), 1);
  try {
    if (mode != "create") return run(stop, mode != "attack", mode != "watch", robot, seconds, latency_log);
    if (topic.empty()) {
      std::cerr << "picket-secure-probe: --mode create needs --topic\n";
      return 2;
    }
    return create(topic, as == "writer");
  } catch (const std::exception& e) {
    say("error", e.what());
    return 1;
  }
}
