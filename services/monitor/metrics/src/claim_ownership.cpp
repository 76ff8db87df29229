#include "picket/monitor/claim_ownership.hpp"

namespace picket::monitor {

bool ClaimOwnership::add_presence(std::uint32_t robot_id, const ParticipantKey& sender, bool owner_alive) {
  const auto it = owners_.find(robot_id);
  if (it == owners_.end() || it->second == sender || !owner_alive) {
    owners_[robot_id] = sender;
    return true;
  }
  return false;
}

ClaimOwnership::Verdict ClaimOwnership::judge(std::uint32_t robot_id, const ParticipantKey& sender) const {
  const auto it = owners_.find(robot_id);
  if (it == owners_.end()) return Verdict::kNoPresence;
  return it->second == sender ? Verdict::kCredit : Verdict::kNotOwner;
}

std::optional<ParticipantKey> ClaimOwnership::owner(std::uint32_t robot_id) const {
  const auto it = owners_.find(robot_id);
  return it == owners_.end() ? std::nullopt : std::optional<ParticipantKey>(it->second);
}

std::string verdict_reason(ClaimOwnership::Verdict verdict) {
  switch (verdict) {
    case ClaimOwnership::Verdict::kCredit: return {};
    case ClaimOwnership::Verdict::kNotOwner: return "not_owner";
    case ClaimOwnership::Verdict::kNoPresence: return "no_presence";
  }
  return "unknown";
}

}  // namespace picket::monitor
