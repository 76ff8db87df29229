// PolicyConfig's key tables, range checks and YAML overrides, on the strict reader the scenario
// loader uses (picket/config/reader.hpp): the same rules for numbers, booleans, duplicates,
// documents and tags, and errors "file:line: key 'k': problem"
#include "picket/robot/policy_config.hpp"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "picket/config/reader.hpp"
#include "picket/robot/picket_params.hpp"

namespace picket::robot {
namespace {

using config::above;
using config::above_up_to;
using config::any;
using config::at_least;
using config::between;
using config::Key;
using config::Map;
using config::Value;
using config::within;

// each plain key once: name, field, allowed values, meaning; the defaults are the structs' own
constexpr std::array<Key<DriveConfig>, 3> kDriveKeys{{
    {"max_wheel_speed_rad_s", &DriveConfig::max_wheel_speed_rad_s, above(0.0),
     "MAX_SPEED: wheel commands are clamped to +-this, rad/s"},
    {"cruise_fraction", &DriveConfig::cruise_fraction, above_up_to(0.0, 1.0),
     "cruise speed as a fraction of MAX_SPEED on both wheels"},
    {"turn_delta_rad_s", &DriveConfig::turn_delta_rad_s, at_least(0.0),
     "added to one wheel and taken from the other to turn, rad/s"},
}};

constexpr std::array<Key<NavigationConfig>, 5> kNavigationKeys{{
    {"sonar_max_value", &NavigationConfig::sonar_max_value, above(0.0), "raw sonar value at 0 m"},
    {"sonar_max_range_m", &NavigationConfig::sonar_max_range_m, above(0.0), "range at which the raw value is 0, m"},
    {"obstacle_trigger_m", &NavigationConfig::obstacle_trigger_m, above(0.0),
     "steer between obstacles only when the midpoint P is nearer, m"},
    {"balance_band_m", &NavigationConfig::balance_band_m, at_least(0.0), "|P - dL| within this: go straight, m"},
    {"no_obstacle_raw", &NavigationConfig::no_obstacle_raw, above(0.0),
     "\"no obstacle\" when every raw sonar value is below this"},
}};

constexpr std::array<Key<FollowingConfig>, 3> kFollowingKeys{{
    {"min_pixels", &FollowingConfig::min_pixels, at_least(0.0), "fewer (scaled) intruder pixels: search turn"},
    {"max_pixels", &FollowingConfig::max_pixels, any(), "more (scaled) intruder pixels: stop"},
    {"reference_image_pixels", &FollowingConfig::reference_image_pixels, above(0.0),
     "image size the two pixel counts are written for"},
}};

constexpr std::array<Key<PerceptionConfig>, 1> kPerceptionKeys{{
    {"produce_masks", &PerceptionConfig::produce_masks, any(), "also write a binary mask per class (monitor mosaic)"},
}};

constexpr std::array<std::string_view, 5> kSections{"drive", "navigation", "following", "perception", "picket"};

// the picket policy's parameters (section `picket:`), one table per struct of picket_params.hpp;
// the body geometry and the sonar mounts are the Pioneer's, not settings, and have no keys
constexpr std::array<Key<PicketParams>, 3> kPicketKeys{{
    {"claim_expiry_s", &PicketParams::claim_expiry_s, above(0.0),
     "a teammate's claim older than this (sim time) is dead and its intruder taken over, s"},
    {"teammate_radius_m", &PicketParams::teammate_radius_m, at_least(0.0), "a teammate's body kept clear of, m"},
    {"teammate_horizon_m", &PicketParams::teammate_horizon_m, at_least(0.0),
     "teammates farther than this are not obstacles, m"},
}};

constexpr std::array<Key<PursuitParams>, 11> kPursuitKeys{{
    {"standoff_m", &PursuitParams::standoff_m, above(0.0), "depth of the target's near face to hold, m"},
    {"hold_band_m", &PursuitParams::hold_band_m, at_least(0.0), "within this of the standoff: holding (stop), m"},
    {"gain_per_s", &PursuitParams::gain_per_s, above(0.0), "forward speed per metre of standoff error, 1/s"},
    {"feedforward", &PursuitParams::feedforward, within(0.0, 2.0), "share of the target's radial speed added"},
    {"max_speed_m_s", &PursuitParams::max_speed_m_s, above(0.0), "pursuit speed limit, m/s"},
    {"dropout_s", &PursuitParams::dropout_s, at_least(0.0), "unseen this long: lost (before: followed by prediction), s"},
    {"search_speed_m_s", &PursuitParams::search_speed_m_s, above(0.0), "driving to where a lost target was, m/s"},
    {"arrive_radius_m", &PursuitParams::arrive_radius_m, above(0.0),
     "this near the remembered position: turn toward the side it left, m"},
    {"search_turn_rad_s", &PursuitParams::search_turn_rad_s, above(0.0), "turning to look for it, rad/s"},
    {"camera_forward_m", &PursuitParams::camera_forward_m, any(), "camera ahead of the robot origin, m"},
    {"centre_offset_m", &PursuitParams::centre_offset_m, at_least(0.0), "target centre beyond its near face, m"},
}};

constexpr std::array<Key<BlobDetectorConfig>, 3> kBlobKeys{{
    {"min_blob_pixels", &BlobDetectorConfig::min_blob_pixels, at_least(1.0),
     "smaller components are specks, ignored (at reference_pixels)"},
    {"reference_pixels", &BlobDetectorConfig::reference_pixels, above(0.0), "image size min_blob_pixels is for"},
    {"depth_percentile", &BlobDetectorConfig::depth_percentile, within(0.0, 1.0),
     "a blob's depth: this quantile of its depth pixels"},
}};

constexpr std::array<Key<DepthObstacleConfig>, 5> kDepthKeys{{
    {"camera_height_m", &DepthObstacleConfig::camera_height_m, above(0.0), "optical centre above the floor, m"},
    {"camera_forward_m", &DepthObstacleConfig::camera_forward_m, any(), "camera ahead of the robot origin, m"},
    {"min_height_m", &DepthObstacleConfig::min_height_m, at_least(0.0), "lower readings are the floor, m"},
    {"max_range_m", &DepthObstacleConfig::max_range_m, above(0.0), "farther readings are not obstacles, m"},
    {"band_px", &DepthObstacleConfig::band_px, at_least(1.0), "columns per band (one point per band)"},
}};

constexpr std::array<Key<PlannerConfig>, 19> kPlannerKeys{{
    {"side_margin_m", &PlannerConfig::side_margin_m, at_least(0.0), "free lane beside the body a heading needs, m"},
    {"sonar_horizon_m", &PlannerConfig::sonar_horizon_m, above(0.0), "farther sonar echoes are ignored, m"},
    {"memory_s", &PlannerConfig::memory_s, at_least(0.0), "obstacle points are kept this long, s"},
    {"memory_radius_m", &PlannerConfig::memory_radius_m, at_least(0.0), "and only within this distance, m"},
    {"memory_cell_m", &PlannerConfig::memory_cell_m, above(0.0), "one remembered point per cell of this size, m"},
    {"stop_clearance_m", &PlannerConfig::stop_clearance_m, at_least(0.0), "forward speed 0 at this clearance, m"},
    {"slow_clearance_m", &PlannerConfig::slow_clearance_m, above(0.0), "full speed above this clearance, m"},
    {"free_clearance_m", &PlannerConfig::free_clearance_m, above(0.0), "a heading with less clearance is blocked, m"},
    {"unknown_clearance_m", &PlannerConfig::unknown_clearance_m, at_least(0.0),
     "clearance assumed where no sensor looks, m"},
    {"goal_weight", &PlannerConfig::goal_weight, at_least(0.0), "cost per radian away from the goal heading"},
    {"turn_weight", &PlannerConfig::turn_weight, at_least(0.0), "cost per radian away from straight ahead"},
    {"smooth_weight", &PlannerConfig::smooth_weight, at_least(0.0), "cost per radian away from the last heading"},
    {"clearance_weight", &PlannerConfig::clearance_weight, at_least(0.0), "cost per metre of clearance missing"},
    {"wanted_clearance_m", &PlannerConfig::wanted_clearance_m, above(0.0), "clearance that costs nothing extra, m"},
    {"turn_gain", &PlannerConfig::turn_gain, above(0.0), "turn rate per radian of heading error, 1/s"},
    {"max_turn_rad_s", &PlannerConfig::max_turn_rad_s, above(0.0), "turn-rate limit, rad/s"},
    {"max_speed_m_s", &PlannerConfig::max_speed_m_s, above(0.0), "forward speed limit, m/s"},
    {"max_reverse_m_s", &PlannerConfig::max_reverse_m_s, at_least(0.0), "reverse speed limit, m/s"},
    {"turn_in_place_rad", &PlannerConfig::turn_in_place_rad, above_up_to(0.0, 3.15),
     "headings farther than this from ahead: turn without driving, rad"},
}};

constexpr std::array<Key<EscapeConfig>, 16> kEscapeKeys{{
    {"window_s", &EscapeConfig::window_s, above(0.0), "progress is judged over this much sim time, s"},
    {"min_progress_m", &EscapeConfig::min_progress_m, at_least(0.0), "moving less than this while asking to move, m"},
    {"min_turn_rad", &EscapeConfig::min_turn_rad, at_least(0.0), "and turning less than this: no progress, rad"},
    {"asked_speed_m_s", &EscapeConfig::asked_speed_m_s, at_least(0.0), "asking to move: mean |speed| above this, m/s"},
    {"asked_turn_rad_s", &EscapeConfig::asked_turn_rad_s, at_least(0.0), "or mean |turn| above this, rad/s"},
    {"touch_range_m", &EscapeConfig::touch_range_m, at_least(0.0), "a sonar reading at most this: touching, m"},
    {"touch_s", &EscapeConfig::touch_s, above(0.0), "touching this long starts an escape, s"},
    {"back_off_s", &EscapeConfig::back_off_s, at_least(0.0), "escape: reverse this long, s"},
    {"back_off_speed_m_s", &EscapeConfig::back_off_speed_m_s, at_least(0.0), "at this speed, m/s"},
    {"back_off_turn_rad_s", &EscapeConfig::back_off_turn_rad_s, at_least(0.0), "turning toward the open side, rad/s"},
    {"turn_s", &EscapeConfig::turn_s, at_least(0.0), "then turn in place for at most this long, s"},
    {"turn_rad_s", &EscapeConfig::turn_rad_s, above(0.0), "at this rate, rad/s"},
    {"done_clearance_m", &EscapeConfig::done_clearance_m, at_least(0.0), "the turn ends once this is free ahead, m"},
    {"rear_stop_m", &EscapeConfig::rear_stop_m, at_least(0.0), "no reversing with obstacles this near behind, m"},
    {"push_speed_m_s", &EscapeConfig::push_speed_m_s, at_least(0.0),
     "moving sideways faster than this (a body pushes the robot) starts an escape; 0 = off, m/s"},
    {"push_window_s", &EscapeConfig::push_window_s, above(0.0), "sideways speed is judged over this long, s"},
}};

constexpr std::array<Key<ExplorerConfig>, 8> kExplorerKeys{{
    {"cell_m", &ExplorerConfig::cell_m, above(0.0), "visit grid cell size, m"},
    {"look_ahead_m", &ExplorerConfig::look_ahead_m, above(0.0), "a heading is judged by the cell this far along, m"},
    {"visit_weight", &ExplorerConfig::visit_weight, at_least(0.0), "cost per visit of that cell"},
    {"max_visits", &ExplorerConfig::max_visits, at_least(0.0), "visits counted at most"},
    {"clearance_weight", &ExplorerConfig::clearance_weight, at_least(0.0), "reward per metre of clearance"},
    {"turn_weight", &ExplorerConfig::turn_weight, at_least(0.0), "cost per radian away from ahead"},
    {"commit_s", &ExplorerConfig::commit_s, at_least(0.0), "a chosen heading is kept this long, s"},
    {"speed_m_s", &ExplorerConfig::speed_m_s, above(0.0), "exploring speed, m/s"},
}};

constexpr std::array<Key<BoardConfig>, 4> kBoardKeys{{
    {"merge_radius_m", &BoardConfig::merge_radius_m, above(0.0),
     "a sighting of the same colour this near a track is that track, m"},
    {"memory_s", &BoardConfig::memory_s, above(0.0), "a track nobody has seen for this long is forgotten, s"},
    {"velocity_gain", &BoardConfig::velocity_gain, above_up_to(0.0, 1.0), "smoothing of the track velocity"},
    {"max_speed_m_s", &BoardConfig::max_speed_m_s, above(0.0), "velocity estimates are clamped to this, m/s"},
}};

constexpr std::array<Key<AssignmentConfig>, 6> kAssignmentKeys{{
    {"hysteresis_m", &AssignmentConfig::hysteresis_m, at_least(0.0), "a current follower costs this much less, m"},
    {"same_target_m", &AssignmentConfig::same_target_m, above(0.0), "a claimed target this near a track is it, m"},
    {"unseen_penalty_m", &AssignmentConfig::unseen_penalty_m, at_least(0.0),
     "a robot that does not see a target costs this much more, m"},
    {"backup_max_m", &AssignmentConfig::backup_max_m, at_least(0.0), "a spare backs up a target only this near, m"},
    {"max_followers", &AssignmentConfig::max_followers, within(1.0, 64.0),
     "robots per target at most (its follower and backups)"},
    {"watch_span_m", &AssignmentConfig::watch_span_m, at_least(0.0),
     "a backup also watches unbacked targets within this of every target it watches, m"},
}};

constexpr std::array<Key<WatchConfig>, 7> kWatchKeys{{
    {"distance_m", &WatchConfig::distance_m, above(0.0), "a backup stands this far from the nearest watched target, m"},
    {"max_distance_m", &WatchConfig::max_distance_m, above(0.0), "and never farther from their centre, m"},
    {"half_view_rad", &WatchConfig::half_view_rad, between(0.0, 1.5), "watched targets within +-this of the view, rad"},
    {"min_separation_rad", &WatchConfig::min_separation_rad, within(0.0, 3.14159),
     "angle at a lone watched target between the backup and its follower, rad"},
    {"arrive_m", &WatchConfig::arrive_m, above(0.0), "this near its stand a backup holds, m"},
    {"leave_m", &WatchConfig::leave_m, above(0.0), "and drives again once the stand is this far, m"},
    {"speed_m_s", &WatchConfig::speed_m_s, above(0.0), "driving to the stand, m/s"},
}};

constexpr std::array<Key<FarBlobConfig>, 8> kFarBlobKeys{{
    {"bearing_tolerance_rad", &FarBlobConfig::bearing_tolerance_rad, within(0.0, 1.5),
     "a track this far off a far blob's bearing (beyond its width) explains it, rad"},
    {"position_error_m", &FarBlobConfig::position_error_m, at_least(0.0),
     "a track's position error, widening the angle for nearer tracks, m"},
    {"memory_s", &FarBlobConfig::memory_s, at_least(0.0),
     "an unexplained far blob out of view is still driven toward this long, s"},
    {"ray_min_m", &FarBlobConfig::ray_min_m, at_least(0.0),
     "two robots' rays at one far blob meet at least this far ahead of both, m"},
    {"ray_max_m", &FarBlobConfig::ray_max_m, at_least(0.0), "and at most this far, m"},
    {"parallel_rad", &FarBlobConfig::parallel_rad, within(0.0, 0.5),
     "rays closer than this in angle run side by side (one blob when within lane_m), rad"},
    {"lane_m", &FarBlobConfig::lane_m, at_least(0.0), "side-by-side rays this close sideways are one blob, m"},
    {"tie_m", &FarBlobConfig::tie_m, at_least(0.0), "nearer a far blob by less than this: the lower id keeps it, m"},
}};

constexpr std::array<Key<FootstepsConfig>, 8> kFootstepsKeys{{
    {"spacing_m", &FootstepsConfig::spacing_m, above(0.0), "a teammate's new footstep once it is this far from its last, m"},
    {"max_steps", &FootstepsConfig::max_steps, within(1.0, 100000.0), "footsteps kept per teammate"},
    {"look_ahead_m", &FootstepsConfig::look_ahead_m, above(0.0), "the goal on a trail this far beyond the robot's place, m"},
    {"window_m", &FootstepsConfig::window_m, above(0.0), "progress along a trail is looked for this far ahead, m"},
    {"arrive_m", &FootstepsConfig::arrive_m, above(0.0), "this near a trail's end: arrived, m"},
    {"stall_s", &FootstepsConfig::stall_s, above(0.0),
     "a straight search that got no nearer its goal for this long takes the seer's footsteps, s"},
    {"stall_progress_m", &FootstepsConfig::stall_progress_m, above(0.0), "\"nearer\": by at least this, m"},
    {"min_distance_m", &FootstepsConfig::min_distance_m, at_least(0.0),
     "a stall nearer the place than this (a crowd, not a wall) takes no footsteps, m"},
}};

constexpr std::array<Key<MoverConfig>, 16> kMoverKeys{{
    {"window_s", &MoverConfig::window_s, above(0.0), "a beam's range rate is judged over this much sim time, s"},
    {"min_span_s", &MoverConfig::min_span_s, above(0.0), "with at least this much history of one surface, s"},
    {"max_range_m", &MoverConfig::max_range_m, at_least(0.0), "echoes farther than this are not judged, m"},
    {"max_step_m", &MoverConfig::max_step_m, above(0.0), "a range step larger than this: another surface, m"},
    {"max_turn_rad", &MoverConfig::max_turn_rad, at_least(0.0), "turning more than this over the window: not judged, rad"},
    {"min_closing_m_s", &MoverConfig::min_closing_m_s, above(0.0),
     "closing faster than a static point by more than this: a mover, m/s"},
    {"wall_ratio", &MoverConfig::wall_ratio, at_least(0.0),
     "and by more than this times the robot's speed across the beam (a wall at the echo limit)"},
    {"hold_s", &MoverConfig::hold_s, at_least(0.0), "a mover is predicted this long after its last measurement, s"},
    {"body_radius_m", &MoverConfig::body_radius_m, at_least(0.0), "a mover's centre beyond its echo, m"},
    {"clearance_m", &MoverConfig::clearance_m, at_least(0.0), "centre distance kept from a mover; 0 = no yielding, m"},
    {"horizon_s", &MoverConfig::horizon_s, at_least(0.0), "a mover's motion is predicted this far ahead, s"},
    {"speed_step_m_s", &MoverConfig::speed_step_m_s, above(0.0), "candidate speeds along the axis this far apart, m/s"},
    {"merge_m", &MoverConfig::merge_m, at_least(0.0), "a mover measured this near a known one is that one, m"},
    {"velocity_gain", &MoverConfig::velocity_gain, above_up_to(0.0, 1.0), "and its velocity moves this share toward the new one"},
    {"commit_s", &MoverConfig::commit_s, at_least(0.0), "a yield keeps its side (ahead of the body or behind) this long, s"},
    {"exclude_m", &MoverConfig::exclude_m, at_least(0.0),
     "a mover this near a teammate or an intruder track is that body (other rules keep clear of it), m"},
}};

constexpr std::array<std::string_view, 12> kPicketSections{"pursuit", "blobs",  "depth",      "planner", "escape",
                                                           "explorer", "board", "assignment", "watch",   "far_blob",
                                                           "movers",   "footsteps"};


std::string text(double value) { return config::format_number(value); }

void validate_channel(const ChannelBounds& c, const std::string& key) {
  if (c.above < -1 || c.above > 255 || c.below < 0 || c.below > 256 || c.above >= c.below) {
    throw PolicyConfigError(key, "= [" + std::to_string(c.above) + ", " + std::to_string(c.below) +
                                     "]: must be exclusive bounds with -1 <= above < below <= 256");
  }
}

void validate_range(int lo, int hi, int max, bool may_wrap, const std::string& key) {
  if (lo < 0 || lo > max || hi < 0 || hi > max || (!may_wrap && lo > hi)) {
    throw PolicyConfigError(key, "= [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "]: must be inclusive bounds within 0.." + std::to_string(max) +
                                     (may_wrap ? "" : " with min <= max"));
  }
}

void validate_class(const ColourClass& c, const std::string& key) {
  if (c.name.empty()) throw PolicyConfigError(key + ".name", "must not be empty");
  if (c.name.size() > kMaxColourNameLength) {
    throw PolicyConfigError(key + ".name", "has " + std::to_string(c.name.size()) + " characters: at most " +
                                               std::to_string(kMaxColourNameLength) +
                                               " (a class name travels in claims, a bounded wire string)");
  }
  validate_channel(c.rgb.r, key + ".rgb.r");
  validate_channel(c.rgb.g, key + ".rgb.g");
  validate_channel(c.rgb.b, key + ".rgb.b");
  // OpenCV's 8-bit hue runs 0..180; a hue box with min > max wraps through 0
  validate_range(c.hsv.h_min, c.hsv.h_max, 180, true, key + ".hsv.h");
  validate_range(c.hsv.s_min, c.hsv.s_max, 255, false, key + ".hsv.s");
  validate_range(c.hsv.v_min, c.hsv.v_max, 255, false, key + ".hsv.v");
}

template <typename S>
void check_section(std::span<const Key<S>> table, const S& value, std::string_view section) {
  if (const auto problem = config::check_keys(table, value, section)) {
    throw PolicyConfigError(problem->key, problem->message);
  }
}

// the line of every key read, so a rule broken between keys is reported where the file wrote it
class Lines {
 public:
  void record(const Value& value) { lines_[value.key()] = value.line(); }
  // the line of `key` or of its nearest recorded parent (0 if none)
  int line_for(std::string key) const {
    while (!key.empty()) {
      if (const auto it = lines_.find(key); it != lines_.end()) return it->second;
      const auto cut = key.find_last_of(".[");
      key = cut == std::string::npos ? std::string() : key.substr(0, cut);
    }
    return 0;
  }

