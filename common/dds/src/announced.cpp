#include "announced.hpp"

#include <fmt/format.h>

namespace mato::dds::detail {

std::string guid_hex(const dds_guid_t& guid) {
  std::string text;
  text.reserve(32);
  for (unsigned char byte : guid.v) text += fmt::format("{:02x}", byte);
  return text;
}

std::string announced_property(const dds_qos_t* qos, const char* name) {
  char* value = nullptr;
  if (qos == nullptr || !dds_qget_prop(qos, name, &value) || value == nullptr) return "";
  std::string text(value);
  dds_free(value);
  return text;
}

std::string announced_where(const dds_qos_t* qos) {
  std::string text;
  for (const char* name : {"__NetworkAddresses", "__ProcessName", "__Pid", "__Hostname"}) {
    const std::string value = announced_property(qos, name);
    if (!value.empty()) text += fmt::format("{}{}={}", text.empty() ? "" : ", ", name + 2, value);
  }
  return text.empty() ? "no address announced" : text;
}

}  // namespace mato::dds::detail
