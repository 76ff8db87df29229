#include "picket/common/claim_ownership.hpp"

namespace picket::common {

bool ClaimOwnership::add_presence(std::uint32_t robot_id, const ParticipantKey& sender, bool owner_alive,
                                  std::uint64_t writer) {
  const auto it = owners_.find(robot_id);
  if (it == owners_.end() || it->second.participant == sender || !owner_alive) {
    owners_[robot_id] = {sender, writer};
    return true;
  }
  return false;
}

ClaimOwnership::Verdict ClaimOwnership::judge(std::uint32_t robot_id, const ParticipantKey& sender) const {
  const auto it = owners_.find(robot_id);
  if (it == owners_.end()) return Verdict::kNoPresence;
  return it->second.participant == sender ? Verdict::kCredit : Verdict::kNotOwner;
}

std::optional<ParticipantKey> ClaimOwnership::owner(std::uint32_t robot_id) const {
  const auto it = owners_.find(robot_id);
  return it == owners_.end() ? std::nullopt : std::optional<ParticipantKey>(it->second.participant);
}

std::optional<std::uint64_t> ClaimOwnership::owner_writer(std::uint32_t robot_id) const {
  const auto it = owners_.find(robot_id);
  return it == owners_.end() ? std::nullopt : std::optional<std::uint64_t>(it->second.writer);
}

std::string verdict_reason(ClaimOwnership::Verdict verdict) {
  switch (verdict) {
    case ClaimOwnership::Verdict::kCredit: return {};
    case ClaimOwnership::Verdict::kNotOwner: return "not_owner";
    case ClaimOwnership::Verdict::kNoPresence: return "no_presence";
  }
  return "unknown";
}

}  // namespace picket::common
