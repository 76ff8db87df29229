// every intruder a robot has heard of, as world tracks: its own sightings and its teammates',
// merged by colour and position (two intruders of one colour are two tracks), remembered for a while
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "picket/robot/fleet_view.hpp"

namespace picket::robot {

// how tracks are merged, smoothed and forgotten
struct BoardConfig {
  double merge_radius_m{1.0};    // a sighting of the same colour this near a track is that track
  double memory_s{20.0};         // a track nobody has seen for this long is forgotten
  double velocity_gain{0.25};    // exponential smoothing of the track velocity
  double max_speed_m_s{0.6};     // velocity estimates are clamped to this
};

// one intruder as the board knows it
struct Track {
  std::uint32_t id{0};            // local number, stable while the track lives
  std::string colour;             // its colour class
  WorldPoint at;                  // position when last seen
  double vx_m_s{0.0};             // smoothed velocity
  double vy_m_s{0.0};
  double last_seen_s{0.0};        // sim time of the last sighting (anyone's)
  double first_seen_s{0.0};       // sim time of the first
  bool seen_by_self{false};       // this robot saw it in the current frame
  double self_last_seen_s{-1.0};  // sim time this robot last saw it (-1: never)
  WorldPoint self_at;             // where this robot last saw it
  std::uint32_t seer{0};          // who saw it at last_seen_s (its footsteps lead to a view of it)

  // position predicted at `t_s` (at most `horizon_s` ahead of the last sighting)
  WorldPoint predicted(double t_s, double horizon_s) const;
};

// The board of one robot.
class TargetBoard {
 public:
  explicit TargetBoard(BoardConfig config = {}) : config_(config) {}

  // One frame: this robot's own placed sightings and the placed sightings of live teammates.
  // Returns, per own sighting, the index of its track in tracks().
  std::vector<std::size_t> update(double sim_time_s, std::span<const SeenIntruder> own,
                                  std::span<const SeenIntruder> peers);
  // the live tracks, ordered by colour, then x, then y (the same order on every robot)
  const std::vector<Track>& tracks() const { return tracks_; }
  // index of the track of `colour` nearest `at` within the merge radius, or -1
  int find(const std::string& colour, const WorldPoint& at) const;
  // forgets everything (the clock went back)
  void clear() { tracks_.clear(); }
  const BoardConfig& config() const { return config_; }

 private:
  std::size_t absorb(double t_s, const std::string& colour, const WorldPoint& at, bool self, std::uint32_t seer);
  BoardConfig config_;
  std::vector<Track> tracks_;
  std::uint32_t next_id_{1};
  double now_s_{0.0};
};

}  // namespace picket::robot
