// `mato report` as a user runs it on stores without plans (no planning, no gnuplot): a store
// that does not exist is refused naming it and is not created; an empty one gives a page with
// the header (date, commit, machine, build type), HTML tables and no <pre>, and says that
// --compute fills the empty Table I.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace mato::test {
namespace {

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CliReport, AStoreThatDoesNotExistIsRefusedAndNotCreated) {
  const fs::path store =
      fs::temp_directory_path() / ("cli_report_missing." + std::to_string(::getpid()));
  const CliResult r = run_mato("report --store " + store.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("report store '" + store.string() + "' is not a directory"));
  EXPECT_FALSE(fs::exists(store));
}

TEST(CliReport, AnEmptyStoreGivesAPageWithItsHeaderAndSaysHowToFillTableOne) {
  const fs::path store =
      fs::temp_directory_path() / ("cli_report_empty." + std::to_string(::getpid()));
  fs::remove_all(store);
  fs::create_directories(store);
  const CliResult r = run_mato("report --store " + store.string() + " --deploy " + MATO_DEPLOY_DIR);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(
      r.out,
      HasSubstr("report: No plans stored: `mato report --compute` plans the motions of Table I"));
  const CliResult version = run_mato("--version");
  const std::string commit = version.out.substr(version.out.find("commit ") + 7, 12);

  const std::string html = read(store / "report" / "index.html");
  EXPECT_THAT(html, ContainsRegex(
                        "Made [0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2} .* from commit <code>" +
                        commit));
  EXPECT_THAT(
      html,
      ContainsRegex(
          "\\((Release|Debug|RelWithDebInfo|MinSizeRel|none) build\\) on [^<]+, [0-9]+ cores"));
  EXPECT_THAT(html, HasSubstr("<p>No plans stored: <code>mato report --compute</code> plans"));
  EXPECT_THAT(html, HasSubstr("<table>"));
  EXPECT_THAT(html, Not(HasSubstr("<pre>")));
  EXPECT_THAT(html, Not(HasSubstr("| ---")));  // no Markdown table in the page
  const std::string md = read(store / "report" / "results.md");
  EXPECT_THAT(md, HasSubstr("from commit " + commit));
  EXPECT_THAT(md, HasSubstr("No plans stored: `mato report --compute`"));
  fs::remove_all(store);
}

}  // namespace
}  // namespace mato::test
