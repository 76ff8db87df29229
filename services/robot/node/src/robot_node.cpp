// the robot's loop: wait for a sonar frame, pair it with the newest RGB-D frame, decide, answer
#include "picket/robot/robot_node.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "picket/common/claim_gate.hpp"
#include "picket/robot/frame_freshness.hpp"
#include "picket/robot/frame_source.hpp"
#include "picket/robot/robot_wire.hpp"
#include "picket/wire/participant.hpp"

namespace picket::robot {

namespace {
using Clock = std::chrono::steady_clock;
// how long a robot waits for a spawn announcement when frames come from a sim it does not follow yet
// (none pinned, or the pinned one gone)
constexpr auto kAwaitSimTimeout = std::chrono::milliseconds(250);
// at most one line per reason about refused teammate claims per this long (seconds of wall time)
constexpr double kClaimLogPeriodS = 5.0;
// a teammate claim this far behind the one kept for it comes from a restarted sim (its clock starts at 0)
constexpr double kClockRestart_s = 2.0;
// at exit: how long the zero command (and, as long again, the last claims) may wait for their readers' acks
constexpr dds_duration_t kExitAckTimeout = DDS_SECS(1);

// why a teammate's claim was not credited
enum class ClaimRefusal : std::uint8_t { kNotOwner, kNoPresence, kUnknownWriter, kMalformed };
constexpr std::size_t kClaimRefusalCount = 4;
const char* claim_refusal_name(ClaimRefusal r) {
  switch (r) {
    case ClaimRefusal::kNotOwner: return "not_owner";
    case ClaimRefusal::kNoPresence: return "no_presence";
    case ClaimRefusal::kUnknownWriter: return "unknown_writer";
    case ClaimRefusal::kMalformed: return "malformed";
  }
  return "?";
}
std::uint32_t clamp32(std::uint64_t n) { return static_cast<std::uint32_t>(std::min<std::uint64_t>(n, UINT32_MAX)); }

std::uint64_t new_session() {
  std::random_device rd;
  const std::uint64_t s = (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ static_cast<std::uint64_t>(::getpid());
  return s == 0 ? 1 : s;
}
}  // namespace

struct RobotNode::Impl {
  Impl(NodeOptions opt, std::unique_ptr<Policy> pol, wire::ShutdownSignal& stop)
      : options(std::move(opt)),
        policy(std::move(pol)),
        shutdown(stop),
        session(new_session()),
        participant(),
        waitset(participant),
        presence_reader(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
        presence_writer(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
        events(participant, std::string(wire::kSimEventsTopic), wire::Profile::kEvent),
        sonar(participant, wire::sonar_topic(options.robot_id), wire::Profile::kSensor),
        rgbd(participant, wire::rgbd_topic(options.robot_id), wire::Profile::kSensor),
        wheels(participant, wire::wheels_topic(options.robot_id), wire::Profile::kCommand),
        claims(participant, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim),
        telemetry(participant, std::string(wire::kFleetTelemetryTopic), wire::Profile::kClaim),
        fleet_claims(participant, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim, gate.filter()),
        freshness(FreshnessConfig{options.stale_limit_s, std::max(options.stale_stop_s, options.stale_limit_s), 2.0}),
        cadence(options.claim_every) {
    sonar.attach_to(waitset.handle());
    events.attach_to(waitset.handle());
    shutdown.attach(participant.handle(), waitset.handle());
  }

  // another live process already announcing this id? (transient-local presence reaches us on match)
  std::optional<std::uint32_t> live_owner_pid() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.startup_check_s));
    while (Clock::now() < deadline) {
      presence_reader.wait(DDS_MSECS(50));
      auto samples = presence_reader.read();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto& info = samples.info(i);
        if (info.valid_data && info.instance_state == DDS_IST_ALIVE && samples[i].robot_id == options.robot_id &&
            samples[i].session != session) {
          return samples[i].pid;
        }
      }
    }
    return std::nullopt;
  }