 private:
  std::map<std::string, int> lines_;
};

// a [low, high] pair of integers
std::pair<int, int> read_pair(const Value& value) {
  if (!value.node().IsSequence() || value.node().size() != 2) value.expected("a [low, high] pair of integers");
  const std::vector<Value> parts = value.items();
  constexpr std::int64_t kLimit = 1 << 16;  // far beyond any channel; the class check names the rule
  return {static_cast<int>(parts[0].integer(-kLimit, kLimit)), static_cast<int>(parts[1].integer(-kLimit, kLimit))};
}

ColourClass read_colour_class(const Value& value, Lines& lines) {
  lines.record(value);
  const Map fields = value.map({"name", "method", "rgb", "hsv"});
  ColourClass out;
  out.name = fields.require("name").text();
  if (const auto method_value = fields.get("method")) {
    const auto method = parse_colour_method(method_value->text());
    if (!method) method_value->fail("unknown method '" + method_value->text() + "' (valid: thesis_rgb, hsv)");
    out.method = *method;
  }
  // presets first; the file's channels override them one by one
  const auto rgb_preset = thesis_rgb_preset(out.name);
  const auto hsv_preset_bounds = hsv_preset(out.name);
  if (rgb_preset) out.rgb = *rgb_preset;
  if (hsv_preset_bounds) out.hsv = *hsv_preset_bounds;
  const auto rgb = fields.get("rgb");
  if (rgb) {
    const Map channels = rgb->map({"r", "g", "b"});
    for (const auto& [channel, bounds] :
         {std::pair{"r", &out.rgb.r}, std::pair{"g", &out.rgb.g}, std::pair{"b", &out.rgb.b}}) {
      if (const auto pair = channels.get(channel)) {
        lines.record(*pair);
        const auto [low, high] = read_pair(*pair);
        *bounds = ChannelBounds{low, high};
      }
    }
  }
  const auto hsv = fields.get("hsv");
  if (hsv) {
    const Map channels = hsv->map({"h", "s", "v"});
    for (const auto& [channel, low, high] :
         {std::tuple{"h", &out.hsv.h_min, &out.hsv.h_max}, std::tuple{"s", &out.hsv.s_min, &out.hsv.s_max},
          std::tuple{"v", &out.hsv.v_min, &out.hsv.v_max}}) {
      if (const auto pair = channels.get(channel)) {
        lines.record(*pair);
        std::tie(*low, *high) = read_pair(*pair);
      }
    }
  }
  if (out.method == ColourMethod::kThesisRgb && !rgb_preset && !rgb) {
    value.fail("colour '" + out.name + "' has no thesis_rgb preset (blue, green): give its rgb bounds");
  }
  if (out.method == ColourMethod::kHsv && !hsv_preset_bounds && !hsv) {
    value.fail("colour '" + out.name + "' has no hsv preset (blue, green, red): give its hsv bounds");
  }
  return out;
}

// one section: its map (unknown and duplicate keys refused) and its table's keys read
template <typename S>
void read_section(const Map& root, std::string_view name, std::span<const Key<S>> table, S& out, Lines& lines,
                  std::vector<std::string_view> extra = {}) {
  const auto section = root.get(name);
  if (!section) return;
  if (!section->node().IsMap()) section->expected("a map (the section must be a map)");
  lines.record(*section);
  const Map fields = section->map(config::key_names(table, std::move(extra)));
  for (const Key<S>& key : table) {
    if (const auto value = fields.get(key.name)) lines.record(*value);
  }
  config::read_keys(fields, table, out);
}

}  // namespace

