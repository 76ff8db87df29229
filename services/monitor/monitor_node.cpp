#include "monitor_node.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <algorithm>
#include <exception>

#include <opencv2/core.hpp>

#include "picket/monitor/plot_runner.hpp"
#include "picket/robot/policy_config.hpp"
#include "picket/monitor/report.hpp"
#include "picket/monitor/status_json.hpp"
#include "truth_admission.hpp"
#include "wire_convert.hpp"

namespace picket::monitor {
namespace {

using Clock = std::chrono::steady_clock;

// how long one wait for truth blocks before the loop looks at everything else
constexpr dds_duration_t kWaitTimeout = DDS_MSECS(50);
// after the sim says it is stopping, the last truth frames still in flight are taken this long
constexpr auto kStopDrain = std::chrono::milliseconds(300);
constexpr auto kStatusPeriod = std::chrono::seconds(1);
constexpr auto kProgressPeriod = std::chrono::seconds(5);
// partial metrics.json and report.md: every this much sim time, at most once per kPartialWall
constexpr double kPartialSim_s = 5.0;
constexpr auto kPartialWall = std::chrono::seconds(2);
// a new simulator's truth is believed only after the old one left and was silent this long (wall)
constexpr double kSimSilence_s = 2.0;
// the plot script's time bound
constexpr auto kPlotTimeout = std::chrono::seconds(180);
// samples taken per call
constexpr std::size_t kTakeBatch = 32;
// the video: 960 x 540, the top-down view above a 110-pixel camera strip
constexpr int kVideoWidth = 960;
constexpr int kVideoHeight = 540;
constexpr int kStripHeight = 110;
// video frames that fail to draw before the video is given up
constexpr int kMaxVideoErrors = 20;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

struct MonitorNode::RobotSensors {
  // `camera`: whether this robot's images are read at all (only when the strip can show its tiles)
  RobotSensors(const wire::Participant& p, std::uint32_t id, bool camera)
      : rgbd(camera ? std::make_unique<wire::Reader<picket_msg_RgbdFrame>>(p, wire::rgbd_topic(id), wire::Profile::kSensor)
                    : nullptr),
        sonar(p, wire::sonar_topic(id), wire::Profile::kSensor) {}
  std::unique_ptr<wire::Reader<picket_msg_RgbdFrame>> rgbd;
  wire::Reader<picket_msg_SonarScan> sonar;
};

MonitorNode::MonitorNode(const MonitorOptions& options, wire::ShutdownSignal& shutdown)
    : options_(options),
      shutdown_(shutdown),
      scenario_(scenario::load_scenario(options.scenario_file)),
      metrics_(scenario_),
      started_(Clock::now()),
      participant_(),
      truth_reader_(participant_, std::string(wire::kSimTruthTopic), wire::Profile::kTruth),
      event_reader_(participant_, std::string(wire::kSimEventsTopic), wire::Profile::kEvent),
      intake_(std::make_unique<ClaimIntake>(participant_)),
      truth_source_(kSimSilence_s, scenario_.sonar.period_s) {
  shutdown_.attach(participant_.handle(), truth_reader_.waitset());
  std::filesystem::create_directories(options_.out_dir);
  if (options_.video) {
    try {
      const double fps = 1.0 / std::max(scenario_.sonar.period_s, 1e-3);
      video_ = std::make_unique<VideoRecorder>(options_.out_dir, fps, cv::Size(kVideoWidth, kVideoHeight));
      top_down_ = std::make_unique<TopDownRenderer>(scenario_, cv::Rect(0, 0, kVideoWidth, kVideoHeight - kStripHeight));
      spdlog::info("video: {} ({}, {:.3f} fps, {}x{})", (options_.out_dir / video_->file_name()).string(), video_->codec(),
                   fps, kVideoWidth, kVideoHeight);
      const robot::PolicyConfig robot_config = options_.robot_config.empty()
                                                   ? robot::PolicyConfig{}
                                                   : robot::load_policy_config(options_.robot_config.string());
      masks_ = std::make_unique<RobotMasks>(
          options_.policy, robot_config, scenario_.intruders,
          options_.robot_config.empty() ? std::string("default config") : options_.robot_config.filename().string());
      mask_note_ = masks_->note();
    } catch (const std::exception& e) {
      video_note_ = std::string("no video: ") + e.what();
      spdlog::warn("{}", video_note_);
      video_.reset();
    }
  }
  spdlog::info("watching scenario '{}' ({}); writing to {}; visibility threshold {} pixels", scenario_.name,
               options_.scenario_file.string(), options_.out_dir.string(), metrics_.config().min_visible_pixels);
}

MonitorNode::~MonitorNode() = default;

std::string MonitorNode::run() {
  auto next_status = Clock::now();
  auto next_progress = Clock::now() + kProgressPeriod;
  for (;;) {
    if (shutdown_.requested()) {
      const int sig = shutdown_.signal_number();
      return sig > 0 ? std::string("signal ") + sigabbrev_np(sig) : std::string("shutdown requested");
    }
    truth_reader_.wait(kWaitTimeout);
    drain_claims();
    drain_truth();
    drain_events();
    const auto now = Clock::now();
    if (stopping_at_ && now - *stopping_at_ >= kStopDrain) return "the sim is stopping";
    if (options_.duration_s > 0.0 && metrics_.frames() > 0 && metrics_.sim_time_s() >= options_.duration_s) {
      return fmt::format("--duration {:g} s of sim time reached", options_.duration_s);
    }
    if (last_truth_at_ && seconds_since(*last_truth_at_) > options_.idle_timeout_s) {
      return fmt::format("no truth for {:g} s", options_.idle_timeout_s);
    }
    if (now >= next_status) {
      write_status(false);
      next_status = now + kStatusPeriod;
    }
    if (now >= next_progress) {
      log_progress();
      next_progress = now + kProgressPeriod;
    }
    if (metrics_.frames() > 0 && metrics_.sim_time_s() >= next_partial_sim_s_ && now >= next_partial_wall_) {
      write_partial();
      next_partial_sim_s_ = metrics_.sim_time_s() + kPartialSim_s;
      next_partial_wall_ = now + kPartialWall;
    }
  }
}

ReportContext MonitorNode::report_context(const std::string& end_reason) const {
  ReportContext ctx;
  ctx.scenario_file = options_.scenario_file.string();
  ctx.end_reason = end_reason;
  ctx.wall_duration_s = seconds_since(started_);
  if (video_) {
    ctx.video_file = video_->file_name();
    ctx.video_note = std::to_string(video_->frames_written()) + " frames, " + video_->codec() + ", " +
                     std::to_string(video_->frames_dropped()) + " dropped";
  } else {
    ctx.video_note = options_.video ? video_note_ : "run the monitor with --video for one";
  }
  ctx.mask_note = mask_note_;
  ctx.writes_note = writes_.summary();
  return ctx;
}

void MonitorNode::note_write(const char* file, const std::exception* error) {
  const double unix_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  if (error == nullptr) {
    // the first write that works after a stretch of failures: the log says what the stretch lost
    if (writes_.succeeded(unix_s)) spdlog::warn("writing works again: {}", writes_.summary());
    return;
  }
  const double sim_s = metrics_.frames() > 0 ? metrics_.sim_time_s() : 0.0;
  if (writes_.failed(file, error->what(), unix_s, sim_s)) {
    // logged once per stretch: a full disk would otherwise fill the log (on the same disk) every second
    spdlog::error("cannot write {}: {}; the metrics stay in memory, writes are retried (said again when they work)",
                  file, error->what());
  }
}

void MonitorNode::write_partial() {
  try {
    const RunSummary summary = metrics_.summary();
    write_metrics_file(options_.out_dir, summary, metrics_, true, writes_.json());
    ReportContext ctx = report_context("still running");
    ctx.partial = true;
    ctx.plot_note = "drawn at the end of the run";
    write_report(options_.out_dir, summary, metrics_, ctx);
    note_write("metrics.json + report.md (partial)", nullptr);
  } catch (const std::exception& e) {
    note_write("metrics.json + report.md (partial)", &e);
  }
}

std::optional<AdmittedTruth> MonitorNode::admit_truth(const picket_msg_WorldTruth& msg,
                                                     const dds_sample_info_t& info) {
  TruthWriter from;
  from.key = info.publication_handle;
  if (const auto who = truth_reader_.publication_identity(info.publication_handle)) {
    from.writer = who->writer;
    from.participant = who->participant;
  }
  const auto believed_matched = [&] {
    const auto matched = truth_reader_.matched_publications();
    return std::find(matched.begin(), matched.end(), believed_.key) != matched.end();
  };
  auto admitted = admit_truth_sample(truth_source_, believed_, metrics_, msg, from, seconds_since(started_),
                                     believed_matched, events_refused_);
  if (admitted && admitted->new_segment && truth_source_.segments().back().index > 0) {
    stopping_at_.reset();  // the old sim's "stopping" was a restart
  }
  return admitted;
}

bool MonitorNode::from_believed_sim(const dds_sample_info_t& info) const {
  // asked for every event, so the writer's identity is cached while it is matched: the sim's last event
  // ("stopping") is often read after the sim has left
  const auto who = event_reader_.publication_identity(info.publication_handle);
  if (!believed_.participant) return true;  // before the first truth: nothing to compare with yet
  if (!who) {
    // a writer gone before its identity was read: believed only once the believed sim has left too (its
    // last words), never while the sim is there
    const auto matched = truth_reader_.matched_publications();
    return std::find(matched.begin(), matched.end(), believed_.key) == matched.end();
  }
  if (who->participant == *believed_.participant) return true;
  // a restarted sim speaks on sim/events before its first truth: believed once the old sim has left
  const auto matched = truth_reader_.matched_publications();
  return std::find(matched.begin(), matched.end(), believed_.key) == matched.end();
}

void MonitorNode::drain_truth() {
  for (;;) {
    auto samples = truth_reader_.take(kTakeBatch);
    if (samples.empty()) return;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const picket_msg_WorldTruth& msg = samples[i];
      auto admitted = admit_truth(msg, samples.info(i));
      if (!admitted) continue;
      // on the run's timeline: a restarted sim counts from zero again
      TruthFrame frame = std::move(admitted->frame);
      if (metrics_.frames() == 0) {
        spdlog::info("first truth: frame {}, sim time {:.2f} s, {} bodies", frame.frame, frame.t_s, frame.bodies.size());
        if (msg.scenario != nullptr && scenario_.name != msg.scenario) {
          spdlog::warn("the sim runs scenario '{}' but the monitor loaded '{}'", msg.scenario, scenario_.name);
        }
      }
      last_truth_at_ = Clock::now();
      drain_claims();  // the claims read meanwhile go in first: they may decide on earlier frames
      metrics_.add_truth(frame);
      if (video_) {
        ensure_sensor_readers(frame);
        drain_sensors();
        render_video_frame();
      }
    }
  }
}

void MonitorNode::drain_claims() {
  ClaimIntake::Batch batch = intake_->take();
  for (const auto& [id, reason] : batch.refused) metrics_.add_refused_claim(id, reason);
  if (!batch.credited.empty()) {
    const auto now = Clock::now();
    for (auto& claim : batch.credited) {
      claim_at_[claim.robot_id] = now;
      claim.frame = truth_source_.map_frame(claim.frame);  // the current sim's frames, on the run's timeline
      claim.t_s = truth_source_.map_time(claim.t_s);
      metrics_.add_claim(claim);
    }
  }
}

void MonitorNode::drain_events() {
  for (;;) {
    auto samples = event_reader_.take(kTakeBatch);
    if (samples.empty()) return;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      if (!from_believed_sim(samples.info(i))) {
        if (++events_refused_ == 1 || events_refused_ % 1000 == 0) {
          spdlog::warn("events: {} refused from a participant other than the simulator's; not counted", events_refused_);
        }
        metrics_.set_truth_refused(truth_source_.refused_total() + events_refused_);
        continue;
      }
      EventSample event = to_event(samples[i]);
      event.t_s = truth_source_.map_time(event.t_s);
      event.frame = truth_source_.map_frame(event.frame);
      metrics_.add_event(event);
      // stopped by a signal, the sim may be restarting (picket sim restart): the monitor keeps listening
      // until a new one speaks, its own signal, or the idle timeout; at the end of its duration the run is over
      if (event.kind == "sim_stopping" && !stopping_at_ && event.detail != "stopped by signal") {
        spdlog::info("the sim is stopping (sim time {:.2f} s): {}", event.t_s, event.detail);
        stopping_at_ = Clock::now();
      } else if (event.kind == "sim_stopping") {
        spdlog::info("the sim was stopped by a signal (sim time {:.2f} s): waiting for a restarted sim, a signal "
                     "or {:g} s without truth", event.t_s, options_.idle_timeout_s);
      } else {
        spdlog::debug("event {} at {:.2f} s: robot {} {} {}", event.kind, event.t_s, event.robot_id, event.subject,
                      event.detail);
      }
    }
  }
}

