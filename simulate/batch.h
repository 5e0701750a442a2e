#pragma once
// Many schedules: every combination of the modes, faults and ps asked for, cycled
// over consecutive seeds. Schedule i's mode, fault and p follow from i, so
// `gs-simulate --mode M --fault F --p P --seed S` replays any one of them.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "simulation.h"

namespace gs::simulate {

struct BatchSpec {
  std::string config_path;
  std::vector<EvalMode> modes;
  std::vector<Fault> faults;
  std::vector<double> ps;
  long schedules = 1;
  uint64_t first_seed = 1;
  long episodes = 3;
  int max_steps = 40;
  bool abort_on_missing = false;
};

struct ScheduleResult {
  EvalMode mode{};
  Fault fault{};
  double p = 0;
  uint64_t seed = 0;
  Outcome outcome;
};

struct BatchSummary {
  long schedules = 0, failed = 0, events = 0;
  std::vector<ScheduleResult> failures;                   // the first few, in full
  std::vector<std::pair<std::string, long>> per_kind;      // "crc/crash": schedules run
  std::vector<uint64_t> digests;                           // each schedule's trace digest, in order
};
// The digests of the first n schedules folded into one (the batch's whole digest: n = all).
uint64_t fold_digests(const std::vector<uint64_t>& digests, size_t n);

// on_progress(done, total) every few hundred schedules.
BatchSummary run_batch(const BatchSpec& spec, const std::function<void(long, long)>& on_progress);

// One schedule with its trace (gs-simulate --seed N --trace).
ScheduleResult run_one(const BatchSpec& spec, EvalMode mode, Fault fault, double p, uint64_t seed, std::FILE* trace);

// The command line that replays a schedule step by step.
std::string replay_command(const BatchSpec& spec, const ScheduleResult& r);

}  // namespace gs::simulate
