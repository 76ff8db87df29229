// merging sightings into world tracks
#include "picket/robot/target_board.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace picket::robot {

WorldPoint Track::predicted(double t_s, double horizon_s) const {
  const double dt = std::clamp(t_s - last_seen_s, 0.0, horizon_s);
  return {at.x_m + vx_m_s * dt, at.y_m + vy_m_s * dt};
}

int TargetBoard::find(const std::string& colour, const WorldPoint& at) const {
  int best = -1;
  double best_d = config_.merge_radius_m;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (tracks_[i].colour != colour) continue;
    const WorldPoint p = tracks_[i].predicted(now_s_, 1.0);
    const double d = std::hypot(p.x_m - at.x_m, p.y_m - at.y_m);
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::size_t TargetBoard::absorb(double t_s, const std::string& colour, const WorldPoint& at, bool self,
                                std::uint32_t seer) {
  const int found = find(colour, at);
  if (found < 0) {
    Track t;
    t.id = next_id_++;
    t.colour = colour;
    t.at = at;
    t.last_seen_s = t_s;
    t.first_seen_s = t_s;
    t.seen_by_self = self;
    t.self_last_seen_s = self ? t_s : -1.0;
    t.self_at = at;
    t.seer = seer;
    tracks_.push_back(std::move(t));
    return tracks_.size() - 1;
  }
  Track& t = tracks_[static_cast<std::size_t>(found)];
  if (!self) {
    // a teammate's sighting moves the track only when this robot does not see it itself
    if (!t.seen_by_self && t_s >= t.last_seen_s) {
      t.at = at;
      t.last_seen_s = t_s;
      t.seer = seer;
    }
    return static_cast<std::size_t>(found);
  }
  // velocity from this robot's own consecutive sightings only (one sensor, one bias)
  const double dt = t_s - t.self_last_seen_s;
  if (t.self_last_seen_s >= 0.0 && dt > 1e-6 && dt < 1.0) {
    const double g = config_.velocity_gain;
    t.vx_m_s = (1.0 - g) * t.vx_m_s + g * (at.x_m - t.self_at.x_m) / dt;
    t.vy_m_s = (1.0 - g) * t.vy_m_s + g * (at.y_m - t.self_at.y_m) / dt;
    const double v = std::hypot(t.vx_m_s, t.vy_m_s);
    if (v > config_.max_speed_m_s) {
      t.vx_m_s *= config_.max_speed_m_s / v;
      t.vy_m_s *= config_.max_speed_m_s / v;
    }
  }
  t.at = at;
  t.self_at = at;
  t.last_seen_s = t_s;
  t.seer = seer;
  t.seen_by_self = true;
  t.self_last_seen_s = t_s;
  return static_cast<std::size_t>(found);
}

std::vector<std::size_t> TargetBoard::update(double sim_time_s, std::span<const SeenIntruder> own,
                                             std::span<const SeenIntruder> peers) {
  if (sim_time_s < now_s_) tracks_.clear();
  now_s_ = sim_time_s;
  for (Track& t : tracks_) t.seen_by_self = false;
  std::erase_if(tracks_, [&](const Track& t) { return sim_time_s - t.last_seen_s > config_.memory_s; });
  // own sightings first (the freshest), then the teammates' by id (the same order everywhere)
  std::vector<std::size_t> own_tracks;
  own_tracks.reserve(own.size());
  std::vector<std::uint32_t> own_ids;
  for (const SeenIntruder& s : own) {
    const std::size_t i = absorb(sim_time_s, s.colour, s.at, true, s.seer);
    own_ids.push_back(tracks_[i].id);
  }
  std::vector<const SeenIntruder*> ordered;
  for (const SeenIntruder& p : peers) ordered.push_back(&p);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const SeenIntruder* a, const SeenIntruder* b) { return a->seer < b->seer; });
  for (const SeenIntruder* p : ordered) absorb(std::min(p->sim_time_s, sim_time_s), p->colour, p->at, false, p->seer);
  // two tracks of one colour that came together are one intruder: keep the older
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks_.size();) {
      const Track& a = tracks_[i];
      const Track& b = tracks_[j];
      if (a.colour == b.colour && std::hypot(a.at.x_m - b.at.x_m, a.at.y_m - b.at.y_m) < 0.5 * config_.merge_radius_m) {
        Track& keep = a.first_seen_s <= b.first_seen_s ? tracks_[i] : tracks_[j];
        const Track& drop = a.first_seen_s <= b.first_seen_s ? tracks_[j] : tracks_[i];
        if (drop.last_seen_s > keep.last_seen_s) {
          keep.at = drop.at;
          keep.last_seen_s = drop.last_seen_s;
          keep.seer = drop.seer;
        }
        keep.seen_by_self = keep.seen_by_self || drop.seen_by_self;
        keep.self_last_seen_s = std::max(keep.self_last_seen_s, drop.self_last_seen_s);
        for (std::uint32_t& id : own_ids) {
          if (id == drop.id) id = keep.id;
        }
        if (&keep == &tracks_[j]) std::swap(tracks_[i], tracks_[j]);
        tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(j));
      } else {
        ++j;
      }
    }
  }
  std::sort(tracks_.begin(), tracks_.end(), [](const Track& a, const Track& b) {
    return std::tie(a.colour, a.at.x_m, a.at.y_m) < std::tie(b.colour, b.at.x_m, b.at.y_m);
  });
  for (std::uint32_t id : own_ids) {
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (tracks_[i].id == id) {
        own_tracks.push_back(i);
        break;
      }
    }
  }
  return own_tracks;
}

}  // namespace picket::robot