void MonitorNode::ensure_sensor_readers(const TruthFrame& frame) {
  // a fleet too large for the camera strip: its images (160 x 120 x 3 per robot per frame) are not read
  const bool cameras = mosaic_fits(cv::Size(kVideoWidth, kStripHeight),
                                   std::max(scenario_.robots.size(), frame.robots.size()));
  for (const auto& r : frame.robots) {
    if (sensors_.contains(r.robot_id)) continue;
    try {
      sensors_[r.robot_id] = std::make_unique<RobotSensors>(participant_, r.robot_id, cameras);
    } catch (const std::exception& e) {
      // counted, not fatal: the video just lacks this robot's sensors
      ++bad_samples_;
      spdlog::warn("video: no sensor readers for robot {}: {}", r.robot_id, e.what());
      sensors_[r.robot_id] = nullptr;
    }
  }
}

void MonitorNode::drain_sensors() {
  for (auto& [id, s] : sensors_) {
    if (!s) continue;
    for (;;) {
      if (!s->rgbd) break;
      auto samples = s->rgbd->take(4);
      if (samples.empty()) break;
      for (std::size_t i = samples.size(); i-- > 0;) {
        if (!samples.info(i).valid_data) continue;
        CameraImage img = to_camera_image(samples[i]);
        if (img.width_px > 0) images_[id] = std::move(img);
        break;
      }
    }
    for (;;) {
      auto samples = s->sonar.take(8);
      if (samples.empty()) break;
      for (std::size_t i = samples.size(); i-- > 0;) {
        if (!samples.info(i).valid_data) continue;
        sonar_[id] = to_sonar_ranges(samples[i]);
        break;
      }
    }
  }
}

