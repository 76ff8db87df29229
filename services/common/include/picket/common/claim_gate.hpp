// ClaimOwnership over DDS, the one copy the monitor and every robot use: the presence-intake loop on
// fleet/robots (the first participant announcing an id owns it; another takes over only once the
// owner's presence writer is gone), and a filter on the fleet/claims reader's topic that refuses a
// claim from a writer already known not to speak for that robot *before* the sample enters the
// reader's history. The claims reader keeps the last 64 per robot id (keep-last per instance, not per
// writer): without the filter a forger flooding a live robot's id displaces that robot's own claims.
// The filter runs on Cyclone's receive threads; everything here is thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>

#include "fleet.h"
#include "picket/common/claim_ownership.hpp"
#include "picket/wire/participant.hpp"

namespace picket::common {

class ClaimGate {
 public:
  // `drop_unannounced`: the filter also refuses claims (from a known writer) for ids nobody announced
  // (a robot: it refuses those at once); false keeps them for the caller (the monitor gives a claim
  // that came before its presence a grace period).
  explicit ClaimGate(bool drop_unannounced);
  ClaimGate(const ClaimGate&) = delete;
  ClaimGate& operator=(const ClaimGate&) = delete;

  // The filter to create the fleet/claims reader with (wire::Reader's filter constructor); valid
  // while this gate lives.
  const dds_topic_filter* filter() const { return &filter_; }

  // Takes every presence sample from `reader` into the ownership; `refused(id, sender)` is called for a
  // presence of a live id from another participant (its claims will not be credited).
  void take_presence(wire::Reader<picket_msg_RobotPresence>& reader,
                     const std::function<void(std::uint32_t, const ParticipantKey&)>& refused = {});
  // Applies one presence (what take_presence does per sample); `owner_alive` says whether the current
  // owner's presence writer is still matched. False: refused.
  bool add_presence(std::uint32_t robot_id, const ParticipantKey& sender, bool owner_alive, std::uint64_t writer);

  // Whether a claim for `robot_id` from `sender` is credited (ClaimOwnership's rule).
  ClaimOwnership::Verdict judge(std::uint32_t robot_id, const ParticipantKey& sender) const;
  // The participant of claims writer `writer` (a sample's publication_handle), once the caller has
  // resolved it: from then on the filter judges that writer's samples on arrival.
  void learn_writer(dds_instance_handle_t writer, const ParticipantKey& participant);

  // Claims the filter refused since the last call (counted on arrival, never stored).
  struct Filtered {
    std::map<std::uint32_t, std::uint64_t> not_owner;  // per robot id claimed (ids someone owns)
    std::uint64_t no_presence{0};                       // ids nobody announced (drop_unannounced only)
  };
  Filtered take_filtered();

  // The filter's decision for one arriving claim (what the DDS callback runs): true keeps it.
  bool admit(std::uint32_t robot_id, dds_instance_handle_t writer);

 private:
  static bool on_sample(const void* sample, const dds_sample_info_t* info, void* self);

  bool drop_unannounced_;
  dds_topic_filter filter_{};
  mutable std::mutex mutex_;
  ClaimOwnership ownership_;
  std::map<dds_instance_handle_t, ParticipantKey> writers_;  // claims writer -> its participant
  Filtered filtered_;
};

}  // namespace picket::common
