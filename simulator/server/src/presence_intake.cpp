#include "presence_intake.hpp"

#include "picket/wire/topics.hpp"
#include "wire_convert.hpp"

namespace picket::sim {

PresenceIntake::PresenceIntake(const wire::Participant& participant)
    : reader_(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence) {}

std::vector<Announcement> PresenceIntake::take() {
  std::vector<Announcement> announced;
  for (;;) {
    auto samples = reader_.take();
    if (samples.empty()) break;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const auto who = reader_.publication_identity(samples.info(i).publication_handle);
      if (!who) continue;  // its writer is gone already
      Announcement a = from_wire(samples[i]);
      a.info.writer = who->writer;
      a.info.participant = who->participant;
      a.writer_text = wire::guid_text(who->writer);
      announced.push_back(std::move(a));
    }
  }
  in_robot_order(announced);
  return announced;
}

std::vector<Guid> PresenceIntake::live_writers() const {
  std::vector<Guid> live;
  for (dds_instance_handle_t h : reader_.matched_publications()) {
    if (auto who = reader_.publication_identity(h)) live.push_back(who->writer);
  }
  return live;
}

}  // namespace picket::sim