void MonitorNode::render_video_frame() {
  const TruthFrame* truth = metrics_.latest_truth();
  if (truth == nullptr || !video_ || !top_down_) return;
  try {
    TopDownInput input;
    input.truth = truth;
    input.sonar_m = sonar_;
    input.coverage = metrics_.coverage_so_far();
    for (const auto& [id, claim] : metrics_.latest_claims()) {
      if (!claim.target.empty() && metrics_.claim_current(id, truth->frame)) input.following[id] = claim.target;
    }
    cv::Mat canvas(kVideoHeight, kVideoWidth, CV_8UC3);
    top_down_->draw(input, canvas);
    std::map<std::uint32_t, CameraImage> shown;
    for (const auto& r : truth->robots) {
      if (!r.online) continue;
      if (const auto it = images_.find(r.robot_id); it != images_.end()) shown.emplace(r.robot_id, it->second);
      else shown.emplace(r.robot_id, CameraImage{});
    }
    cv::Mat strip = canvas(cv::Rect(0, kVideoHeight - kStripHeight, kVideoWidth, kStripHeight));
    std::map<std::uint32_t, cv::Mat> masks;
    if (masks_ && mosaic_fits(strip.size(), shown.size())) {  // only tiles that will be drawn
      for (const auto& [id, image] : shown) {
        if (image.width_px > 0) masks.emplace(id, masks_->mask(image));
      }
    }
    draw_mosaic(strip, shown, masks, masks_ ? masks_->tile_label() : std::string());
    video_->push(std::move(canvas));
  } catch (const std::exception& e) {
    spdlog::warn("video: frame {} not drawn: {}", truth->frame, e.what());
    if (++video_errors_ >= kMaxVideoErrors) {
      spdlog::error("video: {} frames failed to draw; no more video", video_errors_);
      video_note_ = "stopped after drawing errors";
      top_down_.reset();
    }
  }
}

