#include "harness.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "gs/base/atomic_file.h"

namespace gs::bench {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void record(std::vector<Result>& results, Result r) {
  std::fprintf(stderr, "bench: %zu measured, last: %s (%.0f per second)\n", results.size() + 1, r.name.c_str(),
               r.per_second);
  results.push_back(std::move(r));
}

void report(const std::string& suite, const std::vector<Result>& results, const std::string& path) {
  std::printf("%-44s %14s %14s %10s\n", suite.c_str(), "ours /s", "seed /s", "ratio");
  std::ostringstream j;
  j << "{\n  \"suite\": " << json_string(suite) << ",\n  \"machine\": {\"cpu\": " << json_string(cpu_model())
    << ", \"hardware_threads\": " << std::thread::hardware_concurrency() << ", \"compiler\": "
    << json_string(__VERSION__) << "},\n  \"results\": [\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    const double ratio = r.seed_per_second > 0 ? r.per_second / r.seed_per_second : 0;
    std::printf("%-44s %14.0f %14.0f %9.0fx\n", r.name.c_str(), r.per_second, r.seed_per_second, ratio);
    j << "    {\"name\": " << json_string(r.name) << ", \"unit\": " << json_string(r.unit)
      << ", \"per_second\": " << r.per_second << ", \"seed_per_second\": " << r.seed_per_second
      << ", \"seed_figure\": " << json_string(r.seed_figure) << ", \"ratio_to_seed\": " << ratio << "}"
      << (i + 1 < results.size() ? ",\n" : "\n");
  }
  j << "  ]\n}\n";
  write_file_atomic(path, j.str());
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace gs::bench
