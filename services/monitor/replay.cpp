#include "replay.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>

#include "cdr_decode.hpp"
#include "claim_intake.hpp"
#include "picket/monitor/plot_runner.hpp"
#include "picket/monitor/report.hpp"
#include "picket/monitor/status_json.hpp"
#include "picket/recorder/mcap_reader.hpp"
#include "picket/wire/topics.hpp"
#include "truth_admission.hpp"
#include "wire_convert.hpp"

namespace picket::monitor {
namespace {

using recorder::McapChannel;
using recorder::McapMessage;

// as live (monitor_node.cpp, claim_intake.cpp)
constexpr double kSimSilence_s = 2.0;
constexpr double kPresenceGrace_s = 2.0;

std::optional<std::array<std::uint8_t, 16>> guid_of(const McapChannel& c, const std::string& key) {
  const auto it = c.metadata.find(key);
  if (it == c.metadata.end() || it->second.size() != 32) return std::nullopt;
  std::array<std::uint8_t, 16> g{};
  for (std::size_t i = 0; i < 16; ++i) g[i] = static_cast<std::uint8_t>(std::stoul(it->second.substr(2 * i, 2), nullptr, 16));
  return g;
}

class Replay {
 public:
  Replay(const MonitorOptions& options, scenario::Scenario scenario, std::string scenario_label,
         const std::map<std::uint16_t, std::uint64_t>& last_heard, std::string_view claims_topic)
      : options_(options),
        scenario_(std::move(scenario)),
        scenario_label_(std::move(scenario_label)),
        metrics_(scenario_),
        truth_source_(kSimSilence_s, scenario_.sonar.period_s),
        last_heard_(last_heard),
        claims_topic_(claims_topic) {}

  void message(const McapChannel& c, const McapMessage& m) {
    if (first_ns_ == 0) first_ns_ = m.log_time;
    now_s_ = static_cast<double>(m.log_time - std::min(m.log_time, first_ns_)) * 1e-9;
    now_ns_ = m.log_time;
    expire_waiting(false);
    if (c.topic == wire::kSimTruthTopic) truth(c, m);
    else if (c.topic == wire::kFleetRobotsTopic) presence(c, m);
    else if (c.topic == claims_topic_) claim(c, m);
    else if (c.topic == wire::kSimEventsTopic) event(c, m);
  }

  bool finish(const std::filesystem::path& file) {
    expire_waiting(true);
    const RunSummary summary = metrics_.summary();
    bool ok = true;
    try {
      write_data_files(options_.out_dir, summary, metrics_);
    } catch (const std::exception& e) {
      spdlog::error("report: {}", e.what());
      ok = false;
    }
    ReportContext ctx;
    ctx.scenario_file = scenario_label_;
    ctx.end_reason = "replayed from " + file.string();
    ctx.video_note = "no video from a replay";
    ctx.plot_note = "the monitor ran with --no-plots";
    auto write = [&] {
      try {
        write_report(options_.out_dir, summary, metrics_, ctx);
      } catch (const std::exception& e) {
        spdlog::error("report: {}", e.what());
        ok = false;
      }
    };
    write();
    if (options_.plots) {
      const PlotOutcome plots = run_plot_script(options_.plot_script, options_.out_dir, std::chrono::seconds(180));
      ctx.plots = plots.plots;
      ctx.plot_note = plots.note;
      write();
    }
    if (undecodable_ > 0) spdlog::warn("{} recorded messages could not be decoded and were left out", undecodable_);
    spdlog::info("replay: {} frames, {:.1f} s sim time, collisions {}, coverage {:.2f}, followed {:.2f}; {}",
                 summary.frames, std::isfinite(summary.last_t_s) ? summary.last_t_s : 0.0, summary.collisions.total(),
                 summary.coverage_mean, summary.followed_mean, (options_.out_dir / "report.md").string());
    return ok;
  }