void MonitorNode::write_status(bool finished) {
  std::map<std::uint32_t, double> ages;
  for (const auto& [id, t] : claim_at_) ages[id] = seconds_since(t);
  const double unix_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  try {
    // written as if it works: a status that lands ends a stretch of failures and says so itself
    WriteHealth if_written = writes_;
    if_written.succeeded(unix_s);
    write_file_atomic(options_.out_dir / "status.json",
                      status_json(metrics_, ages, unix_s, finished, if_written.json()).dump(2) + "\n");
    note_write("status.json", nullptr);
  } catch (const std::exception& e) {
    note_write("status.json", &e);
  }
}

void MonitorNode::log_progress() {
  std::size_t online = 0;
  for (const auto& [id, r] : metrics_.latest_robots()) online += r.online ? 1 : 0;
  if (metrics_.frames() == 0) {
    spdlog::info("waiting for sim/truth ({:.0f} s)", seconds_since(started_));
    return;
  }
  spdlog::info("sim {:.1f} s  rtf {:.2f}  in view {:.2f}  followed {:.2f}  frames {}  robots online {}  claims from {}",
               metrics_.sim_time_s(), metrics_.rtf(), metrics_.coverage_so_far(),
               metrics_.coverage().summary().mean_followed(), metrics_.frames(), online,
               metrics_.latest_claims().size());
}

