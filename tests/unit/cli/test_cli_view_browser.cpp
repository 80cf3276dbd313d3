// `mato view`'s page in headless Chromium (Debian's chromium, software WebGL): the page of a
// twisting-jump plan and a real mato-sim log is drawn without a console error, the robot and
// the terrain are on the screen (hiding either changes many pixels), the robot moves (the
// slider's time, given as ?t=, changes the picture), and a page whose data did not load says
// so in its status line instead of drawing nothing.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "headless_chromium.hpp"
#include "png_image.hpp"
#include "view_inputs.hpp"

namespace mato::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;

constexpr int kWidth = 900, kHeight = 700;
// The 3D view is the window above the control panel (about 170 px): compare only its rows.
constexpr int kViewRows = 480;

class CliViewBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    inputs_ = new ViewInputs(make_view_inputs("cli_view_browser", 112));
    page_dir_ = inputs_->dir + "/page";
    const CliResult r = run_mato("view " + inputs_->plan + " " + inputs_->sim_log +
                                 " --plan-start 0 --out " + page_dir_);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() {
    if (inputs_ == nullptr) return;  // SetUpTestSuite failed, and said why
    fs::remove_all(inputs_->dir);
    delete inputs_;
    inputs_ = nullptr;
  }
  void SetUp() override {
    ASSERT_FALSE(chromium_path().empty())
        << "\n\n*** chromium is not installed: the browser test cannot run. deploy/mato-dev deps installs Debian's "
           "chromium; then re-run cmake. ***\n";
  }

  // A screenshot of the page at `query`, checked for page errors.
  static RgbImage shot(const std::string& query, const std::string& name) {
    const std::string png = inputs_->dir + "/" + name + ".png";
    const ChromiumRun run =
        chromium_screenshot("file://" + page_dir_ + "/index.html?" + query, png, kWidth, kHeight);
    EXPECT_EQ(run.status, 0) << run.log;
    EXPECT_THAT(page_errors(run.log), IsEmpty()) << query;
    return read_png(png);
  }

  static ViewInputs* inputs_;
  static std::string page_dir_;
};
ViewInputs* CliViewBrowser::inputs_ = nullptr;
std::string CliViewBrowser::page_dir_;

TEST_F(CliViewBrowser, TheRobotIsDrawnOnTheTerrainAndMovesWithTheSlider) {
  const RgbImage start = shot("t=0", "start");
  const RgbImage airborne = shot("t=0.45", "airborne");
  const RgbImage no_robot = shot("t=0&hide=robot", "no_robot");
  const RgbImage no_terrain = shot("t=0&hide=terrain", "no_terrain");
  ASSERT_EQ(start.width, kWidth);
  ASSERT_EQ(start.height, kHeight);
  const double moved = differing_fraction(start, airborne, kViewRows);
  const double robot = differing_fraction(start, no_robot, kViewRows);
  const double terrain = differing_fraction(start, no_terrain, kViewRows);
  RecordProperty("moved", std::to_string(moved));  // in the XML of --gtest_output, for the docs
  RecordProperty("robot", std::to_string(robot));
  RecordProperty("terrain", std::to_string(terrain));
  // Two standing robots (plan and dropped flight) are a few percent of the view; the jump's
  // takeoff moves the plan's and the flight's lies on the ground by then.
  EXPECT_GT(robot, 0.01) << "the robots are not drawn: hiding them changes " << robot;
  EXPECT_GT(moved, 0.01) << "the robot does not move between t = 0 and 0.45 s: " << moved;
  EXPECT_GT(terrain, 0.2) << "the ground is not drawn: hiding it changes " << terrain;
  EXPECT_LT(differing_fraction(start, shot("t=0", "start_again"), kViewRows), 0.001)
      << "the picture is not repeatable";
}

TEST_F(CliViewBrowser, ThePageSaysItDrewTheFrameOfTheSlidersTime) {
  const ChromiumRun run =
      chromium_dump_dom("file://" + page_dir_ + "/index.html?t=0.45", kWidth, kHeight);
  EXPECT_EQ(run.status, 0) << run.log;
  EXPECT_THAT(page_errors(run.log), IsEmpty());
  EXPECT_THAT(run.out, HasSubstr("data-state=\"drawn\""));
  EXPECT_THAT(run.out, HasSubstr("data-t=\"0.450\""));
  EXPECT_THAT(run.out, HasSubstr("plan frame 46/101"));
  EXPECT_THAT(run.out, HasSubstr("17 shapes on 13 bodies"));
  EXPECT_THAT(run.out, Not(HasSubstr("data-state=\"error\"")));
}

TEST_F(CliViewBrowser, APageWhoseDataDidNotLoadSaysSo) {
  const std::string broken = inputs_->dir + "/broken";
  fs::copy(page_dir_, broken);
  fs::remove(broken + "/index.data.js");
  const ChromiumRun run =
      chromium_dump_dom("file://" + broken + "/index.html?t=0", kWidth, kHeight);
  EXPECT_EQ(run.status, 0) << run.log;
  EXPECT_THAT(run.out, HasSubstr("data-state=\"error\""));
  EXPECT_THAT(run.out, HasSubstr("cannot load file://" + broken + "/index.data.js"));
  EXPECT_THAT(run.out, HasSubstr("no replay data"));
  EXPECT_THAT(page_errors(run.log), Not(IsEmpty()));  // the scan sees what the page saw
}

}  // namespace
}  // namespace mato::test
