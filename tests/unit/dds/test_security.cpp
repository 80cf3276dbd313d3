// DDS Security configuration (security.hpp) on the files of the real deploy/security/init.sh:
// the files of an identity are found, each missing or wrong file is one error naming it, the
// environment and YAML select it, and Cyclone's plugins accept the result (a secured
// participant is created) and refuse a certificate the CA did not sign.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/core/error.hpp"
#include "mato/dds/domain.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/security.hpp"
#include "scoped_env.hpp"

namespace mato::dds {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::ScopedEnv;

// A fresh `security init` directory per name (trusted: our CA; rogue: another one).
fs::path made(const std::string& name) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("mato_security_" + name + "_" + std::to_string(::getpid()));
  if (!fs::exists(dir / "ca.pem")) {
    const std::string command = std::string(MATO_DEPLOY_DIR) + "/security/init.sh " + dir.string() +
                                " --days 2 2>/dev/null";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  }
  return dir;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SecurityConfig, FindsTheFilesOfAnIdentity) {
  const fs::path dir = made("trusted");
  const SecurityConfig c = SecurityConfig::from_directory(dir, "mato-mpc");
  EXPECT_EQ(c.identity, "mato-mpc");
  EXPECT_EQ(c.identity_ca, dir / "ca.pem");
  EXPECT_EQ(c.permissions_ca, dir / "ca.pem");
  EXPECT_EQ(c.governance, dir / "governance.p7s");
  EXPECT_EQ(c.certificate, dir / "identities/mato-mpc/cert.pem");
  EXPECT_EQ(c.private_key, dir / "identities/mato-mpc/key.pem");
  EXPECT_EQ(c.permissions, dir / "identities/mato-mpc/permissions.p7s");
}

TEST(SecurityConfig, EachMissingOrWrongFileIsNamed) {
  const fs::path dir = made("broken");
  EXPECT_THAT(error_of([&] { SecurityConfig::from_directory(dir / "nope", "mato-mpc"); }),
              HasSubstr("directory '" + (dir / "nope").string() + "' does not exist"));
  EXPECT_THAT(error_of([&] { SecurityConfig::from_directory(dir, "mallory"); }),
              HasSubstr("no identity 'mallory'"));
  EXPECT_THAT(error_of([&] { SecurityConfig::from_directory(dir, "../x"); }),
              HasSubstr("is not a name"));

  std::ofstream(dir / "identities/mato-cen/cert.pem") << "not a certificate\n";
  EXPECT_THAT(error_of([&] { SecurityConfig::from_directory(dir, "mato-cen"); }),
              HasSubstr("identity certificate '" + (dir / "identities/mato-cen/cert.pem").string() +
                        "' is not one"));
  fs::remove(dir / "identities/mato-wbd/permissions.p7s");
  EXPECT_THAT(
      error_of([&] { SecurityConfig::from_directory(dir, "mato-wbd"); }),
      HasSubstr("signed permissions document '" +
                (dir / "identities/mato-wbd/permissions.p7s").string() + "' does not exist"));
  fs::copy_file(dir / "governance.xml", dir / "identities/mato-sim/key.pem",
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(error_of([&] { SecurityConfig::from_directory(dir, "mato-sim"); }),
              HasSubstr("private key"));
}

TEST(SecurityConfig, ComesFromTheEnvironment) {
  const fs::path dir = made("trusted");
  {
    ScopedEnv sec("MATO_DDS_SECURITY", nullptr);
    EXPECT_FALSE(SecurityConfig::from_environment());
  }
  {
    ScopedEnv sec("MATO_DDS_SECURITY", "");
    EXPECT_FALSE(SecurityConfig::from_environment());
  }
  ScopedEnv sec("MATO_DDS_SECURITY", dir.c_str());
  {
    ScopedEnv id("MATO_DDS_IDENTITY", nullptr);
    EXPECT_THAT(error_of([] { SecurityConfig::from_environment(); }),
                HasSubstr("MATO_DDS_IDENTITY"));
  }
  ScopedEnv id("MATO_DDS_IDENTITY", "operator");
  auto c = DomainConfig::from_environment().security;
  ASSERT_TRUE(c);
  EXPECT_EQ(c->identity, "operator");
}

TEST(SecurityConfig, ComesFromYamlAndTheEnvironmentOverridesIt) {
  const fs::path dir = made("trusted");
  ScopedEnv sec("MATO_DDS_SECURITY", nullptr);
  const std::string yaml = "security: " + dir.string() + "\nidentity: mato-wbd\n";
  auto c = DomainConfig::from_yaml(YamlNode::load_string(yaml, "svc.yaml"), "/tmp").security;
  ASSERT_TRUE(c);
  EXPECT_EQ(c->identity, "mato-wbd");
  EXPECT_THAT(error_of([&] {
                DomainConfig::from_yaml(YamlNode::load_string("identity: x\n", "svc.yaml"), "/tmp");
              }),
              HasSubstr("'identity' without 'security'"));
  EXPECT_THAT(error_of([&] {
                DomainConfig::from_yaml(
                    YamlNode::load_string("security: " + dir.string() + "\n", "svc.yaml"), "/tmp");
              }),
              HasSubstr("needs 'identity'"));
  ScopedEnv off("MATO_DDS_SECURITY", "");
  EXPECT_FALSE(DomainConfig::from_yaml(YamlNode::load_string(yaml, "svc.yaml"), "/tmp").security);
}

TEST(SecuredParticipant, IsCreatedByCyclonesPluginsWithAnIdentityOfTheCa) {
  DomainConfig config = DomainConfig::from_environment();
  config.security = SecurityConfig::from_directory(made("trusted"), "operator");
  Participant participant(config);
  EXPECT_GT(participant.handle(), 0);
}

TEST(SecuredParticipant, IsRefusedACertificateTheCaDidNotSign) {
  const fs::path trusted = made("forged");
  const fs::path rogue = made("rogue");
  // A key pair made by another CA, dropped into our directory under a trusted name.
  for (const char* file : {"cert.pem", "key.pem"})
    fs::copy_file(rogue / "identities/operator" / file, trusted / "identities/operator" / file,
                  fs::copy_options::overwrite_existing);
  DomainConfig config = DomainConfig::from_environment();
  config.security = SecurityConfig::from_directory(trusted, "operator");
  const std::string error = error_of([&] { Participant participant(config); });
  EXPECT_THAT(error, HasSubstr("creating a secured participant"));
  EXPECT_THAT(error, HasSubstr("as identity 'operator'"));
  EXPECT_THAT(error, HasSubstr((trusted / "identities/operator/cert.pem").string()));
}

}  // namespace
}  // namespace mato::dds