bool MonitorNode::finish(const std::string& end_reason) {
  bool ok = true;
  spdlog::info("finishing (1/4): taking the last claims, truth and events");
  drain_truth();
  intake_->stop();
  drain_claims();
  drain_events();
  const RunSummary summary = metrics_.summary();
  spdlog::info("finishing (2/4): writing metrics.json and timeseries.json");
  try {
    write_data_files(options_.out_dir, summary, metrics_, writes_.json());
    note_write("metrics.json + timeseries.json", nullptr);
  } catch (const std::exception& e) {
    note_write("metrics.json + timeseries.json", &e);
    spdlog::error("report: {}", e.what());
    ok = false;
  }
  if (video_) {
    spdlog::info("finishing (3/4): closing the video");
    video_->finish();
  }
  ReportContext ctx = report_context(end_reason);
  if (video_) spdlog::info("video: {} ({})", (options_.out_dir / video_->file_name()).string(), ctx.video_note);
  ctx.plot_note = options_.plots ? "being drawn by scripts/plot_run.py (if this stays, the monitor was stopped first)"
                                 : "the monitor ran with --no-plots";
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
    spdlog::info("finishing (4/4): drawing the plots (scripts/plot_run.py)");
    const PlotOutcome plots = run_plot_script(options_.plot_script, options_.out_dir, kPlotTimeout);
    ctx.plots = plots.plots;
    ctx.plot_note = plots.note;
    if (!plots.ok) spdlog::warn("plots: {}", plots.note);
    else spdlog::info("plots: {} written", plots.plots.size());
    write();
  }
  write_status(true);
  spdlog::info(
      "report: {} frames, {:.1f} s sim time, collisions {}, coverage {:.2f}, followed {:.2f}, rtf {:.2f}, latency "
      "p50 {:.2f} ms p99 {:.2f} ms, target choice agrees {:.2f} ({} compared); {}",
      summary.frames, std::isfinite(summary.last_t_s) ? summary.last_t_s : 0.0, summary.collisions.total(),
      summary.coverage_mean, summary.followed_mean, summary.rtf, summary.latency.p50_ms, summary.latency.p99_ms,
      summary.selection.fraction(), summary.selection.compared, (options_.out_dir / "report.md").string());
  if (bad_samples_ > 0) spdlog::warn("{} reader setups failed (see above)", bad_samples_);
  return ok;
}

}  // namespace picket::monitor
