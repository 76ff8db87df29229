#include "cdr_decode.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsrt/heap.h>

#include <cstring>
#include <vector>

namespace picket::recorder {

DecodedSample::~DecodedSample() {
  if (sample_ != nullptr) {
    dds_stream_free_sample(sample_, desc_->m_ops);
    dds_free(sample_);
  }
}

std::optional<DecodedSample> decode_cdr(const dds_topic_descriptor_t* desc, std::span<const std::uint8_t> cdr,
                                        std::string& error) {
  if (cdr.size() < 4) {
    error = "shorter than a CDR encapsulation header";
    return std::nullopt;
  }
  // encapsulation: 0x00 0x00 CDR big endian, 0x00 0x01 CDR little endian (XCDR1, picket's final types)
  if (cdr[0] != 0 || (cdr[1] != 0 && cdr[1] != 1)) {
    error = "encapsulation " + std::to_string(cdr[0]) + "," + std::to_string(cdr[1]) + " is not plain CDR (XCDR1)";
    return std::nullopt;
  }
  const bool little = cdr[1] == 1;
  constexpr bool host_little = std::endian::native == std::endian::little;
  if (cdr.size() - 4 > 0xFFFFFFFFULL) {
    error = "larger than 4 GiB";
    return std::nullopt;
  }
  std::vector<char> body(cdr.begin() + 4, cdr.end());  // normalize works in place (byte swaps)
  std::uint32_t off = 0;
  const auto size = static_cast<std::uint32_t>(body.size());
  if (dds_stream_normalize_data(body.data(), &off, size, little != host_little, 1, desc->m_ops) == nullptr) {
    error = "not a valid " + std::string(desc->m_typename) + " (CDR check failed)";
    return std::nullopt;
  }
  void* sample = dds_alloc(desc->m_size);
  std::memset(sample, 0, desc->m_size);
  dds_istream_t is{};
  dds_istream_init(&is, size, body.data(), 1);
  (void)dds_stream_read(&is, static_cast<char*>(sample), desc->m_ops);
  dds_istream_fini(&is);
  return DecodedSample(desc, sample);
}

}  // namespace picket::recorder
