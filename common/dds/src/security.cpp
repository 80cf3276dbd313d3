#include "mato/dds/security.hpp"

#include <cstdlib>
#include <fstream>

#include "mato/core/error.hpp"

namespace mato::dds {

namespace {

namespace fs = std::filesystem;

// The first bytes of a file, enough to tell a PEM block or an S/MIME message.
std::string head_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text(256, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

fs::path checked_file(const fs::path& path, std::string_view what, std::string_view marker) {
  ensure(fs::is_regular_file(path), "DDS security: {} '{}' does not exist", what, path.string());
  std::ifstream probe(path);
  ensure(probe.good(), "DDS security: {} '{}' cannot be read (permissions?)", what, path.string());
  ensure(head_of(path).find(marker) != std::string::npos,
         "DDS security: {} '{}' is not one (expected '{}' in it)", what, path.string(), marker);
  return fs::absolute(path);
}

std::string file_uri(const fs::path& path) { return "file:" + path.string(); }

}  // namespace

SecurityConfig SecurityConfig::from_directory(const fs::path& dir, std::string_view identity) {
  ensure(fs::is_directory(dir),
         "DDS security: directory '{}' does not exist (make it with "
         "`deploy/mato-dev security init {}`)",
         dir.string(), dir.string());
  ensure(!identity.empty() && identity.find('/') == std::string_view::npos && identity != "." &&
             identity != "..",
         "DDS security: identity '{}' is not a name", identity);
  const fs::path id = dir / "identities" / std::string(identity);
  ensure(fs::is_directory(id), "DDS security: no identity '{}' in '{}' (no directory '{}')",
         identity, dir.string(), id.string());
  SecurityConfig c;
  c.identity = std::string(identity);
  c.identity_ca = checked_file(dir / "ca.pem", "CA certificate", "-----BEGIN CERTIFICATE-----");
  c.permissions_ca = c.identity_ca;
  c.governance = checked_file(dir / "governance.p7s", "signed governance document", "MIME-Version");
  c.certificate =
      checked_file(id / "cert.pem", "identity certificate", "-----BEGIN CERTIFICATE-----");
  c.private_key = checked_file(id / "key.pem", "private key", "PRIVATE KEY-----");
  c.permissions =
      checked_file(id / "permissions.p7s", "signed permissions document", "MIME-Version");
  return c;
}

std::optional<SecurityConfig> SecurityConfig::from_environment() {
  const char* dir = std::getenv("MATO_DDS_SECURITY");
  if (dir == nullptr || *dir == '\0') return std::nullopt;
  const char* identity = std::getenv("MATO_DDS_IDENTITY");
  ensure(identity != nullptr && *identity != '\0',
         "MATO_DDS_SECURITY='{}' is set but MATO_DDS_IDENTITY (this process's identity) is not",
         dir);
  return from_directory(dir, identity);
}

fs::path security_plugin_directory() {
  const fs::path dir = MATO_DDS_SECURITY_PLUGIN_DIR;
  for (const char* plugin :
       {"libdds_security_auth.so", "libdds_security_ac.so", "libdds_security_crypto.so"})
    ensure(fs::is_regular_file(dir / plugin),
           "DDS security: Cyclone's plugin '{}' is missing (Debian package libddsc0debian)",
           (dir / plugin).string());
  return dir;
}

void add_security_properties(dds_qos_t* qos, const SecurityConfig& s) {
  const fs::path plugins = security_plugin_directory();
  const struct {
    const char* kind;
    const char* library;
    const char* suffix;
  } libraries[] = {{"auth", "libdds_security_auth.so", "authentication"},
                   {"access", "libdds_security_ac.so", "access_control"},
                   {"crypto", "libdds_security_crypto.so", "crypto"}};
  for (const auto& l : libraries) {
    const std::string prefix = std::string("dds.sec.") + l.kind + ".library.";
    dds_qset_prop(qos, (prefix + "path").c_str(), (plugins / l.library).c_str());
    dds_qset_prop(qos, (prefix + "init").c_str(), (std::string("init_") + l.suffix).c_str());
    dds_qset_prop(qos, (prefix + "finalize").c_str(),
                  (std::string("finalize_") + l.suffix).c_str());
  }
  dds_qset_prop(qos, "dds.sec.auth.identity_ca", file_uri(s.identity_ca).c_str());
  dds_qset_prop(qos, "dds.sec.auth.identity_certificate", file_uri(s.certificate).c_str());
  dds_qset_prop(qos, "dds.sec.auth.private_key", file_uri(s.private_key).c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions_ca", file_uri(s.permissions_ca).c_str());
  dds_qset_prop(qos, "dds.sec.access.governance", file_uri(s.governance).c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions", file_uri(s.permissions).c_str());
}

}  // namespace mato::dds