 private:
  template <class T>
  std::optional<recorder::DecodedSample> decode(const McapMessage& m) {
    std::string error;
    auto d = recorder::decode_cdr(wire::TypeSupport<T>::descriptor(), m.data, error);
    if (!d && (++undecodable_ == 1 || undecodable_ % 1000 == 0)) spdlog::warn("replay: {} undecodable: {}", undecodable_, error);
    return d;
  }
  bool heard_later(std::uint16_t channel) const {
    const auto it = last_heard_.find(channel);
    return it != last_heard_.end() && it->second > now_ns_;
  }

  void truth(const McapChannel& c, const McapMessage& m) {
    auto d = decode<picket_msg_WorldTruth>(m);
    if (!d) return;
    TruthWriter from;
    from.key = c.id;
    from.writer = guid_of(c, "dds_writer_guid");  // none: a writer gone before the recorder could ask
    from.participant = guid_of(c, "dds_participant_guid");
    const auto heard = [&] { return heard_later(static_cast<std::uint16_t>(believed_.key)); };
    auto a = admit_truth_sample(truth_source_, believed_, metrics_, d->as<picket_msg_WorldTruth>(), from, now_s_, heard,
                                events_refused_);
    if (a) metrics_.add_truth(a->frame);
  }

  void presence(const McapChannel& c, const McapMessage& m) {
    auto d = decode<picket_msg_RobotPresence>(m);
    const auto sender = guid_of(c, "dds_participant_guid");
    if (!d || !sender) return;
    const std::uint32_t id = d->as<picket_msg_RobotPresence>().robot_id;
    bool owner_alive = false;
    if (const auto w = ownership_.owner_writer(id)) owner_alive = heard_later(static_cast<std::uint16_t>(*w)) || *w == c.id;
    (void)ownership_.add_presence(id, *sender, owner_alive, c.id);
    judge_waiting();
  }

  void claim(const McapChannel& c, const McapMessage& m) {
    auto d = decode<picket_msg_Claim>(m);
    if (!d) return;
    const auto& msg = d->as<picket_msg_Claim>();
    if (const auto bad = claim_out_of_bounds(msg)) {
      metrics_.add_refused_claim(msg.robot_id, *bad);
      return;
    }
    const auto sender = guid_of(c, "dds_participant_guid");
    if (!sender) {
      metrics_.add_refused_claim(msg.robot_id, "unknown_writer");
      return;
    }
    ClaimSample claim = to_claim(msg);
    switch (ownership_.judge(claim.robot_id, *sender)) {
      case ClaimOwnership::Verdict::kCredit: credit(std::move(claim)); break;
      case ClaimOwnership::Verdict::kNotOwner: metrics_.add_refused_claim(claim.robot_id, "not_owner"); break;
      case ClaimOwnership::Verdict::kNoPresence: waiting_.push_back({std::move(claim), *sender, now_s_}); break;
    }
  }

  void credit(ClaimSample claim) {
    claim.frame = truth_source_.map_frame(claim.frame);
    claim.t_s = truth_source_.map_time(claim.t_s);
    metrics_.add_claim(claim);
  }

  void judge_waiting() {
    std::deque<Waiting> still;
    for (auto& w : waiting_) {
      const auto v = ownership_.judge(w.claim.robot_id, w.sender);
      if (v == ClaimOwnership::Verdict::kCredit) credit(std::move(w.claim));
      else if (v == ClaimOwnership::Verdict::kNotOwner) metrics_.add_refused_claim(w.claim.robot_id, "not_owner");
      else still.push_back(std::move(w));
    }
    waiting_ = std::move(still);
  }

  void expire_waiting(bool all) {
    while (!waiting_.empty() && (all || now_s_ - waiting_.front().since_s > kPresenceGrace_s)) {
      metrics_.add_refused_claim(waiting_.front().claim.robot_id, "no_presence");
      waiting_.pop_front();
    }
  }

