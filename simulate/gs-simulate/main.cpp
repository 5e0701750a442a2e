// gs-simulate: every node of a run in one process on a simulated clock and network,
// many seeded schedules with faults, the invariants checked after every event.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "batch.h"
#include "cli/cli.h"
#include "cli/main_guard.h"

namespace {

using namespace gs;
using namespace gs::simulate;

const char* const kUsage =
    "usage: gs-simulate --config FILE [options]\n"
    "  Runs the env server, guide, proxy and scouts (the processes' own node classes) in\n"
    "  one process on a simulated clock and network: per topic what its QoS guarantees\n"
    "  and no more (reliable keeps each writer's order but delays; best effort drops;\n"
    "  transient local replays to a restarted reader), with one fault per schedule.\n"
    "  After every event: no episode lost or written twice, episodes before any fault\n"
    "  equal gs-eval's, a step within 20 simulated seconds, the missing-action policy.\n"
    "  A failure prints the command that replays it with --trace.\n"
    "  Exit status: 0 every schedule held, 1 one failed, 2 bad input.\n"
    "options:\n"
    "  --modes LIST      modes to cycle through (default crc,belief,coded,random)\n"
    "  --faults LIST     none, spikes, duplicates, crash, pause (default all); journal-loss, a\n"
    "                    fault no run survives, shows the checks catch a lost episode\n"
    "  --ps LIST         channel flip probabilities (default 0,0.1,0.3)\n"
    "  --schedules N     schedules to run (default 1000)\n"
    "  --first-seed S    the first schedule's seed; schedule i has seed S+i (default 1)\n"
    "  --episodes N      episodes per schedule (default 3)\n"
    "  --max-steps N     the step cap (default 40)\n"
    "  --on-missing P    stay or abort (default stay)\n"
    "  --repeat N        run the first N schedules again and check their traces are the same\n"
    "  --mode M --fault F --p P --seed S --trace   replay one schedule, printing every event\n"
    "  --help, --version\n";

template <class T, class Parse>
std::vector<T> list(const std::string& text, const char* option, const std::string& expected, Parse parse) {
  std::vector<T> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    T v{};
    if (!parse(item, v))
      throw cli::UsageError(std::string("--") + option + ": '" + item + "' is not " + expected);
    out.push_back(v);
  }
  if (out.empty()) throw cli::UsageError(std::string("--") + option + ": empty");
  return out;
}

bool parse_p(const std::string& text, double& p) {
  char* end = nullptr;
  p = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && p >= 0 && p <= 0.5;
}

BatchSpec batch_spec(const cli::Args& args) {
  BatchSpec b;
  b.config_path = args.required("config");
  b.modes = list<EvalMode>(args.value_or("modes", "crc,belief,coded,random"), "modes", "a mode (" + mode_names() + ")",
                           parse_mode);
  b.faults = list<Fault>(args.value_or("faults", "none,spikes,duplicates,crash,pause"), "faults",
                         "a fault (none, spikes, duplicates, crash, pause, journal-loss)", parse_fault);
  b.ps = list<double>(args.value_or("ps", "0,0.1,0.3"), "ps", "a probability in [0, 0.5]", parse_p);
  b.schedules = args.integer("schedules", 1000, 1, 100000000);
  b.first_seed = static_cast<uint64_t>(args.integer("first-seed", 1, 0, INT64_MAX));
  b.episodes = args.integer("episodes", 3, 1, 100000);
  b.max_steps = static_cast<int>(args.integer("max-steps", 40, 1, 100000));
  const std::string missing = args.value_or("on-missing", "stay");
  if (missing != "stay" && missing != "abort") throw cli::UsageError("--on-missing: '" + missing + "' is not stay or abort");
  b.abort_on_missing = missing == "abort";
  return b;
}

void print_failure(const BatchSpec& b, const ScheduleResult& r) {
  std::printf("FAILED %s/%s p %g seed %llu: %s%s%s\n  replay: %s\n", mode_name(r.mode), fault_name(r.fault), r.p,
              static_cast<unsigned long long>(r.seed), r.outcome.failure.c_str(), r.outcome.fault.empty() ? "" : "; fault: ",
              r.outcome.fault.c_str(), replay_command(b, r).c_str());
}

int replay(const cli::Args& args, const BatchSpec& b) {
  EvalMode mode{};
  Fault fault{};
  double p = 0;
  if (!parse_mode(args.value_or("mode", "crc"), mode)) throw cli::UsageError("--mode: not a mode (" + mode_names() + ")");
  if (!parse_fault(args.value_or("fault", "none"), fault)) throw cli::UsageError("--fault: not a fault kind");
  if (!parse_p(args.value_or("p", "0"), p)) throw cli::UsageError("--p: not a probability in [0, 0.5]");
  const auto seed = static_cast<uint64_t>(args.integer("seed", 1, 0, INT64_MAX));
  const ScheduleResult r = run_one(b, mode, fault, p, seed, args.flag("trace") ? stdout : nullptr);
  if (!r.outcome.ok) print_failure(b, r);
  std::printf("%s/%s p %g seed %llu: %ld events, %.3f simulated s, %zu episodes, trace %016llx: %s\n", mode_name(mode),
              fault_name(fault), p, static_cast<unsigned long long>(seed), r.outcome.events,
              seconds_of(r.outcome.end), r.outcome.episodes.size(),
              static_cast<unsigned long long>(r.outcome.trace_digest), r.outcome.ok ? "ok" : "FAILED");
  return r.outcome.ok ? 0 : 1;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1,
                       {"config", "modes", "faults", "ps", "schedules", "first-seed", "episodes", "max-steps",
                        "on-missing", "repeat", "mode", "fault", "p", "seed"},
                       {"trace"});
  const BatchSpec b = batch_spec(args);
  if (args.value("seed")) return replay(args, b);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const BatchSummary s = run_batch(b, [&](long done, long total) {
    const double t = elapsed();
    const auto d = static_cast<double>(done);
    std::printf("%ld/%ld schedules, %.0f schedules/s, ETA %.0f s\n", done, total, d / t,
                t / d * static_cast<double>(total - done));
    std::fflush(stdout);
  });
  for (const auto& f : s.failures) print_failure(b, f);
  std::printf("%ld schedules (%zu kinds), %ld events in %.1f s; %ld failed; digest %016llx\n", s.schedules,
              s.per_kind.size(), s.events, elapsed(), s.failed,
              static_cast<unsigned long long>(fold_digests(s.digests, s.digests.size())));
  if (const long repeat = args.integer("repeat", 0, 0, b.schedules); repeat > 0) {
    BatchSpec again = b;
    again.schedules = repeat;
    const auto n = static_cast<size_t>(repeat);
    const uint64_t first = fold_digests(s.digests, n), second = fold_digests(run_batch(again, nullptr).digests, n);
    if (first != second) {
      std::printf("FAILED: the same %ld seeds gave other traces (%016llx, then %016llx)\n", repeat,
                  static_cast<unsigned long long>(first), static_cast<unsigned long long>(second));
      return 1;
    }
    std::printf("the first %ld schedules again: the same traces\n", repeat);
  }
  return s.failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-simulate", kUsage}, argc, argv, run); }
