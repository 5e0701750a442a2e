#include "harness.h"

#include <cstdio>
#include <fstream>
#include <thread>

#include "cli/json_file.h"

namespace gs::bench {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

void record(std::vector<Result>& results, Result r) {
  std::fprintf(stderr, "bench: %zu measured, last: %s (%.0f per second)\n", results.size() + 1, r.name.c_str(),
               r.per_second);
  results.push_back(std::move(r));
}

void report(const std::string& suite, const std::vector<Result>& results, const std::string& path) {
  std::printf("%-44s %14s %14s %10s\n", suite.c_str(), "ours /s", "seed /s", "ratio");
  json::Json j;
  j["suite"] = suite;
  j["machine"] = {{"cpu", cpu_model()}, {"hardware_threads", std::thread::hardware_concurrency()}, {"compiler", __VERSION__}};
  j["results"] = json::Json::array();
  for (const Result& r : results) {
    const double ratio = r.seed_per_second > 0 ? r.per_second / r.seed_per_second : 0;
    std::printf("%-44s %14.0f %14.0f %9.0fx\n", r.name.c_str(), r.per_second, r.seed_per_second, ratio);
    j["results"].push_back({{"name", r.name},
                            {"unit", r.unit},
                            {"per_second", r.per_second},
                            {"seed_per_second", r.seed_per_second},
                            {"seed_figure", r.seed_figure},
                            {"ratio_to_seed", ratio}});
  }
  json::write_atomic(path, j);
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace gs::bench
