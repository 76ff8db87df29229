// the QoS of every picket topic, defined once here so no process invents its own
#pragma once

#include <dds/dds.h>

#include <string_view>

namespace picket::wire {

// the kinds of traffic picket carries; each topic uses exactly one
enum class Profile {
  kSensor,    // robot/<id>/sonar, robot/<id>/rgbd: reliable keep-last-1 (newest frame wins)
  kCommand,   // robot/<id>/wheels: reliable keep-last-16 (one writer cannot displace another's newest)
  kPresence,  // fleet/robots: reliable, transient-local, liveliness automatic 1 s
  kClaim,     // fleet/claims: reliable, transient-local keep-last-64, liveliness automatic 1 s
  kTruth,     // sim/truth: reliable keep-last-2048 (a slow monitor lags, loses only beyond that, never blocks)
  kEvent,     // sim/events: reliable, transient-local keep-last-1024 (late joiners see recent ones)
  kOverride,  // intruder/<name>/wheels: reliable keep-last-1, liveliness automatic 1 s
};

// the liveliness lease of presence, claims and overrides
inline constexpr dds_duration_t kLivelinessLease = DDS_SECS(1);
// the longest a writer may block on a full reliable history before the write fails
inline constexpr dds_duration_t kMaxWriterBlocking = DDS_MSECS(20);

// owns one dds_qos_t
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// Builds the QoS of one profile (used for topic, reader and writer alike).
Qos make_qos(Profile profile);

// The profile's name, for messages.
std::string_view profile_name(Profile profile);

}  // namespace picket::wire