PolicyConfigError::PolicyConfigError(std::string key, const std::string& message)
    : std::invalid_argument(key + " " + message), key_(std::move(key)) {}

void validate(const PolicyConfig& config) {
  check_section<DriveConfig>(kDriveKeys, config.drive, "drive");
  const NavigationConfig& n = config.navigation;
  check_section<NavigationConfig>(kNavigationKeys, n, "navigation");
  if (n.no_obstacle_raw > n.sonar_max_value) {
    throw PolicyConfigError("navigation.no_obstacle_raw", "= " + text(n.no_obstacle_raw) +
                                                              ": must be in (0, sonar_max_value " +
                                                              text(n.sonar_max_value) + "]");
  }
  const FollowingConfig& f = config.following;
  check_section<FollowingConfig>(kFollowingKeys, f, "following");
  if (!(std::isfinite(f.max_pixels) && f.max_pixels > f.min_pixels)) {
    throw PolicyConfigError("following.max_pixels",
                            "= " + text(f.max_pixels) + ": must be > following.min_pixels " + text(f.min_pixels));
  }
  check_section<PerceptionConfig>(kPerceptionKeys, config.perception, "perception");
  validate_picket(config.picket);
  const auto& classes = config.perception.colour_classes;
  if (classes.empty()) throw PolicyConfigError("perception.colour_classes", "must list at least one colour class");
  std::set<std::string> names;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const std::string key = "perception.colour_classes[" + std::to_string(i) + "]";
    validate_class(classes[i], key);
    if (!names.insert(classes[i].name).second) {
      throw PolicyConfigError(key + ".name", "= '" + classes[i].name + "': names must be unique");
    }
  }
}