  void announce() {
    const PresenceSample p(options.robot_id, session, static_cast<std::uint32_t>(::getpid()), policy_name,
                           options.spawn_pose);
    if (!presence_writer.write(p.sample())) throw std::runtime_error("could not announce on fleet/robots");
  }

  void command(std::uint64_t frame, double left, double right) {
    picket_msg_WheelCommand c{};
    c.robot_id = options.robot_id;
    c.session = session;
    c.answers_frame = frame;
    c.left_rad_s = left;
    c.right_rad_s = right;
    wheels.write(c);
  }

  void claim(const Decision& d, const SonarScan& scan, const ImageView& view, Mode mode, const WheelCommand& sent,
             float decision_us) {
    ClaimContext ctx;
    ctx.robot_id = options.robot_id;
    ctx.session = session;
    ctx.seq = telemetry_sent++;
    ctx.mode = mode;
    ctx.wheels = sent;
    ctx.decision_us = decision_us;
    ctx.stale_frames = freshness.stale_frames();
    ctx.refused = refusals();
    const ClaimSample c(d, scan, view, ctx);
    telemetry.write(c.sample());  // every decision, for the monitor's record
    if (!cadence.due(gist_of(c.sample()))) return;
    // to the teammates: the same claim, numbered in its own sequence (their credited share stays exact)
    picket_msg_Claim to_team = c.sample();  // shares c's buffers, which outlive the write
    to_team.seq = claims_sent++;
    claims.write(to_team);
  }

  // what this robot refused so far, as its claims carry it
  picket_msg_RobotRefusals refusals() const {
    picket_msg_RobotRefusals r{};
    r.frames_not_the_sim = clamp32(source.refused(SourceRefusal::kNotTheSim));
    r.frames_before_sim = clamp32(source.refused(SourceRefusal::kBeforeSim));
    r.unknown_writer = clamp32(source.refused(SourceRefusal::kUnknownWriter));
    r.events_foreign = clamp32(source.refused(SourceRefusal::kForeignEvent));
    r.claims_not_owner = clamp32(claims_refused[static_cast<std::size_t>(ClaimRefusal::kNotOwner)]);
    r.claims_no_presence = clamp32(claims_refused[static_cast<std::size_t>(ClaimRefusal::kNoPresence)]);
    r.claims_unknown_writer = clamp32(claims_refused[static_cast<std::size_t>(ClaimRefusal::kUnknownWriter)]);
    r.claims_malformed = clamp32(claims_refused[static_cast<std::size_t>(ClaimRefusal::kMalformed)]);
    return r;
  }

  // presence on fleet/robots: the first participant announcing an id owns it (the rule the monitor applies);
  // another takes it over only once the owner's presence writer is gone
  void take_presence() {
    gate.take_presence(presence_reader, [](std::uint32_t id, const common::ParticipantKey& sender) {
      spdlog::debug("a second participant ({}) announced live robot {}; its claims will not be credited",
                    wire::guid_text(sender), id);
    });
  }

  // counts a teammate's claim not credited; one log line per reason and period, with how many since the last
  void refused_claim(ClaimRefusal r, std::uint32_t robot_id, const std::optional<ParticipantGuid>& sender,
                     const std::string& why = {}) {
    const auto k = static_cast<std::size_t>(r);
    ++claims_refused[k];
    ++claims_refused_pending[k];
    const double now = wall_s();
    if (now - claims_last_log[k] < kClaimLogPeriodS) return;
    claims_last_log[k] = now;
    if (r == ClaimRefusal::kMalformed) {
      spdlog::warn("refused {} teammate claim(s) ({}; this one for robot {} from participant {}: {})",
                   claims_refused_pending[k], claim_refusal_name(r), robot_id,
                   sender ? wire::guid_text(*sender) : std::string("unknown"), why);
    } else {
      spdlog::warn("refused {} teammate claim(s) ({}; this one for robot {} from participant {}): a claim counts only "
                   "from the participant that announced that robot on fleet/robots", claims_refused_pending[k],
                   claim_refusal_name(r), robot_id, sender ? wire::guid_text(*sender) : std::string("unknown"));
    }
    claims_refused_pending[k] = 0;
  }

