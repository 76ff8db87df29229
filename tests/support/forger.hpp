// a forger for the security tests: a second participant in the test process, which to the fleet is
// another process that speaks picket's IDL (no certificate, no presence of its own unless it writes one)
#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "picket/wire/topics.hpp"

namespace picket::testing {

class Forger {
 public:
  Forger() {
    dds_guid_t g{};
    if (dds_get_guid(participant_.handle(), &g) != DDS_RETCODE_OK) throw std::runtime_error("dds_get_guid failed");
    std::copy(std::begin(g.v), std::end(g.v), guid_.begin());
  }
  const wire::Participant& participant() const { return participant_; }
  const wire::Guid& guid() const { return guid_; }
  // Whether a sample `reader` received came from a writer of another participant than this forger's
  // (false too when its writer is gone and cannot be told).
  template <class T>
  bool genuine(const wire::Reader<T>& reader, const dds_sample_info_t& info) const {
    const auto who = reader.publication_identity(info.publication_handle);
    return who && who->participant != guid_;
  }

 private:
  wire::Participant participant_;
  wire::Guid guid_{};
};

// The world the claim forgery tests run in, named `name`: robot 1 faces the only intruder (blue, still)
// 6 m away, so it pursues it; robot 2 stands in a far corner facing the wall and does not see it.
inline std::string forgery_world(const std::string& name) {
  return "name: " + name + R"(
arena: {size: [16, 12]}
robots:
  - {id: 1, start: {x: 4.0, y: 6.0, yaw_deg: 0}}
  - {id: 2, start: {x: 1.5, y: 10.5, yaw_deg: 135}}
intruders:
  - {name: blue, color: [20, 40, 230], start: {x: 10.0, y: 6.0, yaw_deg: 0}, motion: {kind: still}}
)";
}

// A forged claim that would make a teammate leave blue alone: "I pursue blue, 0.6 m straight ahead of me at
// (9.2, 6.0), 4000 pixels in each half". Robot id, session, seq and sim time are the caller's to set. Its
// sighting sequence borrows this object's sighting: keep it alive (it cannot move) while writing the claim
// or a copy of it.
class ForgedPursuit {
 public:
  ForgedPursuit() {
    wire::assign(blue_.intruder, "blue");
    blue_.pixels_left = 4000;
    blue_.pixels_right = 4000;
    blue_.distance_m = 0.6F;
    blue_.bearing_rad = 0.0F;
    claim_.mode = picket_msg_MODE_PURSUE;
    wire::assign(claim_.target, "blue");
    claim_.target_distance_m = 0.6F;
    claim_.target_bearing_rad = 0.0F;
    claim_.has_pose = true;
    claim_.x_m = 9.2;
    claim_.y_m = 6.0;
    claim_.yaw_rad = 0.0;
    claim_.sightings = wire::borrow_seq(std::span<const picket_msg_Sighting>(&blue_, 1));
  }
  ForgedPursuit(const ForgedPursuit&) = delete;
  ForgedPursuit& operator=(const ForgedPursuit&) = delete;
  picket_msg_Claim& claim() { return claim_; }

 private:
  picket_msg_Sighting blue_{};
  picket_msg_Claim claim_{};
};

// How many times `needle` stands in `text` (log lines of one kind).
inline std::size_t occurrences(const std::string& text, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

}  // namespace picket::testing
