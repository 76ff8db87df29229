// what the run's metrics say, as plain structs: the config they are computed with, the time series
// the plots draw (RunSeries, shared by the metrics that draw one) and the summaries the report prints
// (RunSummary, each metric filling its part)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "picket/monitor/truth_frame.hpp"
#include "picket/monitor/truth_source.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::monitor {

// the thesis's numbers the metrics judge by (picket/thesis/constants.hpp cites them): Algorithm 1's
// midpoint trigger ("obstacles around"), and the search threshold of its reference image ("nothing in view")
inline constexpr double kThesisObstacleRange_m = thesis::kObstacleTrigger_m;
inline constexpr int kThesisSearchPixels = static_cast<int>(thesis::kSearchBelowPixels);
inline constexpr int kThesisImagePixels = static_cast<int>(thesis::kReferenceImagePixels);

// The thesis's 10-of-32768-pixel visibility threshold scaled to a width x height image (at least 1).
std::uint32_t scaled_visibility_pixels(int width_px, int height_px);

// how the metrics are computed; defaults are the brief's and the thesis's constants
struct MetricsConfig {
  double footprint_radius_m{scenario::kPioneerFootprintRadius_m};  // robot footprint circle
  double passage_range_m{kThesisObstacleRange_m};  // both side rays must hit within this: "in the passage"
  std::uint32_t min_visible_pixels{6};   // a view counts as "seen" from this many pixels (160x120 camera)
  double selection_tie_m{0.2};           // true distances closer than this count as a tie (either is right)
  std::uint64_t claim_stale_frames{16};  // a claim older than this (about 1 s) no longer counts as following
  double camera_forward_m{0.05};         // camera ahead of the robot origin (the follow gap is measured from it)
  double moving_speed_m_s{0.02};         // an intruder faster than this is moving (start of Table 4)
  std::size_t window_frames{256};        // truth frames kept to match late claims to their frame
  double follow_table_step_s{4.0};       // Table 4 row spacing (thesis: 1, 5, 9, 13 s)
  std::size_t follow_table_rows{8};      // Table 4 rows at most
};

// A config for this scenario: visibility threshold scaled to its camera, camera offset from it.
MetricsConfig metrics_config_for(const scenario::Scenario& scenario);

// --- time series (what the plots draw) ---

// one claim, evaluated against the truth of its frame
struct FollowPoint {
  double t_s{0.0};                  // the claim's frame time
  std::uint64_t frame{0};           // the claim's frame
  std::string mode;                 // the claim's mode
  std::string target;               // intruder claimed, empty for none
  bool following{false};            // a target and mode pursue or stop
  double centre_distance_m{kNaN};   // robot origin -> target origin, true
  double camera_gap_m{kNaN};        // camera -> target footprint, true (what a range finder measures)
  double claimed_distance_m{kNaN};  // the robot's own estimate
};

// one robot over the run
struct RobotSeries {
  std::vector<double> t_s;          // every truth frame holding this robot's body
  std::vector<double> x_m;          // its origin
  std::vector<double> y_m;          // its origin
  std::vector<double> yaw_rad;      // its heading
  std::vector<double> clearance_m;  // footprint circle -> nearest obstacle/wall/robot surface
  std::vector<double> passage_t_s;  // frames inside the passage region only:
  std::vector<double> left_m;       //   origin -> nearest static surface at +90 deg
  std::vector<double> right_m;      //   origin -> nearest static surface at -90 deg
  std::vector<FollowPoint> follow;  // every claim matched to its truth frame
};

// one moving body other than a robot (intruders, moving obstacles)
struct BodySeries {
  BodyKind kind{BodyKind::kIntruder};  // intruder or obstacle
  std::vector<double> t_s;             // frame times
  std::vector<double> x_m;             // position
  std::vector<double> y_m;             // position
  std::vector<double> path_m;          // path length travelled so far
  std::optional<double> moving_since_s;  // first frame faster than moving_speed_m_s
};

