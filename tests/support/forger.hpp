// a forger for the security tests: a second participant in the test process, which to the fleet is
// another process that speaks picket's IDL (no certificate, no presence of its own unless it writes one)
#pragma once

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "picket/wire/participant.hpp"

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

}  // namespace picket::testing
