#include "command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "version.hpp"

namespace mato::service {
namespace {

// The parsed subcommands from `app` down, `app` first.
std::vector<const CLI::App*> parsed_chain(const CLI::App& app) {
  std::vector<const CLI::App*> chain{&app};
  for (;;) {
    const std::vector<CLI::App*> subs = chain.back()->get_subcommands();
    if (subs.empty()) return chain;
    chain.push_back(subs.front());
  }
}

std::string subcommand_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return names;
}

}  // namespace

std::string version_line(const std::string& process) {
  const VersionInfo v = version_info();
  return process + " " + std::string(v.version) + " (commit " + std::string(v.commit) + ", " +
         std::string(v.build_type) + ")";
}

void add_version_flag(CLI::App& app) {
  app.set_version_flag("--version", version_line(app.get_name()));
}

std::string describe_parse_error(const CLI::App& app, const CLI::ParseError& error) {
  const std::vector<const CLI::App*> chain = parsed_chain(app);
  std::string where;
  for (const CLI::App* level : chain) where += (where.empty() ? "" : " ") + level->get_name();
  const std::string help = " (see " + where + " --help)";
  // A token nobody took explains a missing required option (its name was misspelt) better than
  // the option does, so it is named first. Other errors (a bad value, too few values) name
  // their option themselves: "--gravity 0 0 -inf" is about --gravity, not about "-inf".
  const bool missing_or_extra = dynamic_cast<const CLI::RequiredError*>(&error) != nullptr ||
                                dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr;
  for (const CLI::App* level : chain) {
    if (!missing_or_extra) break;
    for (const std::string& token : level->remaining()) {
      if (token.starts_with("-")) return where + ": unknown option '" + token + "'" + help;
      if (level == chain.back() && !subcommand_names(*level).empty()) {
        return where + ": unknown subcommand '" + token + "' (one of: " + subcommand_names(*level) +
               ")";
      }
      return where + ": unexpected argument '" + token + "'" + help;
    }
  }
  const std::string what = error.what();
  if (what == "A subcommand is required") {
    return where + ": a subcommand is required (one of: " + subcommand_names(*chain.back()) + ")";
  }
  return where + ": " + what + help;
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))
      return app.exit(e);  // --help, --version
    std::fprintf(stderr, "%s\n", describe_parse_error(app, e).c_str());
    return kExitBadArguments;
  }
  return std::nullopt;
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || errno != 0 ||
            !std::isfinite(value) || !(value > 0.0))
          return "'" + text + "' is not a positive number";
        return {};
      },
      "POSITIVE");
}

CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        if (digits) std::strtoull(text.c_str(), nullptr, 10);
        if (!digits || errno == ERANGE)
          return "'" + text + "' is not a whole number from 0 to 2^64 - 1";
        return {};
      },
      "UINT");
}

namespace {

// "1", "0.5", "1e-3" -> the number; nullopt for anything else (empty, trailing text, NaN, inf,
// out of double's range).
std::optional<double> parse_finite(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

CLI::Validator number_in(double lo, double hi, const std::string& unit) {
  const std::string range =
      "from " + shown(lo) + " to " + shown(hi) + (unit.empty() ? "" : " (" + unit + ")");
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::optional<double> value = parse_finite(text);
        if (!value || !(*value >= lo && *value <= hi))
          return "'" + text + "' is not a number " + range;
        return {};
      },
      "NUMBER " + range);
}

CLI::Validator seconds_in(double lo, double hi) { return number_in(lo, hi, "s"); }

CLI::Validator wait_seconds() { return seconds_in(kMinWaitSeconds, kMaxWaitSeconds); }

CLI::Validator whole_number_in(long long lo, long long hi) {
  const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::size_t digits_from = !text.empty() && text.front() == '-' ? 1 : 0;
        const bool digits = text.size() > digits_from &&
                            text.find_first_not_of("0123456789", digits_from) == std::string::npos;
        errno = 0;
        const long long value = digits ? std::strtoll(text.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE || value < lo || value > hi)
          return "'" + text + "' is not a whole number " + range;
        return {};
      },
      "INT " + range);
}

}  // namespace mato::service
