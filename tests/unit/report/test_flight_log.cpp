// load_flight_log reads what the simulator's own StateLog writes (the format's one owner).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "mato/core/error.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/report/flight_log.hpp"
#include "mato/sim/state_log.hpp"

namespace mato::report {
namespace {

const model::Robot& robot() {
  static const model::Robot r =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  return r;
}

std::string temp_path(const char* name) { return ::testing::TempDir() + name; }

TEST(FlightLog, ReadsBackWhatTheSimulatorWrote) {
  const model::Model& model = robot().model;
  const std::string path = temp_path("flight_log_roundtrip.csv");
  std::vector<sim::SimState> written;
  {
    sim::StateLog log(path, model);
    const sim::JointCommand command = sim::JointCommand::zero(model.num_joints());
    for (int k = 0; k < 5; ++k) {
      sim::SimState s;
      s.time = 0.001 * k;
      s.step = static_cast<std::uint64_t>(k);
      s.q = VecX::Random(model.nq);
      s.q.segment<4>(3).normalize();
      s.v = VecX::Random(model.nv);
      s.tau = VecX::Zero(model.num_joints());
      s.foot_contact = {k % 2 == 0, true, false, k == 3};
      s.foot_force = Eigen::Matrix<double, 3, kNumLegs>::Random() * 100.0;
      s.body_contact = k == 4;
      log.write(s, command);
      written.push_back(s);
    }
  }
  const FlightLog read = load_flight_log(path, model);
  ASSERT_EQ(read.samples.size(), written.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    EXPECT_DOUBLE_EQ(read.samples[k].time, written[k].time);
    EXPECT_EQ(VecX(read.samples[k].q), written[k].q) << "sample " << k;  // %.17g is exact
    EXPECT_EQ(VecX(read.samples[k].v), written[k].v) << "sample " << k;
    EXPECT_EQ(read.samples[k].contacts, written[k].foot_contact);
    EXPECT_TRUE(read.samples[k].forces == written[k].foot_force) << "sample " << k;
    EXPECT_EQ(read.samples[k].body_contact, written[k].body_contact);
  }
  std::remove(path.c_str());
}

TEST(FlightLog, BadFilesNameWhatIsWrong) {
  const model::Model& model = robot().model;
  auto message_of = [&](const std::string& text) {
    const std::string path = temp_path("flight_log_bad.csv");
    std::ofstream(path) << text;
    try {
      load_flight_log(path, model);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = message_of("time,step\n0,0\n");
  EXPECT_NE(missing.find("no column"), std::string::npos) << missing;
  // A proper header, then a row with a word where a number belongs.
  const auto columns = sim::log_columns(model);
  std::string header, row;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) header += ',', row += ',';
    header += columns[i];
    row += i == 3 ? "oops" : "0";
  }
  const std::string bad_number = message_of(header + "\n" + row + "\n");
  EXPECT_NE(bad_number.find("line 2 column 4: 'oops'"), std::string::npos) << bad_number;
  EXPECT_NE(message_of(header + "\n").find("no samples"), std::string::npos);
  EXPECT_THROW(load_flight_log(temp_path("does_not_exist.csv"), model), Error);
}

}  // namespace
}  // namespace mato::report
