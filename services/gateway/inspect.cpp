#include "inspect.hpp"

#include <array>
#include <istream>
#include <optional>
#include <ostream>
#include <string>

#include <spdlog/fmt/fmt.h>
#include <nlohmann/json.hpp>

#include "mato/core/error.hpp"

namespace mato::gateway {
namespace {

using hardware::JointCommand;
using hardware::JointVector;
using hardware::SpineBuffer;

JointVector twelve(const nlohmann::json& line, const char* key) {
  ensure(line.contains(key), "missing \"{}\"", key);
  const nlohmann::json& values = line.at(key);
  ensure(values.is_array() && values.size() == kNumJoints, "\"{}\" must be an array of {} numbers",
         key, kNumJoints);
  JointVector out;
  for (int j = 0; j < kNumJoints; ++j) {
    const nlohmann::json& v = values[static_cast<std::size_t>(j)];
    ensure(v.is_number(), "\"{}\"[{}] is not a number", key, j);
    out[j] = v.get<double>();
  }
  return out;
}

JointCommand parse_command(const std::string& text) {
  const nlohmann::json line = nlohmann::json::parse(text);
  ensure(line.is_object(), "expected a JSON object");
  for (const auto& item : line.items()) {
    const std::string& key = item.key();
    ensure(key == "q_des" || key == "qd_des" || key == "kp" || key == "kd" || key == "tau_ff" ||
               key == "flags",
           "unknown key \"{}\" (expected q_des, qd_des, kp, kd, tau_ff, flags)", key);
  }
  JointCommand c;
  c.q_des = twelve(line, "q_des");
  c.qd_des = twelve(line, "qd_des");
  c.kp = twelve(line, "kp");
  c.kd = twelve(line, "kd");
  c.tau_ff = twelve(line, "tau_ff");
  ensure(line.contains("flags"), "missing \"flags\"");
  const nlohmann::json& flags = line.at("flags");
  ensure(flags.is_array() && flags.size() == kNumLegs, "\"flags\" must be an array of {} integers",
         kNumLegs);
  for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
    ensure(flags[leg].is_number_integer(), "\"flags\"[{}] is not an integer", leg);
    const auto value = flags[leg].get<std::int64_t>();
    ensure(value >= INT32_MIN && value <= INT32_MAX, "\"flags\"[{}] = {} does not fit int32", leg,
           value);
    c.flags[leg] = static_cast<std::int32_t>(value);
  }
  return c;
}

std::string to_hex(const SpineBuffer& bytes) {
  std::string hex;
  hex.reserve(2 * bytes.size());
  for (std::uint8_t b : bytes) hex += fmt::format("{:02x}", b);
  return hex;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

SpineBuffer from_hex(const std::string& hex) {
  ensure(hex.size() == 2 * hardware::kSpineTransferBytes || hex.size() == 2 * hardware::kReplyBytes,
         "expected {} hex digits (the 132-byte receive buffer) or {} (the 60-byte reply), got {}",
         2 * hardware::kSpineTransferBytes, 2 * hardware::kReplyBytes, hex.size());
  SpineBuffer bytes{};
  for (std::size_t i = 0; i < hex.size() / 2; ++i) {
    const int high = hex_digit(hex[2 * i]), low = hex_digit(hex[2 * i + 1]);
    ensure(high >= 0 && low >= 0, "'{}' at digit {} is not hexadecimal", hex.substr(2 * i, 2),
           2 * i);
    bytes[i] = static_cast<std::uint8_t>(16 * high + low);
  }
  return bytes;
}

}  // namespace

int run_encode(std::istream& in, std::ostream& out, std::ostream& err,
               const hardware::SpineConversion& conversion) {
  int status = 0;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const JointCommand command = parse_command(text);
      for (int board = 0; board < hardware::kSpineBoards; ++board)
        out << "board" << board << ' '
            << to_hex(hardware::encode_command(conversion.to_board(command, board))) << '\n';
      out.flush();
    } catch (const std::exception& e) {
      err << "mato-gateway encode: line " << line << ": " << e.what() << '\n';
      status = 1;
    }
  }
  return status;
}

int run_decode(std::istream& in, std::ostream& out, std::ostream& err,
               const hardware::SpineConversion& conversion) {
  int status = 0;
  std::array<std::optional<SpineBuffer>, hardware::kSpineBoards> pending;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const std::size_t space = text.find(' ');
      const std::string label = text.substr(0, space);
      ensure(label == "board0" || label == "board1",
             "expected 'board0 <hex>' or 'board1 <hex>', got '{}'", label.substr(0, 20));
      ensure(space != std::string::npos, "{}: no hex bytes", label);
      std::string hex = text.substr(space + 1);
      while (!hex.empty() && (hex.back() == '\r' || hex.back() == ' ')) hex.pop_back();
      pending[label == "board0" ? 0 : 1] = from_hex(hex);
    } catch (const std::exception& e) {
      err << "mato-gateway decode: line " << line << ": " << e.what() << '\n';
      status = 1;
      continue;
    }
    if (!pending[0] || !pending[1]) continue;
    hardware::JointMeasurement m;
    bool good = true;
    for (int board = 0; board < hardware::kSpineBoards; ++board) {
      const auto decoded = hardware::decode_reply(*pending[static_cast<std::size_t>(board)]);
      if (!decoded.valid()) {
        err << fmt::format(
            "mato-gateway decode: line {}: board{} reply checksum error: received 0x{:08x}, computed "
            "0x{:08x} (XOR of words 0..13); reply discarded\n",
            line, board, decoded.received_checksum, decoded.computed_checksum);
        good = false;
        continue;
      }
      conversion.from_board(decoded.frame, board, m);
    }
    pending = {};
    if (!good) {
      status = 1;
      continue;
    }
    nlohmann::json json;
    // "+ 0.0" prints a zero times a negative sign as 0, not -0.
    json["q"] = std::vector<double>(kNumJoints);
    json["qd"] = std::vector<double>(kNumJoints);
    for (int j = 0; j < kNumJoints; ++j) {
      json["q"][static_cast<std::size_t>(j)] = m.q[j] + 0.0;
      json["qd"][static_cast<std::size_t>(j)] = m.qd[j] + 0.0;
    }
    json["flags"] = std::vector<int>(m.flags.begin(), m.flags.end());
    out << json.dump() << '\n';
    out.flush();
  }
  if (pending[0] || pending[1]) {
    err << "mato-gateway decode: input ended with an unpaired board" << (pending[0] ? 0 : 1)
        << " line\n";
    status = 1;
  }
  return status;
}

}  // namespace mato::gateway
