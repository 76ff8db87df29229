// Which writer's truth the monitor believes, and where a restarted simulator's run continues.
//
// `sim/truth` is open to every participant of the domain. The monitor believes one writer at a time: the
// first it hears. While that writer is live (still matched by DDS, or heard within `silence_s` of wall time),
// truth from any other writer is refused and counted per writer (a stranger, or a second sim on the same tag).
// When the believed writer is gone (its participant's lease ran out or it left) and has been silent that
// long, and another one speaks, the simulator was restarted: a new *segment* begins. A restarted sim counts its frames and its sim time from zero again; the monitor puts the new
// segment after the old one on one timeline (frame and time offsets), so no frame is dropped as "old" and
// nothing is merged silently: every segment is listed with where it starts.
// Pure: no DDS, no clock (the caller passes wall time).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace picket::monitor {

// a DDS writer's GUID as a plain value
using WriterKey = std::array<std::uint8_t, 16>;

// one stretch of the run under one simulator writer
struct TruthSegment {
  std::size_t index{0};           // 0 for the first
  WriterKey writer{};             // whose truth
  std::uint64_t frame_offset{0};  // added to that writer's frame numbers
  double time_offset_s{0.0};      // added to its sim times
  std::uint64_t first_frame{0};   // first frame on the run's timeline (after the offset)
  double start_t_s{0.0};          // its sim time on the run's timeline
  double started_wall_s{0.0};     // the caller's wall clock when it began
};

class TruthSource {
 public:
  enum class Verdict { kAccept, kNewSegment, kRefuse };
  struct Admission {
    Verdict verdict{Verdict::kRefuse};
    std::uint64_t frame{0};  // the frame on the run's timeline (valid unless refused)
    double t_s{0.0};         // the sim time on the run's timeline (valid unless refused)
  };

  // `silence_s`: how long the believed writer must have been silent before another is believed;
  // `period_s`: the sensor period, the gap put between one segment's last frame and the next one's first
  explicit TruthSource(double silence_s, double period_s);

  // Decides on one truth sample from `writer` with that writer's own frame and sim time, heard at wall time
  // `now_s`; `believed_matched`: whether DDS still matches the believed writer (asked only for other writers).
  // kNewSegment: the first sample, or a new simulator after the old one left and fell silent.
  Admission admit(const WriterKey& writer, std::uint64_t frame, double t_s, double now_s, bool believed_matched);

  // Maps a frame number of the current segment's writer (a claim's, an event's) onto the run's timeline.
  std::uint64_t map_frame(std::uint64_t frame) const { return frame + current().frame_offset; }
  double map_time(double t_s) const { return t_s + current().time_offset_s; }

  const std::vector<TruthSegment>& segments() const { return segments_; }
  // refused samples per writer
  const std::map<WriterKey, std::uint64_t>& refused() const { return refused_; }
  std::uint64_t refused_total() const;

 private:
  const TruthSegment& current() const;

  double silence_s_;
  double period_s_;
  std::vector<TruthSegment> segments_;
  std::optional<double> last_heard_s_;  // the believed writer, last heard (wall)
  std::uint64_t last_frame_{0};         // the newest frame on the run's timeline
  double last_t_s_{0.0};                // and its sim time
  std::map<WriterKey, std::uint64_t> refused_;
};

}  // namespace picket::monitor
