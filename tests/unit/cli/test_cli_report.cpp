// `mato report` as a user runs it on stores without plans (no planning): a store that does not
// exist is refused naming it and is not created; an empty one gives a page with the header
// (date, commit, machine, build type), HTML tables and no <pre>, and says that --compute fills
// the empty Table I; a stored campaign table gives its tally and figures (gnuplot), and a
// malformed one an error naming its file and line.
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

// A campaign table as `mato campaign` writes it (campaign_table.cpp's columns), 6 trials.
constexpr const char* kCampaignCsv =
    "trial,seed,domain,total_mass_scale,friction,torque_limit_scale,ground_height_mm,push_Ns,"
    "push_time_s,latency_ms,sensor_noise,verdict,yaw_change_deg,planned_yaw_deg,yaw_error_deg,"
    "xy_error_m,min_up,max_yaw_error_deg,max_com_error_m,max_am_error,plan_start_s,wall_s,failure\n"
    "0,1,200,0.93,0.96,0.90,3.76,1.44,2.73,3.10,1.00,fail,182.35,0.00,182.36,0.12,-0.99,195.7,0.2,"
    "2.3,0.0,8.8,\"tipped: up-axis z -1.00 at plan time 1.60 s (< 0.80), then more\"\n"
    "1,2,201,1.08,0.98,0.91,-4.84,1.19,2.86,1.62,1.00,fail,nan,nan,nan,nan,nan,nan,nan,nan,-1.0,"
    "7.0,\"the plan never started\"\n"
    "2,3,200,1.01,0.55,0.95,1.00,0.20,1.00,0.50,1.00,pass,178.2,180.0,-1.8,0.02,0.98,4.1,0.02,0.3,"
    "0.8,6.1,\"\"\n"
    "3,4,201,0.97,0.70,0.99,-2.00,0.80,3.00,0.10,1.00,pass,181.0,180.0,1.0,0.03,0.99,3.2,0.02,0.3,"
    "0.8,6.0,\"\"\n"
    "4,5,200,1.05,0.85,0.92,8.00,1.90,0.70,3.90,1.00,fail,140.0,180.0,-40.0,0.30,0.60,45.0,0.2,1.0,"
    "0.8,6.2,\"final yaw -40.0 deg off the plan's (> 15.0)\"\n"
    "5,6,201,0.91,0.62,0.97,0.50,0.40,2.00,1.00,1.00,pass,180.5,180.0,0.5,0.01,0.99,2.0,0.01,0.2,"
    "0.8,6.0,\"\"\n";

TEST(CliReport, AStoredCampaignGivesItsTallyAndFigures) {
  const fs::path store =
      fs::temp_directory_path() / ("cli_report_campaign." + std::to_string(::getpid()));
  fs::remove_all(store);
  fs::create_directories(store / "campaigns" / "tj");
  std::ofstream(store / "campaigns" / "tj" / "campaign.csv") << kCampaignCsv;
  const CliResult r = run_mato("report --store " + store.string() + " --deploy " + MATO_DEPLOY_DIR);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = read(store / "report" / "results.md");
  EXPECT_THAT(md, HasSubstr("## Monte Carlo campaigns"));
  EXPECT_THAT(md, HasSubstr("| tj | 3 of 6 trials pass (50 %), 5 flown to the end |"));
  // One pass-rate figure per knob the trials drew, and the yaw-error histogram.
  for (const char* knob : {"mass", "friction", "torque", "ground", "push", "latency"}) {
    EXPECT_TRUE(
        fs::exists(store / "report" / (std::string("campaign_tj_pass_by_") + knob + ".svg")))
        << knob;
  }
  EXPECT_TRUE(fs::exists(store / "report" / "campaign_tj_yaw_error.png"));
  const std::string html = read(store / "report" / "index.html");
  EXPECT_THAT(html, HasSubstr("<img src=\"campaign_tj_yaw_error.svg\""));
  // The friction figure's data: 4 bins of 0.1075 over [0.55, 0.98]; the passes drew 0.55, 0.62
  // and 0.70 (bins 1 and 2), the failures 0.85, 0.96 and 0.98 (bins 3 and 4): 100, 100, 0, 0 %.
  const std::string data = read(store / "report" / "campaign_tj_pass_by_friction.dat");
  EXPECT_THAT(data, HasSubstr("0.60375 100\n0.71125 100\n0.81875 0\n0.92625 0\n"));

  // A malformed row is one error naming the file and the line, and no page.
  std::ofstream(store / "campaigns" / "tj" / "campaign.csv")
      << std::string(kCampaignCsv).substr(0, std::string(kCampaignCsv).find('\n') + 1)
      << "0,1,200,0.93,heavy,0.90,3.76,1.44,2.73,3.10,1.00,fail,1,1,1,1,1,1,1,1,0,1,\"\"\n";
  fs::remove(store / "report" / "index.html");
  const CliResult bad =
      run_mato("report --store " + store.string() + " --deploy " + MATO_DEPLOY_DIR);
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("campaign.csv:2: column friction is 'heavy', not a number"));
  EXPECT_FALSE(fs::exists(store / "report" / "index.html"));
  fs::remove_all(store);
}

}  // namespace
}  // namespace mato::test
