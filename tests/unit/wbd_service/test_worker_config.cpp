// mato-wbd's configuration file: the solver section reaches the consensus options the worker
// solves with, the defaults are the library's (what mato plan --local runs), and a bad entry is
// one error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mato/core/error.hpp"
#include "worker_config.hpp"

namespace mato::wbd_service {
namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    validate(load_worker_config(write_config("mato_wbd_bad.yaml", text)));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(WorkerConfig, TheShippedFileKeepsTheLibrarysSolverOptions) {
  const WorkerConfig c = load_worker_config(MATO_DEPLOY_DIR "/../services/wbd/mato-wbd.yaml");
  validate(c);
  const consensus::ConsensusOptions library;
  EXPECT_EQ(c.consensus.wholebody.fddp.max_iterations, library.wholebody.fddp.max_iterations);
  EXPECT_EQ(c.consensus.intermediate_fddp_iterations, library.intermediate_fddp_iterations);
  EXPECT_EQ(c.consensus.warm_start_wholebody, library.warm_start_wholebody);
}

TEST(WorkerConfig, TheSolverSectionReachesTheConsensusOptions) {
  const WorkerConfig c = load_worker_config(write_config(
      "mato_wbd_solver.yaml",
      "robots: .\nsolver:\n  fddp_iterations: 40\n  intermediate_fddp_iterations: 0\n  warm_start: false\n"));
  validate(c);
  EXPECT_EQ(c.consensus.wholebody.fddp.max_iterations, 40);
  EXPECT_EQ(c.consensus.intermediate_fddp_iterations, 0);
  EXPECT_FALSE(c.consensus.warm_start_wholebody);
  // 0: a continued solve gets the full budget too.
  EXPECT_EQ(consensus::wholebody_options_for(c.consensus, true).fddp.max_iterations, 40);
  // The rest stays the library's.
  const consensus::ConsensusOptions library;
  EXPECT_EQ(c.consensus.wholebody.fddp.gap_tolerance, library.wholebody.fddp.gap_tolerance);
  EXPECT_EQ(c.consensus.wholebody.problem.weights.com, library.wholebody.problem.weights.com);
}

TEST(WorkerConfig, BadSolverEntriesAreNamed) {
  EXPECT_NE(error_of("robots: .\nsolver:\n  fddp_iterations: 0\n").find("solver.fddp_iterations"),
            std::string::npos)
      << error_of("robots: .\nsolver:\n  fddp_iterations: 0\n");
  EXPECT_NE(error_of("robots: .\nsolver:\n  intermediate_fddp_iterations: -1\n")
                .find("intermediate_fddp_iterations"),
            std::string::npos);
  EXPECT_NE(
      error_of("robots: .\nsolver:\n  fddp_iteration: 10\n").find("unknown field 'fddp_iteration'"),
      std::string::npos);
  EXPECT_NE(error_of("robots: .\nsolver:\n  warm_start: maybe\n").find("warm_start"),
            std::string::npos);
  EXPECT_NE(error_of("robots: .\nsolver: 3\n").find("solver"), std::string::npos);
}

}  // namespace
}  // namespace mato::wbd_service
