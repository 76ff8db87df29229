// A recorded message's CDR bytes back into the generated C struct, with Cyclone's own CDR code and the
// type's idlc descriptor (the ops a reader uses on received data): the bytes are first checked
// (dds_stream_normalize_data: lengths, bounds, enum and bool values), so a corrupt or hostile file is
// refused, never read past its end. For replay only; no participant, no network.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <bit>
#include <optional>
#include <span>
#include <string>
#include <utility>

namespace picket::recorder {

// a decoded sample of the type `desc` describes; freed with Cyclone's own free
class DecodedSample {
 public:
  DecodedSample(const dds_topic_descriptor_t* desc, void* sample) : desc_(desc), sample_(sample) {}
  ~DecodedSample();
  DecodedSample(DecodedSample&& o) noexcept : desc_(o.desc_), sample_(std::exchange(o.sample_, nullptr)) {}
  DecodedSample(const DecodedSample&) = delete;
  DecodedSample& operator=(const DecodedSample&) = delete;
  DecodedSample& operator=(DecodedSample&&) = delete;
  template <class T>
  const T& as() const {
    return *static_cast<const T*>(sample_);
  }

 private:
  const dds_topic_descriptor_t* desc_;
  void* sample_;
};

// Decodes `cdr` (with its 4-byte encapsulation header, as recorded) as type `desc`; nullopt and `error`
// set when the bytes are not a valid sample of that type.
std::optional<DecodedSample> decode_cdr(const dds_topic_descriptor_t* desc, std::span<const std::uint8_t> cdr,
                                        std::string& error);

}  // namespace picket::recorder