// coverage over time: cumulative fractions after each truth frame
struct CoverageSeries {
  std::vector<double> t_s;                                  // frame times
  std::map<std::string, std::vector<double>> seen;          // per intruder: frames seen / frames so far
  std::map<std::string, std::vector<double>> followed;      // per intruder: frames followed / frames so far
  std::vector<double> mean_seen;                            // mean over intruders of `seen`
};

// --- summaries ---

enum class CollisionType { kRobotObstacle, kRobotWall, kRobotRobot, kRobotIntruder, kOther };
inline constexpr std::size_t kCollisionTypes = 5;
// "robot_obstacle", "robot_wall", "robot_robot", "robot_intruder", "other"
const char* collision_type_name(CollisionType type);

// one contact episode: a pair touching over consecutive truth frames
struct CollisionEpisode {
  std::string a;                                // first body (name order)
  std::string b;                                // second body
  CollisionType type{CollisionType::kOther};    // what touched what
  std::uint64_t first_frame{0};                 // first frame of the episode
  std::uint64_t last_frame{0};                  // last frame of the episode
  double start_s{0.0};                          // sim time of first_frame
  double end_s{0.0};                            // sim time of last_frame
};

struct CollisionSummary {
  std::array<std::size_t, kCollisionTypes> by_type{};  // episodes per CollisionType
  std::vector<CollisionEpisode> episodes;              // all, in order of start
  // episodes that involve a robot (intruder-only contacts are not the fleet's)
  std::size_t total() const;
  std::size_t count(CollisionType type) const { return by_type[static_cast<std::size_t>(type)]; }
};

struct ClearanceStats {
  double min_m{std::numeric_limits<double>::infinity()};  // smallest clearance (negative: footprints overlap)
  std::string nearest;                                    // the body it was measured to
  double at_s{kNaN};                                      // when
};

struct CentringStats {
  std::size_t samples{0};         // truth frames inside the passage
  double first_s{kNaN};           // first of them
  double last_s{kNaN};            // last of them
  double mean_abs_offset_m{kNaN};  // mean |(left - right) / 2|
  double max_abs_offset_m{kNaN};   // max |(left - right) / 2|
  double mean_gap_m{kNaN};        // mean left + right
  double min_gap_m{kNaN};         // narrowest left + right
  double max_gap_m{kNaN};         // widest left + right
};

struct SelectionCounts {
  std::size_t compared{0};            // claims with a target while the camera truly saw an intruder
  std::size_t agreeing{0};            // ... whose target is the truly nearest (ties within selection_tie_m)
  std::size_t strict_agreeing{0};     // ... whose target is exactly the truly nearest
  std::size_t contested{0};           // compared claims with two or more intruders truly in view
  std::size_t contested_agreeing{0};  // ... agreeing
  std::size_t unmatched{0};           // claims whose truth frame never arrived (or came too late)
  std::size_t unattributed{0};        // claims whose target matches no intruder body of its class
  double fraction() const { return ratio(agreeing, compared); }
  double strict_fraction() const { return ratio(strict_agreeing, compared); }
  double contested_fraction() const { return ratio(contested_agreeing, contested); }
  static double ratio(std::size_t a, std::size_t b) { return b == 0 ? kNaN : static_cast<double>(a) / static_cast<double>(b); }
};

// one robot's target choice at one frame with two or more intruders in view (our Tables 2-3)
struct ChoiceSnapshot {
  std::uint64_t frame{0};                            // the claim's frame
  double t_s{0.0};                                   // its time
  std::string target;                                // claimed
  std::string nearest;                               // truly nearest in view
  bool agrees{false};                                // as SelectionCounts::agreeing
  std::map<std::string, double> true_distance_m;     // per intruder in view, camera -> centre
  std::map<std::string, double> measured_distance_m;  // per intruder the robot reported
};

