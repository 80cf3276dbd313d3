// `mato-gateway encode` and `decode` as a bench user runs them: stdin in, stdout out, exit
// status. The expected bytes are written out by hand from the protocol (robots.md) and the
// shipped spine table, as in tests/unit/hardware/test_spine_conversion.cpp.
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gateway_test_support.hpp"

namespace mato::test {
namespace {

// Runs `mato-gateway <mode>` with `input` on stdin; returns its stdout lines and exit status.
struct CommandRun {
  std::vector<std::string> lines;
  int status = -1;
};

CommandRun run_gateway(const std::string& mode, const std::string& input) {
  char path[] = "/tmp/mato_gateway_inspect_XXXXXX";
  const int fd = mkstemp(path);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::write(fd, input.data(), input.size()), static_cast<ssize_t>(input.size()));
  ::close(fd);
  ChildProcess child("/bin/sh", {"-c", gateway_executable() + " " + mode + " < " + path});
  CommandRun run;
  while (auto line = child.read_line(30 * kSecond)) run.lines.push_back(*line);
  run.status = child.wait_exit(30 * kSecond).value_or(-1);
  std::remove(path);
  return run;
}

const std::string kZeros = "[0,0,0,0,0,0,0,0,0,0,0,0]";

TEST(SystemGatewayInspect, EncodePrintsTheBytesEachBoardReceives) {
  // All zero but tau_ff of FR hip = 1 N m (spine -1.0f); flags FR 1, FL 3.
  const std::string command = "{\"q_des\":" + kZeros + ",\"qd_des\":" + kZeros +
                              ",\"kp\":" + kZeros + ",\"kd\":" + kZeros +
                              ",\"tau_ff\":[0,1,0,0,0,0,0,0,0,0,0,0],\"flags\":[1,3,0,0]}\n";
  const CommandRun run = run_gateway("encode", command);
  ASSERT_EQ(run.status, 0);
  ASSERT_EQ(run.lines.size(), 2u);
  // Board 0 (FR, FL): q_des_hip = +-pi/2 (0x3FC90FDB / 0xBFC90FDB), q_des_knee = +-4.35
  // (0x408B3333 / 0xC08B3333), tau_hip_ff[0] = -1.0 (0xBF800000) at word 26, flags 1, 3 at
  // words 30, 31, checksum 0xBF800002; every word's 16-bit halves low first, MSB first.
  const std::string zeros8 = std::string(8, '0');
  std::string board0 = zeros8 + zeros8 + "0fdb3fc9" + "0fdbbfc9" + "3333408b" + "3333c08b";
  for (int w = 6; w < 26; ++w) board0 += zeros8;
  board0 += "0000bf80";
  for (int w = 27; w < 30; ++w) board0 += zeros8;
  board0 +=
      "00010000"
      "00030000"
      "0002bf80";
  EXPECT_EQ(run.lines[0], "board0 " + board0);
  // Board 1 (HR, HL): hip offsets -pi/2, +pi/2; knee offsets -4.35, +4.35; all else zero, and
  // the offsets cancel in the checksum.
  std::string board1 = zeros8 + zeros8 + "0fdbbfc9" + "0fdb3fc9" + "3333c08b" + "3333408b";
  for (int w = 6; w < 33; ++w) board1 += zeros8;
  EXPECT_EQ(run.lines[1], "board1 " + board1);
}

TEST(SystemGatewayInspect, EncodeNamesTheBadLineAndFails) {
  const CommandRun run = run_gateway("encode", "{\"q_des\": [1, 2]}\n");
  EXPECT_EQ(run.status, 1);
  EXPECT_TRUE(run.lines.empty());
}

// A reply as a board leaves it in the 132-byte receive buffer: 15 words, the rest 0xAA.
std::string reply_hex(const std::string& fifteen_words) {
  std::string hex = fifteen_words;
  while (hex.size() < 264) hex += "aa";
  return hex;
}

TEST(SystemGatewayInspect, DecodePrintsJointValues) {
  // Board 0: q_abad[0] (FR abad) = 0.5f = 0x3F000000, word 0; q_hip[0] = pi/2 (model 0) at word 2;
  // qd_knee[1] (FL knee) = 1.0f = 0x3F800000 at word 11; flags 1, 1; checksum XOR words 0..13:
  // 0x3F000000 ^ 0x3FC90FDB ^ 0x3F800000 = 0x3F490FDB (flags cancel).
  std::string w0 = "00003f00" + std::string(8, '0') + "0fdb3fc9";
  for (int w = 3; w < 11; ++w) w0 += std::string(8, '0');
  w0 +=
      "00003f80"
      "00010000"
      "00010000"
      "0fdb3f49";
  // Board 1: all zero (spine zero = model -offset / ratio), flags 0, checksum 0.
  const std::string w1(120, '0');
  const CommandRun run =
      run_gateway("decode", "board0 " + reply_hex(w0) + "\nboard1 " + reply_hex(w1) + "\n");
  ASSERT_EQ(run.status, 0);
  ASSERT_EQ(run.lines.size(), 1u);
  const nlohmann::json json = nlohmann::json::parse(run.lines[0]);
  EXPECT_NEAR(json["q"][0].get<double>(), -0.5, 1e-7);     // FR abad sign -1
  EXPECT_NEAR(json["q"][1].get<double>(), 0.0, 1e-7);      // FR hip at its offset
  EXPECT_NEAR(json["qd"][5].get<double>(), 0.6429, 1e-7);  // FL knee: 1.0 * +0.6429
  // HR knee: spine 0 -> (0 - (-4.35)) * -0.6429 = -2.796615
  EXPECT_NEAR(json["q"][8].get<double>(), -2.796615, 1e-6);
  EXPECT_EQ(json["flags"], nlohmann::json::parse("[1,1,0,0]"));
}

TEST(SystemGatewayInspect, DecodeReportsAChecksumErrorAndFails) {
  std::string w0(120, '0');
  w0[7] = '1';  // q_abad[0] = 0x00010000 but the checksum says 0
  const CommandRun run = run_gateway(
      "decode", "board0 " + reply_hex(w0) + "\nboard1 " + reply_hex(std::string(120, '0')) + "\n");
  EXPECT_EQ(run.status, 1);
  EXPECT_TRUE(run.lines.empty());
}

TEST(SystemGatewayConfig, ShippedConfigRunsAndATypoIsRefused) {
  // The shipped services/gateway/gateway.yaml, every section parsed, for a short emulated run.
  const std::string config = std::string(MATO_DEPLOY_DIR) + "/../services/gateway/gateway.yaml";
  ChildProcess good(gateway_executable(), {"--config", config, "--spine", "emulated",
                                           "--fifo-priority", "0", "--duration", "0.3"});
  EXPECT_EQ(good.wait_exit(60 * kSecond), 0);
  char path[] = "/tmp/mato_gateway_config_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string typo = "safety:\n  comand_timeout: 0.05\n";
  ASSERT_EQ(::write(fd, typo.data(), typo.size()), static_cast<ssize_t>(typo.size()));
  ::close(fd);
  ChildProcess bad(gateway_executable(),
                   {"--config", path, "--spine", "emulated", "--duration", "0.3"});
  EXPECT_EQ(bad.wait_exit(60 * kSecond), 2);  // the message names file, line and field on stderr
  std::remove(path);
}

}  // namespace
}  // namespace mato::test
