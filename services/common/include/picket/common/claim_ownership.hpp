// who may speak for a robot: the participant that owns its presence on fleet/robots. Claims are
// credited only when they come from that participant (identity by DDS GUID, not by the session
// number in the payload). The one rule the monitor (crediting claims in its report) and every robot
// (crediting a teammate's claim in its assignment) apply. Pure: fed participant keys, no DDS.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace picket::common {

// a DDS participant's GUID (16 bytes)
using ParticipantKey = std::array<std::uint8_t, 16>;

class ClaimOwnership {
 public:
  enum class Verdict { kCredit, kNotOwner, kNoPresence };

  // A presence sample for `robot_id` from `sender` (through its writer `writer`, an opaque handle the
  // caller uses to tell whether the owner is still there); `owner_alive` says whether the current owner's
  // presence writer is still matched. The first presence owns the id; another participant takes it
  // over only once the owner is gone. Returns false (refused) for a second presence of a live id.
  bool add_presence(std::uint32_t robot_id, const ParticipantKey& sender, bool owner_alive,
                    std::uint64_t writer = 0);
  // Whether a claim for `robot_id` from `sender` is credited.
  Verdict judge(std::uint32_t robot_id, const ParticipantKey& sender) const;
  // The owner of `robot_id`, if any presence was seen.
  std::optional<ParticipantKey> owner(std::uint32_t robot_id) const;
  // The presence writer of the owner of `robot_id` (as given to add_presence), if any presence was seen.
  std::optional<std::uint64_t> owner_writer(std::uint32_t robot_id) const;

 private:
  struct Owner {
    ParticipantKey participant{};
    std::uint64_t writer{0};
  };
  std::map<std::uint32_t, Owner> owners_;
};

// "not_owner" / "no_presence" (empty for kCredit)
std::string verdict_reason(ClaimOwnership::Verdict verdict);

}  // namespace picket::common
