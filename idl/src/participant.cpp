#include "picket/wire/participant.hpp"

#include <cstdlib>
#include <string>

namespace picket::wire {

#ifndef PICKET_DDS_CONFIG_PATH
#error "PICKET_DDS_CONFIG_PATH must name the loopback config"
#endif

dds_domainid_t domain_from_env() {
  const char* env = std::getenv("PICKET_DDS_DOMAIN");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  constexpr long kMaxDomain = 232;  // RTPS port mapping limit
  if (end == env || *end != '\0' || v < 0 || v > kMaxDomain) {
    throw std::runtime_error(std::string("PICKET_DDS_DOMAIN='") + env + "': expected an integer 0..232");
  }
  return static_cast<dds_domainid_t>(v);
}

void ensure_loopback_config() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri != nullptr && *uri != '\0') return;
  const std::string path = std::string("file://") + PICKET_DDS_CONFIG_PATH;
  ::setenv("CYCLONEDDS_URI", path.c_str(), 1);
}

Participant::Participant(std::optional<dds_domainid_t> domain) {
  ensure_loopback_config();
  const dds_domainid_t id = domain.value_or(domain_from_env());
  handle_ = check(dds_create_participant(id, nullptr, nullptr), "dds_create_participant",
                  "domain " + std::to_string(id));
}

std::string guid_text(const Guid& guid) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < guid.size(); ++i) {
    if (i > 0 && i % 4 == 0) out += ':';
    out += kHex[guid[i] >> 4];
    out += kHex[guid[i] & 0xf];
  }
  return out;
}

dds_instance_handle_t Participant::instance_handle() const {
  dds_instance_handle_t ih = 0;
  check(dds_get_instance_handle(handle_, &ih), "dds_get_instance_handle", "participant");
  return ih;
}

}  // namespace picket::wire