  void event(const McapChannel& c, const McapMessage& m) {
    auto d = decode<picket_msg_SimEvent>(m);
    if (!d) return;
    const auto who = guid_of(c, "dds_participant_guid");
    bool believed = !believed_.participant || (who && *who == *believed_.participant) ||
                    !heard_later(static_cast<std::uint16_t>(believed_.key));
    if (!believed) {
      ++events_refused_;
      metrics_.set_truth_refused(truth_source_.refused_total() + events_refused_);
      return;
    }
    EventSample event = to_event(d->as<picket_msg_SimEvent>());
    event.t_s = truth_source_.map_time(event.t_s);
    event.frame = truth_source_.map_frame(event.frame);
    metrics_.add_event(event);
  }

  struct Waiting {
    ClaimSample claim;
    ParticipantKey sender;
    double since_s;
  };
  MonitorOptions options_;
  scenario::Scenario scenario_;
  std::string scenario_label_;  // the file, or where in the recording its text came from
  RunMetrics metrics_;
  TruthSource truth_source_;
  ClaimOwnership ownership_;
  const std::map<std::uint16_t, std::uint64_t>& last_heard_;
  std::string_view claims_topic_;  // where every decision is (fleet/telemetry; fleet/claims in older recordings)
  BelievedSim believed_;  // the believed sim's channel and participant
  std::deque<Waiting> waiting_;
  std::uint64_t first_ns_{0};
  std::uint64_t now_ns_{0};
  double now_s_{0.0};
  std::uint64_t events_refused_{0};
  std::uint64_t undecodable_{0};
};

}  // namespace

bool replay_recording(const MonitorOptions& options, const std::filesystem::path& file) {
  std::filesystem::create_directories(options.out_dir);
  // pass 1: when each writer was last heard (what DDS matching told the live monitor)
  std::map<std::uint16_t, std::uint64_t> last_heard;
  bool has_telemetry = false;
  const recorder::McapReadResult first = recorder::read_mcap(file, [&](const McapChannel& c, const McapMessage& m) {
    auto& t = last_heard[c.id];
    t = std::max(t, m.log_time);
    has_telemetry = has_telemetry || c.topic == wire::kFleetTelemetryTopic;
  });
  if (!first.complete) {
    spdlog::warn("{} is not closed ({}); replaying its {} messages up to the last complete chunk", file.string(),
                 first.truncation, first.messages);
  }
  spdlog::info("replaying {} ({} messages, {} chunks, {} channels) into {}", file.string(), first.messages,
               first.chunks, first.channels.size(), options.out_dir.string());
  // the scenario: --scenario when given, else the text picket-record stored (its "picket_scenario" record)
  scenario::Scenario scenario;
  std::string label = options.scenario_file.string();
  if (!options.scenario_file.empty()) {
    scenario = scenario::load_scenario(options.scenario_file);
  } else {
    const auto it = std::find(first.metadata_names.begin(), first.metadata_names.end(), "picket_scenario");
    const auto* rec = it == first.metadata_names.end() ? nullptr : &first.metadata[static_cast<std::size_t>(it - first.metadata_names.begin())];
    if (rec == nullptr || !rec->contains("yaml")) {
      throw std::runtime_error(file.string() + " carries no scenario (recorded without picket-record --scenario): "
                               "give it with --scenario");
    }
    const std::string recorded = rec->contains("file") ? rec->at("file") : std::string("scenario.yaml");
    // labelled by the file it was read from, so its name (the file's stem when the text names none) is the same
    scenario = scenario::parse_scenario(rec->at("yaml"), recorded);
    label = recorded + " (as stored in " + file.string() + ")";
    spdlog::info("replay: scenario '{}' from the recording ({})", scenario.name, recorded);
  }
  // every decision is on fleet/telemetry; a recording made before that topic existed has them on fleet/claims
  const std::string_view claims_topic = has_telemetry ? wire::kFleetTelemetryTopic : wire::kFleetClaimsTopic;
  if (!has_telemetry) spdlog::info("replay: no fleet/telemetry in {}: the claims are read from fleet/claims", file.string());
  Replay replay(options, std::move(scenario), label, last_heard, claims_topic);
  (void)recorder::read_mcap(file, [&](const McapChannel& c, const McapMessage& m) { replay.message(c, m); });
  return replay.finish(file);
}

}  // namespace picket::monitor
