// Domain configuration from YAML and the environment, and participants on it.
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/dds/domain.hpp"
#include "mato/dds/participant.hpp"
#include "scoped_env.hpp"

namespace mato::dds {
namespace {

using test::ScopedEnv;
using ::testing::HasSubstr;

TEST(DomainId, ParsesOnlyWholeNumbersInRange) {
  EXPECT_EQ(parse_domain_id("0", "x"), 0u);
  EXPECT_EQ(parse_domain_id("232", "x"), 232u);
  EXPECT_THROW(parse_domain_id("233", "x"), Error);
  EXPECT_THROW(parse_domain_id("", "x"), Error);
  EXPECT_THROW(parse_domain_id("-1", "x"), Error);
  try {
    parse_domain_id("7a", "MATO_DOMAIN_ID");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "MATO_DOMAIN_ID='7a': expected a domain id, an integer in 0..232");
  }
}

TEST(DomainConfig, ComesFromTheEnvironment) {
  {
    ScopedEnv id("MATO_DOMAIN_ID", nullptr);
    EXPECT_EQ(DomainConfig::from_environment().domain_id, 0u);
  }
  ScopedEnv id("MATO_DOMAIN_ID", "42");
  EXPECT_EQ(DomainConfig::from_environment().domain_id, 42u);
  ScopedEnv bad("MATO_DOMAIN_ID", "x");
  EXPECT_THROW(DomainConfig::from_environment(), Error);
}

TEST(DomainConfig, ComesFromYamlAndTheEnvironmentOverrides) {
  ScopedEnv id("MATO_DOMAIN_ID", nullptr);
  ScopedEnv uri("CYCLONEDDS_URI", nullptr);
  const YamlNode node =
      YamlNode::load_string("domain_id: 17\nprofile: dds/loopback.xml\n", "service.yaml");
  const DomainConfig config = DomainConfig::from_yaml(node, MATO_DEPLOY_DIR);
  EXPECT_EQ(config.domain_id, 17u);
  EXPECT_EQ(config.cyclone_config,
            "file://" + (std::filesystem::path(MATO_DEPLOY_DIR) / "dds/loopback.xml").string());

  ScopedEnv env_id("MATO_DOMAIN_ID", "3");
  ScopedEnv env_uri("CYCLONEDDS_URI", "file:///elsewhere.xml");
  const DomainConfig overridden = DomainConfig::from_yaml(node, MATO_DEPLOY_DIR);
  EXPECT_EQ(overridden.domain_id, 3u);
  EXPECT_EQ(overridden.cyclone_config, "");  // Cyclone reads CYCLONEDDS_URI itself
}

TEST(DomainConfig, YamlErrorsNameFileLineAndField) {
  ScopedEnv id("MATO_DOMAIN_ID", nullptr);
  try {
    DomainConfig::from_yaml(YamlNode::load_string("domain_id: 1\nprofile: nope.xml\n", "svc.yaml"),
                            "/tmp");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("svc.yaml:2"));
    EXPECT_THAT(e.what(), HasSubstr("profile"));
    EXPECT_THAT(e.what(), HasSubstr("/tmp/nope.xml' does not exist"));
  }
  EXPECT_THROW(
      DomainConfig::from_yaml(YamlNode::load_string("domain_id: 300\n", "svc.yaml"), "/tmp"),
      Error);
  EXPECT_THROW(DomainConfig::from_yaml(YamlNode::load_string("domian_id: 3\n", "svc.yaml"), "/tmp"),
               Error);
}

TEST(ParticipantOnAnExplicitProfile, DiscoversItselfAndRefusesASecondExplicitDomain) {
  DomainConfig config;
  config.domain_id = 15;
  config.cyclone_config = "file://" MATO_DEPLOY_DIR "/dds/loopback.xml";
  Participant participant(config);
  EXPECT_EQ(participant.domain_id(), 15u);
  EXPECT_TRUE(participant.wait_for_participants(1, 5'000'000'000));
  EXPECT_GE(participant.discovered_participants(), 1u);
  try {
    Participant second(config);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("DDS domain 15 already exists in this process"));
  }
}

TEST(ParticipantOnAnExplicitProfile, ABrokenProfileFailsClearly) {
  DomainConfig config;
  config.domain_id = 16;
  config.cyclone_config =
      "<CycloneDDS><Domain><General><NoSuchSetting>1</NoSuchSetting></General></Domain></CycloneDDS>";
  try {
    Participant participant(config);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("creating DDS domain 16"));
  }
}

}  // namespace
}  // namespace mato::dds