  // `n` claims refused by the reader's filter on arrival: counted like one by one, one log line per period
  void refused_claims(ClaimRefusal r, std::uint32_t robot_id, std::uint64_t n) {
    const auto k = static_cast<std::size_t>(r);
    claims_refused[k] += n;
    claims_refused_pending[k] += n;
    const double now = wall_s();
    if (now - claims_last_log[k] < kClaimLogPeriodS) return;
    claims_last_log[k] = now;
    spdlog::warn("refused {} teammate claim(s) ({}; {} on arrival{}): a claim counts only from the participant that "
                 "announced that robot on fleet/robots", claims_refused_pending[k], claim_refusal_name(r), n,
                 r == ClaimRefusal::kNotOwner ? " for robot " + std::to_string(robot_id) : std::string());
    claims_refused_pending[k] = 0;
  }

  // every teammate's newest claim (and the sim time it carries), credited only from the participant that
  // owns that teammate's presence (identity by writer, not by the session in the payload)
  void take_claims() {
    take_presence();
    // refused on arrival by the reader's filter (known writers that do not own the id they claim):
    // counted first, they never took a place in the reader's history
    const auto filtered = gate.take_filtered();
    for (const auto& [id, n] : filtered.not_owner) refused_claims(ClaimRefusal::kNotOwner, id, n);
    if (filtered.no_presence > 0) refused_claims(ClaimRefusal::kNoPresence, 0, filtered.no_presence);
    for (;;) {
      auto samples = fleet_claims.take(256);
      if (samples.empty()) break;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!samples.info(i).valid_data) continue;
        const picket_msg_Claim& c = samples[i];
        const auto sender = sender_of(fleet_claims, samples.info(i));
        if (!sender) {
          refused_claim(ClaimRefusal::kUnknownWriter, c.robot_id, sender);
          continue;
        }
        gate.learn_writer(samples.info(i).publication_handle, *sender);  // its next samples: judged on arrival
        switch (gate.judge(c.robot_id, *sender)) {
          case common::ClaimOwnership::Verdict::kCredit: break;
          case common::ClaimOwnership::Verdict::kNotOwner:
            refused_claim(ClaimRefusal::kNotOwner, c.robot_id, sender);
            continue;
          case common::ClaimOwnership::Verdict::kNoPresence:
            refused_claim(ClaimRefusal::kNoPresence, c.robot_id, sender);
            continue;
        }
        if (c.robot_id == options.robot_id) continue;  // our own, credited to ourselves
        // from the teammate's own participant, but still looked at before it moves anything here
        if (const auto why = claim_malformed(c, options.colour_classes)) {
          refused_claim(ClaimRefusal::kMalformed, c.robot_id, sender, *why);
          continue;
        }
        note_credited(c);
        PeerClaim p = peer_from_wire(c);
        freshness.heard(p.sim_time_s);
        auto it = peers.find(p.robot_id);
        // newer replaces older; a claim far behind the kept one means the sim clock restarted (a new sim)
        if (it == peers.end() || p.sim_time_s >= it->second.sim_time_s ||
            p.sim_time_s < it->second.sim_time_s - kClockRestart_s || c.session != peer_sessions[p.robot_id]) {
          peer_sessions[p.robot_id] = c.session;
          peers[p.robot_id] = std::move(p);
        }
      }
    }
    peer_list.clear();
    for (const auto& [id, p] : peers) peer_list.push_back(p);
  }

  // how many of a teammate's claims this robot credited, against the span of its sequence numbers
  // (claims are numbered from 0 per session: the share says how many reached the assignment)
  struct Credited {
    std::uint64_t session{0};
    std::uint64_t count{0};
    std::uint64_t first_seq{0};
    std::uint64_t last_seq{0};
  };
  void note_credited(const picket_msg_Claim& c) {
    Credited& k = credited[c.robot_id];
    if (k.count == 0 || k.session != c.session) k = {c.session, 0, c.seq, c.seq};
    ++k.count;
    k.first_seq = std::min(k.first_seq, c.seq);
    k.last_seq = std::max(k.last_seq, c.seq);
  }

  // the participant that wrote a sample (nullopt: its writer is no longer matched)
  template <class T>
  static std::optional<ParticipantGuid> sender_of(const wire::Reader<T>& reader, const dds_sample_info_t& info) {
    const auto who = reader.publication_identity(info.publication_handle);
    if (!who) return std::nullopt;
    return who->participant;
  }

  // the pinned sim still has a writer matched by our events or sonar reader (it has not gone away)
  bool pinned_alive() const {
    if (!source.sim()) return false;
    for (dds_instance_handle_t h : events.matched_publications()) {
      if (auto who = events.publication_identity(h); who && who->participant == *source.sim()) return true;
    }
    for (dds_instance_handle_t h : sonar.matched_publications()) {
      if (auto who = sonar.publication_identity(h); who && who->participant == *source.sim()) return true;
    }
    return false;
  }

  double wall_s() const { return std::chrono::duration<double>(Clock::now() - started).count(); }

  // counts a refused sample; one log line per reason and kind of sample at a bounded rate
  void refused(SourceRefusal r, const std::optional<ParticipantGuid>& sender, SampleKind kind, std::uint64_t frame) {
    const auto n = refusal_log.note(r, kind, wall_s());
    if (!n) return;
    spdlog::warn("refused {} {} sample(s) ({}; this one frame {} from participant {}; {} refused in all): only the "
                 "simulator that spawned this robot ({}) is taken", *n, sample_kind_name(kind),
                 source_refusal_name(r), frame,
                 sender ? wire::guid_text(*sender) : std::string("unknown"), source.refused_total(),
                 source.sim() ? wire::guid_text(*source.sim()) : std::string("none yet"));
  }

  // a new simulator session: what the old one said about frames no longer applies
  // a new sim session: its frames, clock and world start again, so nothing of the old one is kept
  void forget_frames() {
    image = {};
    has_image = false;
    image_frame = 0;
    peers.clear();  // teammates' claims of the old world (its sim times would outrank the new ones)
    peer_sessions.clear();
    peer_list.clear();
  }

  // events about this process: a refusal ends it; "spawned"/"taken over" pins the sim whose frames count
  std::optional<int> check_events() {
    auto samples = events.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const picket_msg_SimEvent& e = samples[i];
      const auto sender = sender_of(events, samples.info(i));
      const bool mine = e.robot_id == options.robot_id && e.session == session;
      if (mine && (e.kind == picket_msg_EVENT_SPAWNED || e.kind == picket_msg_EVENT_TAKEN_OVER)) {
        if (!sender) {
          refused(*source.judge_frame(std::nullopt), sender, SampleKind::kEvent, e.frame);  // who wrote it cannot be told
          continue;
        }
        const bool same = source.sim() && *source.sim() == *sender;
        switch (source.on_spawn_event(*sender, !same && pinned_alive())) {
          case PinChange::kFirst:
            spdlog::info("following the simulator participant {}", wire::guid_text(*sender));
            break;
          case PinChange::kNewSim:
            spdlog::info("a new simulator session (participant {}, sim session {}): following it, frame numbers "
                         "start again", wire::guid_text(*sender), source.sim_sessions());
            forget_frames();
            break;
          case PinChange::kRefused:
            refused(SourceRefusal::kForeignEvent, sender, SampleKind::kEvent, e.frame);
            continue;
          case PinChange::kSame: break;
        }
        freshness.heard(sim_seconds(e.sim_time_ns));
        spdlog::info("{}", e.detail);
        continue;
      }
      const bool from_sim = sender && source.sim() && *source.sim() == *sender;
      if (!from_sim) {
        if (auto why = source.judge_event(sender, pinned_alive())) {
          refused(*why, sender, SampleKind::kEvent, e.frame);
          continue;
        }
      }
      freshness.heard(sim_seconds(e.sim_time_ns));
      if (!mine) continue;
      if (e.kind == picket_msg_EVENT_DUPLICATE_REFUSED) {
        spdlog::error("the simulator refused this process: {}", e.detail);
        return kExitDuplicate;
      }
      if (e.kind == picket_msg_EVENT_SPAWN_FAILED) {
        spdlog::error("the simulator could not place robot {}: {}", options.robot_id, e.detail);
        return kExitSpawnFailed;
      }
    }
    return std::nullopt;
  }

  // a frame came from another participant than the pinned sim while no sim is pinned or the pinned one is
  // gone (a first start, a sim restart): the new sim's spawn announcement (reliable, written before its
  // first frame) is usually on its way; wait for it a little rather than drop the frame
  std::optional<int> await_sim(const wire::LoanedSamples<picket_msg_SonarScan>& samples) {
    bool other = false;
    for (std::size_t i = 0; i < samples.size() && !other; ++i) {
      if (!samples.info(i).valid_data) continue;
      const auto sender = sender_of(sonar, samples.info(i));
      other = sender && (!source.sim() || *sender != *source.sim());
    }
    if (!other || (source.sim() && pinned_alive())) return std::nullopt;
    const auto before = source.sim();
    const auto deadline = Clock::now() + kAwaitSimTimeout;
    while (source.sim() == before && Clock::now() < deadline && !shutdown.requested()) {
      if (auto code = check_events()) return code;
      if (source.sim() == before) events.wait(DDS_MSECS(10));
    }
    return std::nullopt;
  }

  // a sensor sample from the pinned sim? (counted and logged when not)
  template <class T>
  bool admit(const wire::Reader<T>& reader, const dds_sample_info_t& info, SampleKind kind, std::uint64_t frame) {
    const auto sender = sender_of(reader, info);
    const auto why = source.judge_frame(sender);
    if (!why) return true;
    refused(*why, sender, kind, frame);
    return false;
  }

  // keeps the newest RGB-D frame from the pinned sim (its loan is held until a newer one arrives)
  void take_rgbd() {
    auto samples = rgbd.take();
    std::vector<bool> ok(samples.size(), false);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      ok[i] = admit(rgbd, samples.info(i), SampleKind::kRgbd, samples[i].frame);
      if (ok[i]) freshness.heard(sim_seconds(samples[i].sim_time_ns));
    }
    for (std::size_t i = samples.size(); i-- > 0;) {
      if (!ok[i]) continue;
      if (!has_image || samples[i].frame >= image_frame) {
        image_frame = samples[i].frame;
        image_index = i;
        image = std::move(samples);
        has_image = true;
      }
      break;
    }
  }

  // the newest image, or an empty view when there is none or it is stale beside the sonar frame
  ImageView image_view(double scan_time_s) const {
    if (!has_image) return {};
    const picket_msg_RgbdFrame& f = image[image_index];
    if (scan_time_s - sim_seconds(f.sim_time_ns) > options.stale_limit_s) return {};
    return view_from_wire(f);
  }

  void on_sonar(const picket_msg_SonarScan& s) {
    const SonarScan scan = scan_from_wire(s);
    take_rgbd();
    take_claims();
    const ImageView view = image_view(scan.sim_time_s);
    const Freshness fresh = freshness.judge(scan.sim_time_s);
    const auto t0 = Clock::now();
    policy->observe_fleet(options.robot_id, peer_list);
    const Decision d = policy->decide(scan, view);
    const float us = static_cast<float>(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    // a stale frame: slow, then stop (failsafe), and say so once per stale spell
    WheelCommand sent = d.wheels;
    Mode mode = d.mode;
    if (fresh.stale) {
      sent.left_rad_s *= fresh.speed_scale;
      sent.right_rad_s *= fresh.speed_scale;
      if (fresh.speed_scale <= 0.0) mode = Mode::kFailsafe;
      if (!stale_spell) {
        spdlog::warn("frame {} is {:.3f} s behind the newest sim time heard (limit {:.3f} s): slowing, stopping "
                     "beyond {:.3f} s", s.frame, fresh.age_s, options.stale_limit_s, options.stale_stop_s);
        stale_spell = true;
      }
    } else if (stale_spell) {
      spdlog::info("frames are fresh again (frame {}); {} stale so far", s.frame, freshness.stale_frames());
      stale_spell = false;
    }
    command(s.frame, sent.left_rad_s, sent.right_rad_s);
    claim(d, scan, view, mode, sent, us);
    ++frames_answered;
    if (d.target != last_target) {
      spdlog::info("frame {}: {} -> {}", s.frame, last_target.value_or("nobody"), d.target.value_or("nobody"));
      last_target = d.target;
    }
  }

  int run() {
    policy_name = std::string(policy->name());
    if (auto pid = live_owner_pid()) {
      spdlog::error("robot {} is already live (driven by pid {}); not starting a second one", options.robot_id,
                    *pid);
      return kExitDuplicate;
    }
    announce();
    spdlog::info("robot {} up: policy {}, session {:016x}", options.robot_id, policy_name, session);
    auto last_frame = Clock::now();
    bool failsafe = false;
    bool ever = false;
    std::uint64_t last_answered = 0;
    while (!shutdown.requested()) {
      waitset.wait(DDS_MSECS(100));
      if (auto code = check_events()) return *code;
      if (source.candidate() && source.promote_candidate(pinned_alive())) {
        spdlog::info("the simulator this robot followed is gone; following participant {}, which announced this "
                     "robot's spawn meanwhile (sim session {})", wire::guid_text(*source.sim()), source.sim_sessions());
        forget_frames();
      }
      auto samples = sonar.take();
      if (auto code = await_sim(samples)) return *code;
      std::vector<bool> ok(samples.size(), false);
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!samples.info(i).valid_data) continue;
        ok[i] = admit(sonar, samples.info(i), SampleKind::kSonar, samples[i].frame);
        if (ok[i]) freshness.heard(sim_seconds(samples[i].sim_time_ns));
      }
      // act on the newest scan of the sim only: an old frame is not worth answering
      for (std::size_t i = samples.size(); i-- > 0;) {
        if (!ok[i]) continue;
        if (ever && samples[i].frame == last_answered) break;
        if (failsafe) {
          spdlog::info("sensor frames are back (frame {}); resuming", samples[i].frame);
          failsafe = false;
        }
        on_sonar(samples[i]);
        last_answered = samples[i].frame;
        ever = true;
        last_frame = Clock::now();
        break;
      }
      const double silent_s = std::chrono::duration<double>(Clock::now() - last_frame).count();
      if (!failsafe && silent_s > options.frame_timeout_s) {
        spdlog::warn("no sensor frame for {:.1f} s: commanding zero and waiting for the simulator", silent_s);
        command(last_answered, 0.0, 0.0);
        failsafe = true;
      }
    }
    // a stopping robot commands zero
    command(last_answered, 0.0, 0.0);
    spdlog::info("stopping on signal {} after {} frames; sent a zero command", shutdown.signal_number(),
                 frames_answered);
    spdlog::info("claims: {} on fleet/telemetry, {} to teammates on fleet/claims (every {} frames and on a change)",
                 telemetry_sent, claims_sent, cadence.every());
    const auto claims_refused_total = claims_refused[0] + claims_refused[1] + claims_refused[2] + claims_refused[3];
    if (claims_refused_total > 0) {
      spdlog::info("teammate claims refused: not_owner {}, no_presence {}, unknown_writer {}, malformed {}",
                   claims_refused[0], claims_refused[1], claims_refused[2], claims_refused[3]);
    }
    for (const auto& [id, k] : credited) {
      const std::uint64_t span = k.last_seq - k.first_seq + 1;
      spdlog::info("teammate claims credited: robot {} {} of seq {}..{} ({:.1f} %)", id, k.count, k.first_seq,
                   k.last_seq, 100.0 * static_cast<double>(k.count) / static_cast<double>(span));
    }
    if (source.refused_total() > 0) {
      spdlog::info("samples refused by source: not_the_sim {}, before_sim {}, unknown_writer {}, foreign_event {}",
                   source.refused(SourceRefusal::kNotTheSim), source.refused(SourceRefusal::kBeforeSim),
                   source.refused(SourceRefusal::kUnknownWriter), source.refused(SourceRefusal::kForeignEvent));
    }
    // the zero command and the last claim reach the sim, the teammates and the monitor before the participant
    // goes (as the sim does at its exit); a reader that is gone cannot acknowledge, so each wait is bounded
    const bool wheels_acked = wheels.wait_for_acks(kExitAckTimeout);
    const bool claims_acked = claims.wait_for_acks(kExitAckTimeout) && telemetry.wait_for_acks(kExitAckTimeout);
    if (!wheels_acked || !claims_acked) {
      spdlog::warn("at exit, not every reader acknowledged within {} s: zero command {}, last claims {}",
                   kExitAckTimeout / DDS_NSECS_IN_SEC, wheels_acked ? "acked" : "not acked",
                   claims_acked ? "acked" : "not acked");
    }
    return kExitOk;
  }

  NodeOptions options;
  std::unique_ptr<Policy> policy;
  wire::ShutdownSignal& shutdown;
  std::uint64_t session;
  std::string policy_name;
  // who owns each robot id's presence (whose claims are credited); its filter on fleet_claims runs on
  // Cyclone's threads, so it is declared (and lives) before the reader
  common::ClaimGate gate{true};
  wire::Participant participant;
  wire::WaitSet waitset;
  wire::Reader<picket_msg_RobotPresence> presence_reader;
  wire::Writer<picket_msg_RobotPresence> presence_writer;
  wire::Reader<picket_msg_SimEvent> events;
  wire::Reader<picket_msg_SonarScan> sonar;
  wire::Reader<picket_msg_RgbdFrame> rgbd;
  wire::Writer<picket_msg_WheelCommand> wheels;
  wire::Writer<picket_msg_Claim> claims;     // fleet/claims: to the teammates, at the cadence's pace
  wire::Writer<picket_msg_Claim> telemetry;  // fleet/telemetry: every frame's claim, for the monitor
  wire::Reader<picket_msg_Claim> fleet_claims;
  FrameFreshness freshness;
  ClaimCadence cadence;  // when this frame's claim also goes to the teammates
  FrameSource source;
  RefusalLog refusal_log;
  std::map<std::uint32_t, Credited> credited;  // per teammate, its current session
  std::array<std::uint64_t, kClaimRefusalCount> claims_refused{};
  // per reason: refused since its last log line, and when that was
  std::array<std::uint64_t, kClaimRefusalCount> claims_refused_pending{};
  std::array<double, kClaimRefusalCount> claims_last_log{-1e300, -1e300, -1e300, -1e300};
  Clock::time_point started{Clock::now()};
  bool stale_spell{false};
  std::map<std::uint32_t, PeerClaim> peers;
  std::map<std::uint32_t, std::uint64_t> peer_sessions;
  std::vector<PeerClaim> peer_list;
  wire::LoanedSamples<picket_msg_RgbdFrame> image;
  std::size_t image_index{0};
  std::uint64_t image_frame{0};
  bool has_image{false};
  std::uint64_t frames_answered{0};
  std::uint64_t claims_sent{0};     // on fleet/claims (its seq)
  std::uint64_t telemetry_sent{0};  // on fleet/telemetry (its seq)
  std::optional<std::string> last_target;
};

RobotNode::RobotNode(NodeOptions options, std::unique_ptr<Policy> policy, wire::ShutdownSignal& shutdown)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(policy), shutdown)) {}
RobotNode::~RobotNode() = default;
int RobotNode::run() { return impl_->run(); }

}  // namespace picket::robot
