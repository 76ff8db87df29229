#include "picket/common/claim_gate.hpp"

#include <algorithm>
#include <vector>

namespace picket::common {

ClaimGate::ClaimGate(bool drop_unannounced) : drop_unannounced_(drop_unannounced) {
  filter_.mode = DDS_TOPIC_FILTER_SAMPLE_SAMPLEINFO_ARG;
  filter_.f.sample_sampleinfo_arg = &ClaimGate::on_sample;
  filter_.arg = this;
}

bool ClaimGate::on_sample(const void* sample, const dds_sample_info_t* info, void* self) {
  // all-zero info: a write through this topic entity (never done: the reader's topic is its own)
  if (info == nullptr || info->publication_handle == 0) return true;
  const auto* claim = static_cast<const picket_msg_Claim*>(sample);
  return static_cast<ClaimGate*>(self)->admit(claim->robot_id, info->publication_handle);
}

bool ClaimGate::admit(std::uint32_t robot_id, dds_instance_handle_t writer) {
  std::lock_guard lock(mutex_);
  const auto it = writers_.find(writer);
  if (it == writers_.end()) return true;  // not resolved yet: the caller judges it (and learns it)
  switch (ownership_.judge(robot_id, it->second)) {
    case ClaimOwnership::Verdict::kCredit: return true;
    case ClaimOwnership::Verdict::kNotOwner: ++filtered_.not_owner[robot_id]; return false;
    case ClaimOwnership::Verdict::kNoPresence:
      if (!drop_unannounced_) return true;
      ++filtered_.no_presence;
      return false;
  }
  return true;
}

void ClaimGate::take_presence(wire::Reader<picket_msg_RobotPresence>& reader,
                              const std::function<void(std::uint32_t, const ParticipantKey&)>& refused) {
  for (;;) {
    auto samples = reader.take(64);
    if (samples.empty()) return;
    std::vector<dds_instance_handle_t> alive;
    bool have_alive = false;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const std::uint32_t id = samples[i].robot_id;
      const dds_instance_handle_t writer = samples.info(i).publication_handle;
      const auto who = reader.publication_identity(writer);
      if (!who) continue;  // gone already: it owns nothing
      bool owner_alive = false;
      std::optional<std::uint64_t> owner_writer;
      {
        std::lock_guard lock(mutex_);
        owner_writer = ownership_.owner_writer(id);
      }
      if (owner_writer) {
        if (!have_alive) {
          alive = reader.matched_publications();
          have_alive = true;
        }
        owner_alive = std::find(alive.begin(), alive.end(), *owner_writer) != alive.end();
      }
      if (!add_presence(id, who->participant, owner_alive, writer) && refused) refused(id, who->participant);
    }
  }
}

bool ClaimGate::add_presence(std::uint32_t robot_id, const ParticipantKey& sender, bool owner_alive,
                             std::uint64_t writer) {
  std::lock_guard lock(mutex_);
  return ownership_.add_presence(robot_id, sender, owner_alive, writer);
}

ClaimOwnership::Verdict ClaimGate::judge(std::uint32_t robot_id, const ParticipantKey& sender) const {
  std::lock_guard lock(mutex_);
  return ownership_.judge(robot_id, sender);
}

void ClaimGate::learn_writer(dds_instance_handle_t writer, const ParticipantKey& participant) {
  std::lock_guard lock(mutex_);
  writers_.emplace(writer, participant);
}

ClaimGate::Filtered ClaimGate::take_filtered() {
  std::lock_guard lock(mutex_);
  Filtered out;
  std::swap(out, filtered_);
  return out;
}

}  // namespace picket::common
