#pragma once
// The benchmarks' common part: time a loop until it has run long enough, and
// write the results as JSON (atomically) with the machine they ran on and the
// seed's figure beside each, so every number reads as a ratio.
#include <chrono>
#include <string>
#include <vector>

namespace gs::bench {

struct Result {
  std::string name;
  std::string unit;        // what one iteration is, e.g. "step"
  double per_second = 0;   // iterations per second
  double seed_per_second;  // the seed's figure (seed-facts.md), 0 when it has none
  std::string seed_figure; // what the seed's figure measures
};

// Runs body(n) with growing n until one call takes at least min_seconds; returns
// iterations per second of the best of `repeats` calls at that n.
template <class Body>
double rate(Body body, double min_seconds = 0.3, int repeats = 3) {
  using clock = std::chrono::steady_clock;
  long n = 1;
  for (;;) {
    const auto t0 = clock::now();
    body(n);
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    if (s >= min_seconds) break;
    n *= s < min_seconds / 10 ? 10 : 2;
  }
  double best = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = clock::now();
    body(n);
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    best = std::max(best, static_cast<double>(n) / s);
  }
  return best;
}

// Prints a table and writes {"machine": ..., "results": [...]} to path.
void report(const std::string& suite, const std::vector<Result>& results, const std::string& path);

// Appends a measurement and says so on stderr, so a long suite shows its progress.
void record(std::vector<Result>& results, Result r);

}  // namespace gs::bench
