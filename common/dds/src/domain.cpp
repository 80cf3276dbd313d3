#include "mato/dds/domain.hpp"

#include <charconv>
#include <cstdlib>

#include "mato/core/error.hpp"

namespace mato::dds {

std::uint32_t parse_domain_id(std::string_view text, std::string_view source) {
  std::uint32_t id = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, id);
  ensure(ec == std::errc() && ptr == end && !text.empty() && id <= kMaxDomainId,
         "{}='{}': expected a domain id, an integer in 0..{}", source, text, kMaxDomainId);
  return id;
}

namespace {

// The environment wins over files: MATO_DOMAIN_ID replaces the id; a set CYCLONEDDS_URI
// leaves the configuration to Cyclone, which reads that variable itself; a set
// MATO_DDS_SECURITY replaces the file's security (empty: off).
void apply_environment(DomainConfig& config) {
  if (const char* id = std::getenv("MATO_DOMAIN_ID"); id != nullptr)
    config.domain_id = parse_domain_id(id, "MATO_DOMAIN_ID");
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && *uri != '\0')
    config.cyclone_config.clear();
  if (std::getenv("MATO_DDS_SECURITY") != nullptr)
    config.security = SecurityConfig::from_environment();
}

}  // namespace

DomainConfig DomainConfig::from_environment() {
  DomainConfig config;
  apply_environment(config);
  return config;
}

DomainConfig DomainConfig::from_yaml(const YamlNode& node, const std::filesystem::path& base_dir) {
  node.expect_only_keys({"domain_id", "profile", "security", "identity"});
  DomainConfig config;
  if (auto id = node.find("domain_id")) {
    const int value = id->as<int>();
    if (value < 0 || value > static_cast<int>(kMaxDomainId))
      id->fail_here("domain id {} is outside 0..{}", value, kMaxDomainId);
    config.domain_id = static_cast<std::uint32_t>(value);
  }
  if (auto profile = node.find("profile")) {
    std::filesystem::path path = profile->as<std::string>();
    if (path.is_relative()) path = base_dir / path;
    if (!std::filesystem::is_regular_file(path))
      profile->fail_here("Cyclone DDS profile '{}' does not exist", path.string());
    config.cyclone_config = "file://" + std::filesystem::absolute(path).string();
  }
  if (auto security = node.find("security")) {
    std::filesystem::path dir = security->as<std::string>();
    if (dir.is_relative()) dir = base_dir / dir;
    const auto identity = node.find("identity");
    if (!identity)
      security->fail_here("'security' needs 'identity' beside it (this process's identity)");
    try {
      config.security = SecurityConfig::from_directory(dir, identity->as<std::string>());
    } catch (const Error& e) {
      security->fail_here("{}", e.what());
    }
  } else if (auto identity = node.find("identity")) {
    identity->fail_here("'identity' without 'security' (the directory of security init)");
  }
  apply_environment(config);
  return config;
}

}  // namespace mato::dds
