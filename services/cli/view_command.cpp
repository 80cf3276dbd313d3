// `mato view [PLAN.json] [FLIGHT_DIR | sim.csv] [--motion SPEC] [--robots DIR] [--out DIR]
// [--plan-start S] [--tail S]`: writes an offline 3D replay page of a plan and the flight that
// flew it (view_page.hpp, docs/cli.md).
#include <cstdio>
#include <filesystem>
#include <optional>

#include "command.hpp"
#include "command_line.hpp"
#include "mato/core/error.hpp"
#include "report_store.hpp"
#include "view_build.hpp"
#include "view_page.hpp"

namespace mato::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDescription =
    R"(Replays a plan and a flight in 3D in the browser: the robot from its URDF's visual shapes, on
the motion spec's terrain, with a time slider, play/pause/speed, contact forces as arrows, CoM
and foot traces, stance shading on the timeline and the equimomental ellipsoid of the plan.
Inputs: a plan file (mato plan --out, or a stored plan record), and/or a flight: a folder with
flight.json (deploy/mato-dev demo, mato execute --record: its plan comes along) or a bare
sim.csv (then --plan-start is needed). Joint and link poses are computed here by the robot
model's forward kinematics; the page opens offline from the file (three.js is copied beside it).
Page parameters: index.html?t=0.5 shows t = 0.5 s paused; &hide=robot,terrain,traces,forces,
ellipsoid,plan,flight; &layout=side puts the flight beside the plan; &speed=0.25.
Exit status: 0 when the page is written, 2 for bad arguments or files.)";

class ViewCommand final : public Command {
 public:
  std::string name() const override { return "view"; }
  std::string summary() const override {
    return "3D replay of a plan and its flight in the browser (offline HTML)";
  }

  void configure(CLI::App& app) override {
    app.footer(kDescription);
    app.add_option("inputs", inputs_, "PLAN.json and/or FLIGHT_DIR | sim.csv")
        ->required()
        ->expected(1, 2);
    app.add_option("--motion", motion_,
                   "motion spec file or name in deploy/motions (default: the plan's)");
    app.add_option("--robots", robots_dir_,
                   "robot directory (default: robots/ beside the motion's folder)");
    app.add_option("--out", out_,
                   "page directory (default: view/ beside the flight, else <plan>.view/)");
    app.add_option("--plan-start", plan_start_s_,
                   "sim time (s) of the plan's start in a bare sim.csv")
        ->check(service::seconds_in(0.0, 1e6));
    app.add_option("--tail", tail_s_, "seconds of flight shown after the plan's end")
        ->check(service::seconds_in(0.0, 3600.0))
        ->capture_default_str();
  }

  int run() override {
    ViewInputs in;
    in.motion = motion_;
    in.robots_dir = robots_dir_;
    in.tail_s = tail_s_;
    std::string flight_arg;
    for (const std::string& arg : inputs_) {
      ensure(fs::exists(arg),
             "input '{}' does not exist (a plan file, a flight folder or a sim.csv)", arg);
      const bool is_plan = fs::is_regular_file(arg) && fs::path(arg).extension() == ".json";
      if (is_plan) {
        ensure(in.plan_path.empty(), "two plans given ('{}', '{}'): name one plan and one flight",
               in.plan_path, arg);
        in.plan_path = arg;
      } else {
        ensure(flight_arg.empty(), "two flights given ('{}', '{}'): name one plan and one flight",
               flight_arg, arg);
        flight_arg = arg;
      }
    }
    if (!flight_arg.empty()) in.flight = flight_of(flight_arg, in.plan_path);
    if (out_.empty()) out_ = default_out(flight_arg, in.plan_path);
    const ViewScene scene = build_view_scene(in);
    write_view_assets(default_web_dir(), out_);
    const std::string page = write_view_page(out_, "index", view_json(scene));
    std::printf("view: %s (%s)\nview: open file://%s in a browser\n", page.c_str(),
                frames_summary(scene).c_str(), fs::absolute(page).lexically_normal().c_str());
    return 0;
  }

 private:
  // A flight folder brings its plan; a bare sim.csv needs the plan and --plan-start.
  ViewFlight flight_of(const std::string& arg, std::string& plan_path) const {
    ViewFlight flight;
    if (fs::is_directory(arg)) {
      const FlightEntry entry = read_flight_entry(arg);
      if (plan_path.empty()) plan_path = entry.plan_path;
      flight = {entry.log_path, entry.plan_start_s, entry.controller, entry.robot};
      if (plan_start_s_) flight.plan_start_s = *plan_start_s_;
      return flight;
    }
    ensure(!plan_path.empty(),
           "sim log '{}' alone has no plan: name the plan file too (or the flight's folder)", arg);
    ensure(plan_start_s_.has_value(),
           "sim log '{}' is a bare log: --plan-start S gives the sim time of the plan's start "
           "(a flight folder's flight.json has it)",
           arg);
    flight.log_path = arg;
    flight.plan_start_s = *plan_start_s_;
    return flight;
  }

  static std::string default_out(const std::string& flight_arg, const std::string& plan_path) {
    if (flight_arg.empty()) return fs::path(plan_path).replace_extension(".view").string();
    const fs::path folder =
        fs::is_directory(flight_arg) ? fs::path(flight_arg) : fs::path(flight_arg).parent_path();
    return (folder / "view").string();
  }

  static std::string frames_summary(const ViewScene& scene) {
    std::string s;
    for (const ViewTrack& t : scene.tracks) {
      if (!s.empty()) s += ", ";
      s += t.name + " " + std::to_string(t.frames.size()) + " frames";
    }
    return s;
  }

  std::vector<std::string> inputs_;
  std::string motion_, robots_dir_, out_;
  std::optional<double> plan_start_s_;
  double tail_s_ = 2.0;
};

}  // namespace

std::unique_ptr<Command> make_view_command() { return std::make_unique<ViewCommand>(); }

}  // namespace mato::cli
