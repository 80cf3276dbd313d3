// mato-cen's configuration: a motions directory that is named must exist (an installed
// mato-cen whose config points nowhere refuses to start, naming the path); none at all is
// allowed (requests then carry their motion).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cen_config.hpp"
#include "mato/core/error.hpp"

namespace mato::cen_service {
namespace {

CenConfig config_with_motions(const std::string& motions) {
  CenConfig c;
  c.robots_dir = MATO_DEPLOY_DIR "/robots";
  c.motions_dir = motions;
  return c;
}

TEST(CenConfig, AMissingMotionsDirectoryIsRefusedByName) {
  const std::string missing =
      (std::filesystem::path(::testing::TempDir()) / "no_such_motions").string();
  try {
    validate(config_with_motions(missing));
    FAIL() << "a missing motions directory was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("motions directory '" + missing + "' does not exist"),
              std::string::npos)
        << e.what();
  }
}

TEST(CenConfig, TheShippedMotionsAndNoMotionsAreAccepted) {
  EXPECT_NO_THROW(validate(config_with_motions(MATO_DEPLOY_DIR "/motions")));
  EXPECT_NO_THROW(validate(config_with_motions("")));
}

TEST(CenConfig, TheShippedFileNamesDirectoriesThatExist) {
  const CenConfig c = load_cen_config(MATO_DEPLOY_DIR "/../services/cen/mato-cen.yaml");
  EXPECT_NO_THROW(validate(c));
  EXPECT_TRUE(std::filesystem::is_directory(c.motions_dir)) << c.motions_dir;
}

}  // namespace
}  // namespace mato::cen_service
