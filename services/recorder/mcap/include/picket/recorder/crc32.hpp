// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320): the checksum MCAP puts on chunks, the data
// section and the summary. Incremental: crc32_update(crc32_update(0, a), b) == crc32(a + b).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace picket::recorder {

// The CRC of `data` continued from `crc` (0 to start).
std::uint32_t crc32_update(std::uint32_t crc, std::span<const std::uint8_t> data);
inline std::uint32_t crc32(std::span<const std::uint8_t> data) { return crc32_update(0, data); }

}  // namespace picket::recorder
