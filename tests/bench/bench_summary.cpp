// mato_bench_summary: Google Benchmark JSON files -> one Markdown summary (median and p99 per
// benchmark, the machine, the date). `deploy/mato-dev bench` runs it after every bench_<lib>.
//
//   mato_bench_summary <out.md> <bench_a.json> [<bench_b.json> ...]
//
// Per benchmark, over its repetitions (run_type "iteration"): median and p99 (nearest rank) of
// the per-iteration real time. With fewer than 100 repetitions the p99 is the worst one. Where
// a benchmark also reports per-call percentiles as counters (p50_us / p99_us, cpu_p50_us /
// cpu_p99_us: what bench_control and bench_qp measure inside one run), their medians across
// repetitions are listed too, since those are the latencies a control loop sees.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

double nearest_rank(std::vector<double> values, double percent) {
  std::sort(values.begin(), values.end());
  const auto rank =
      static_cast<std::size_t>(std::ceil(percent / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// "1.23 ms" from a time in the benchmark's own unit.
std::string with_unit(double value, const std::string& unit) {
  char text[64];
  std::snprintf(text, sizeof text,
                value >= 100  ? "%.0f %s"
                : value >= 10 ? "%.1f %s"
                              : "%.3g %s",
                value, unit.c_str());
  return text;
}

struct Series {
  std::string unit;
  std::vector<double> real_time;
  std::map<std::string, std::vector<double>> percentile_counters;
};

const char* kPercentileCounters[] = {"p50_us", "p99_us", "cpu_p50_us", "cpu_p99_us"};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: mato_bench_summary <out.md> <bench.json>...\n";
    return 2;
  }
  std::ofstream out(argv[1]);
  if (!out) {
    std::cerr << "mato_bench_summary: cannot write " << argv[1] << "\n";
    return 1;
  }
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  out << "# mato benchmarks\n\n"
      << "Written " << date << " by `deploy/mato-dev bench`.\n";
  bool machine_written = false;
  int status = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string path = argv[i];
    json document;
    try {
      std::ifstream in(path);
      if (!in) throw std::runtime_error("cannot open");
      document = json::parse(in);
    } catch (const std::exception& e) {
      std::cerr << "mato_bench_summary: " << path << ": " << e.what() << "\n";
      status = 1;
      continue;
    }
    const json& context = document.value("context", json::object());
    if (!machine_written) {
      out << "\nMachine: " << context.value("host_name", "?") << ", "
          << context.value("num_cpus", 0) << " CPUs at " << context.value("mhz_per_cpu", 0)
          << " MHz, load average";
      for (const auto& load : context.value("load_avg", json::array()))
        out << " " << load.get<double>();
      out << " (at the start of the first benchmark); library build "
          << context.value("library_build_type", "?") << ".\n";
      machine_written = true;
    }
    std::map<std::string, Series> by_name;
    std::vector<std::string> order;
    for (const auto& b : document.value("benchmarks", json::array())) {
      if (b.value("run_type", "") != "iteration") continue;
      if (b.contains("error_occurred") && b.value("error_occurred", false)) continue;
      const std::string name = b.value("run_name", b.value("name", "?"));
      if (!by_name.count(name)) order.push_back(name);
      Series& s = by_name[name];
      s.unit = b.value("time_unit", "ns");
      s.real_time.push_back(b.value("real_time", 0.0));
      for (const char* counter : kPercentileCounters) {
        if (b.contains(counter)) s.percentile_counters[counter].push_back(b[counter].get<double>());
      }
    }
    std::string binary = path.substr(path.find_last_of('/') + 1);
    binary = binary.substr(0, binary.find(".json"));
    out << "\n## " << binary << "\n\n";
    if (order.empty()) {
      out << "No results (the binary failed or every benchmark was skipped).\n";
      status = 1;
      continue;
    }
    out << "| benchmark | repetitions | median | p99 | per call p50 / p99 (us) | CPU per call p50 / p99 (us) |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const std::string& name : order) {
      const Series& s = by_name[name];
      auto counter_pair = [&](const char* p50, const char* p99) -> std::string {
        if (!s.percentile_counters.count(p50) || !s.percentile_counters.count(p99)) return "";
        char text[64];
        std::snprintf(text, sizeof text, "%.1f / %.1f", median(s.percentile_counters.at(p50)),
                      median(s.percentile_counters.at(p99)));
        return text;
      };
      out << "| " << name << " | " << s.real_time.size() << " | "
          << with_unit(median(s.real_time), s.unit) << " | "
          << with_unit(nearest_rank(s.real_time, 99), s.unit) << " | "
          << counter_pair("p50_us", "p99_us") << " | " << counter_pair("cpu_p50_us", "cpu_p99_us")
          << " |\n";
    }
  }
  out << "\nmedian and p99: of the real time per iteration across repetitions (p99 by nearest rank; with "
         "fewer than 100 repetitions it is the slowest repetition).\n";
  return status;
}
