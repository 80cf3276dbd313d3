#include "report_store.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "mato/core/error.hpp"

namespace mato::cli {

namespace fs = std::filesystem;

std::string plan_path(const std::string& store, const std::string& motion,
                      const std::string& variant) {
  return (fs::path(store) / "plans" / (motion + "." + variant + ".json")).string();
}

std::vector<std::string> stored_plan_paths(const std::string& store) {
  std::vector<std::string> paths;
  const fs::path root = fs::path(store) / "plans";
  if (!fs::is_directory(root)) return paths;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::optional<report::PlanRecord> find_plan(const std::string& store, const std::string& motion,
                                            const std::string& variant) {
  const std::string path = plan_path(store, motion, variant);
  if (!fs::exists(path)) return std::nullopt;
  return report::load_plan_record(path);
}

FlightEntry read_flight_entry(const std::string& directory) {
  const fs::path file = fs::path(directory) / "flight.json";
  ensure(fs::is_regular_file(file), "flight '{}': no flight.json in it", directory);
  std::ifstream in(file);
  FlightEntry e;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    e.motion = j.at("motion").get<std::string>();
    e.controller = j.at("controller").get<std::string>();
    e.robot = j.at("robot").get<std::string>();
    e.plan_start_s = j.at("plan_start_s").get<double>();
    e.plan_path = (fs::path(directory) / j.at("plan").get<std::string>()).string();
    e.log_path = (fs::path(directory) / j.at("log").get<std::string>()).string();
  } catch (const nlohmann::json::exception& error) {
    fail("flight '{}': {}", file.string(), error.what());
  }
  e.directory = directory;
  return e;
}

std::vector<FlightEntry> find_flights(const std::string& store) {
  std::vector<FlightEntry> flights;
  const fs::path root = fs::path(store) / "flights";
  if (!fs::is_directory(root)) return flights;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (fs::exists(dir.path() / "flight.json"))
      flights.push_back(read_flight_entry(dir.path().string()));
  }
  std::sort(flights.begin(), flights.end(),
            [](const FlightEntry& a, const FlightEntry& b) { return a.directory < b.directory; });
  return flights;
}

std::vector<std::string> find_campaigns(const std::string& store) {
  std::vector<std::string> campaigns;
  const fs::path root = fs::path(store) / "campaigns";
  if (!fs::is_directory(root)) return campaigns;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (fs::is_regular_file(dir.path() / "campaign.csv")) campaigns.push_back(dir.path().string());
  }
  std::sort(campaigns.begin(), campaigns.end());
  return campaigns;
}

void write_flight_entry(const FlightEntry& e) {
  const nlohmann::json j = {{"motion", e.motion},
                            {"controller", e.controller},
                            {"robot", e.robot},
                            {"plan_start_s", e.plan_start_s},
                            {"plan", fs::path(e.plan_path).filename().string()},
                            {"log", fs::path(e.log_path).filename().string()}};
  const fs::path file = fs::path(e.directory) / "flight.json";
  std::ofstream out(file);
  ensure(out.good(), "flight: cannot write '{}'", file.string());
  out << j.dump(2) << '\n';
}

}  // namespace mato::cli