void validate_picket(const PicketParams& p) {
  check_section<PicketParams>(kPicketKeys, p, "picket");
  check_section<PursuitParams>(kPursuitKeys, p.pursuit, "picket.pursuit");
  check_section<BlobDetectorConfig>(kBlobKeys, p.blobs, "picket.blobs");
  check_section<DepthObstacleConfig>(kDepthKeys, p.depth, "picket.depth");
  check_section<PlannerConfig>(kPlannerKeys, p.planner, "picket.planner");
  check_section<EscapeConfig>(kEscapeKeys, p.escape, "picket.escape");
  check_section<ExplorerConfig>(kExplorerKeys, p.explorer, "picket.explorer");
  check_section<BoardConfig>(kBoardKeys, p.board, "picket.board");
  check_section<AssignmentConfig>(kAssignmentKeys, p.assignment, "picket.assignment");
  check_section<WatchConfig>(kWatchKeys, p.watch, "picket.watch");
  check_section<FarBlobConfig>(kFarBlobKeys, p.far_blob, "picket.far_blob");
  check_section<MoverConfig>(kMoverKeys, p.movers, "picket.movers");
  check_section<FootstepsConfig>(kFootstepsKeys, p.footsteps, "picket.footsteps");
  // rules between keys, reported at the key a user would change
  if (p.pursuit.hold_band_m >= p.pursuit.standoff_m) {
    throw PolicyConfigError("picket.pursuit.hold_band_m", "= " + text(p.pursuit.hold_band_m) +
                                                              ": must be < picket.pursuit.standoff_m " +
                                                              text(p.pursuit.standoff_m));
  }
  if (p.planner.slow_clearance_m <= p.planner.stop_clearance_m) {
    throw PolicyConfigError("picket.planner.slow_clearance_m", "= " + text(p.planner.slow_clearance_m) +
                                                                   ": must be > picket.planner.stop_clearance_m " +
                                                                   text(p.planner.stop_clearance_m));
  }
  if (p.movers.min_span_s > p.movers.window_s) {
    throw PolicyConfigError("picket.movers.min_span_s", "= " + text(p.movers.min_span_s) +
                                                            ": must be <= picket.movers.window_s " +
                                                            text(p.movers.window_s));
  }
  if (p.watch.leave_m < p.watch.arrive_m) {
    throw PolicyConfigError("picket.watch.leave_m", "= " + text(p.watch.leave_m) + ": must be >= picket.watch.arrive_m " +
                                                        text(p.watch.arrive_m));
  }
  if (p.far_blob.ray_max_m <= p.far_blob.ray_min_m) {
    throw PolicyConfigError("picket.far_blob.ray_max_m", "= " + text(p.far_blob.ray_max_m) +
                                                             ": must be > picket.far_blob.ray_min_m " +
                                                             text(p.far_blob.ray_min_m));
  }
  if (p.watch.max_distance_m < p.watch.distance_m) {
    throw PolicyConfigError("picket.watch.max_distance_m", "= " + text(p.watch.max_distance_m) +
                                                               ": must be >= picket.watch.distance_m " +
                                                               text(p.watch.distance_m));
  }
}