struct FollowStats {
  std::size_t samples{0};              // claims while following with known true distance
  double mean_centre_m{kNaN};          // robot origin -> target origin
  double min_centre_m{kNaN};
  double max_centre_m{kNaN};
  double mean_gap_m{kNaN};             // camera -> target footprint
  double min_gap_m{kNaN};
  double max_gap_m{kNaN};
  double mean_abs_estimate_error_m{kNaN};  // |claimed - camera gap|
  std::map<std::string, std::size_t> samples_by_target;  // which intruders it followed, how long
};

struct LatencyStats {
  std::size_t samples{0};  // answered frames with a latency
  double p50_ms{kNaN};
  double p99_ms{kNaN};
  double max_ms{kNaN};
};

// the robot process as the sim last saw it
struct ProcessStats {
  bool online{false};
  std::uint64_t frames_published{0};
  std::uint64_t frames_answered{0};
  std::uint64_t frames_dropped{0};  // published - answered
  std::uint64_t frames_late{0};
  std::uint32_t commands_rejected{0};
  std::uint32_t commands_clamped{0};
  std::size_t sessions{0};          // distinct processes that drove it
  std::size_t watchdog_frames{0};   // truth frames with its wheels stopped by the watchdog
};

struct RobotSummary {
  ClearanceStats clearance;
  CentringStats centring;
  SelectionCounts selection;
  std::optional<ChoiceSnapshot> first_choice;  // first contested claim
  std::optional<ChoiceSnapshot> last_choice;   // last contested claim
  FollowStats follow;
  LatencyStats latency;
  ProcessStats process;
  std::size_t claims{0};                       // claims received
  std::map<std::string, std::size_t> modes;    // claims per mode
};

struct IntruderSummary {
  std::size_t seen_frames{0};              // frames some camera saw it
  std::size_t followed_frames{0};          // frames some robot claimed it
  double seen_fraction{kNaN};              // seen_frames / truth frames
  double followed_fraction{kNaN};          // followed_frames / truth frames
  std::optional<double> first_seen_s;      // first detection (sim time)
  std::optional<double> first_followed_s;  // first claimed
  std::optional<double> moving_since_s;    // first moving
  double path_m{0.0};                      // distance it travelled
};

// Table 4 for one intruder: from when it starts moving, its path and each follower's distance
struct FollowTableRow {
  double t_s{0.0};                                 // sim time
  double moved_m{0.0};                             // path since the table's start
  std::map<std::uint32_t, double> gap_m;           // per follower: camera -> footprint
  std::map<std::uint32_t, double> centre_m;        // per follower: origin -> origin
};
struct FollowTable {
  std::string intruder;
  double start_s{0.0};                 // first row
  std::vector<std::uint32_t> robots;   // followers with at least one row
  std::vector<FollowTableRow> rows;
};

struct RunSummary {
  std::string scenario;                                // scenario name
  std::size_t frames{0};                               // truth frames received
  std::uint64_t frames_missed{0};                      // gaps in the truth frame numbers
  double first_t_s{kNaN};
  double last_t_s{kNaN};
  double rtf{kNaN};                                    // the last truth's
  CollisionSummary collisions;
  std::map<std::string, IntruderSummary> intruders;
  double coverage_mean{kNaN};                          // mean seen_fraction over intruders
  double followed_mean{kNaN};                          // mean followed_fraction over intruders
  std::map<std::uint32_t, RobotSummary> robots;
  LatencyStats latency;                                // over all robots
  LatencyStats decision_us;                            // robots' own decision time per claim (microseconds)
  SelectionCounts selection;                           // over all robots
  std::map<std::string, std::size_t> event_counts;     // per event kind
  std::vector<FollowTable> follow_tables;              // one per followed intruder
  std::vector<TruthSegment> segments;                  // one per simulator writer believed (restarts)
  std::uint64_t truth_refused{0};                      // truth samples from writers not believed
};

// the time series the plots draw, one store shared by the metrics: the core adds each robot's track
// (t, x, y, yaw) and each moving body's; clearance, centring and follow add their columns
struct RunSeries {
  std::map<std::uint32_t, RobotSeries> robots;
  std::map<std::string, BodySeries> bodies;
};

}  // namespace picket::monitor