void apply_policy_yaml(const YAML::Node& root, PolicyConfig& config, std::string_view source) {
  apply_policy_document(config::adopt_document(root, std::string(source)), config);
}

void apply_policy_document(const config::Value& root, PolicyConfig& config) {
  if (root.is_null()) return;
  const Map fields = root.map({kSections.begin(), kSections.end()});
  PolicyConfig out = config;
  Lines lines;
  read_section<DriveConfig>(fields, "drive", kDriveKeys, out.drive, lines);
  read_section<NavigationConfig>(fields, "navigation", kNavigationKeys, out.navigation, lines);
  read_section<FollowingConfig>(fields, "following", kFollowingKeys, out.following, lines);
  read_section<PerceptionConfig>(fields, "perception", kPerceptionKeys, out.perception, lines, {"colour_classes"});
  if (const auto perception = fields.get("perception")) {
    const Map section = perception->map(config::key_names<PerceptionConfig>(kPerceptionKeys, {"colour_classes"}));
    if (const auto list = section.get("colour_classes")) {
      lines.record(*list);
      if (!list->node().IsSequence()) list->expected("a list of colour classes");
      out.perception.colour_classes.clear();
      for (const Value& item : list->items()) out.perception.colour_classes.push_back(read_colour_class(item, lines));
    }
  }
  if (const auto picket = fields.get("picket")) {
    if (!picket->node().IsMap()) picket->expected("a map (the section must be a map)");
    lines.record(*picket);
    const Map section =
        picket->map(config::key_names<PicketParams>(kPicketKeys, {kPicketSections.begin(), kPicketSections.end()}));
    for (const Key<PicketParams>& key : kPicketKeys) {
      if (const auto value = section.get(key.name)) lines.record(*value);
    }
    config::read_keys<PicketParams>(section, kPicketKeys, out.picket);
    PicketParams& p = out.picket;
    read_section<PursuitParams>(section, "pursuit", kPursuitKeys, p.pursuit, lines);
    read_section<BlobDetectorConfig>(section, "blobs", kBlobKeys, p.blobs, lines);
    read_section<DepthObstacleConfig>(section, "depth", kDepthKeys, p.depth, lines);
    read_section<PlannerConfig>(section, "planner", kPlannerKeys, p.planner, lines);
    read_section<EscapeConfig>(section, "escape", kEscapeKeys, p.escape, lines);
    read_section<ExplorerConfig>(section, "explorer", kExplorerKeys, p.explorer, lines);
    read_section<BoardConfig>(section, "board", kBoardKeys, p.board, lines);
    read_section<AssignmentConfig>(section, "assignment", kAssignmentKeys, p.assignment, lines);
    read_section<WatchConfig>(section, "watch", kWatchKeys, p.watch, lines);
    read_section<FarBlobConfig>(section, "far_blob", kFarBlobKeys, p.far_blob, lines);
    read_section<MoverConfig>(section, "movers", kMoverKeys, p.movers, lines);
    read_section<FootstepsConfig>(section, "footsteps", kFootstepsKeys, p.footsteps, lines);
  }
  try {
    validate(out);
  } catch (const PolicyConfigError& e) {
    // the message without its key prefix: the ConfigError names the key itself
    const std::string what = e.what();
    throw config::ConfigError(root.file(), lines.line_for(e.key()), e.key(), what.substr(e.key().size() + 1));
  }
  config = std::move(out);
}

PolicyConfig parse_policy_config(const std::string& text, const std::string& label) {
  PolicyConfig config;
  apply_policy_document(config::parse_document(text, label), config);
  return config;
}

PolicyConfig load_policy_config(const std::string& path) {
  PolicyConfig config;
  apply_policy_document(config::load_document(path), config);
  return config;
}

}  // namespace picket::robot
