// gs-floor: the best any policy can do. The expected minimal episode length with
// full information and central planning, over the evaluation's start placements:
// exact over every placement where the world is small, exact per placement on a
// sample where joint moves allow, else proven lower and upper bounds (never called
// the optimum). Prints the result and writes it as JSON.
#include <cstdio>
#include <stdexcept>

#include "cli/cli.h"
#include "cli/json_file.h"
#include "cli/main_guard.h"
#include "gs/config/config.h"
#include "gs/plan/floor.h"

namespace {

using namespace gs;

constexpr const char* kUsage =
    "usage: gs-floor --config FILE [options]\n"
    "  The expected minimal episode length of the config's world (scenario, grid, scouts,\n"
    "  items) under full information and central planning: the floor no policy beats.\n"
    "  Exit status: 0 on success, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --config FILE     the world's config (required)\n"
    "  --method M        exact-enumeration (every placement, exact probabilities), exact-sampled\n"
    "                    (N evaluation placements, each solved exactly by A*) or bounds (the same\n"
    "                    placements, each between the relaxation and a constructed plan)\n"
    "                    (default the most exact one the world's size allows)\n"
    "  --placements N    sampled placements (default 2000)\n"
    "  --seed S          the placements' seed (default the config's seeds.eval: gs-eval's worlds)\n"
    "  --json FILE       also write the result as JSON (atomically)\n"
    "  --help, --version\n";

// {"mean": .., "ci95": .., "distribution": {"length": fraction, ...}}
json::Json lengths_json(const LengthCounts& lengths, bool sampled) {
  json::Json distribution = json::Json::object();
  const auto total = static_cast<double>(lengths.total());
  for (const auto& [length, times] : lengths.count)
    distribution[std::to_string(length)] = static_cast<double>(times) / total;
  return {{"mean", lengths.mean()}, {"ci95", sampled ? lengths.ci95() : 0.0}, {"distribution", std::move(distribution)}};
}

json::Json to_json(const Config& config, const FloorSpec& floor, const FloorResult& r) {
  const bool exact = r.method != FloorMethod::Bounds;
  const bool sampled = r.method != FloorMethod::ExactEnumeration;
  json::Json j;
  j["config"] = config.source;
  j["scenario"] = scenario_name(config.world.scenario);
  j["grid"] = config.world.grid;
  j["scouts"] = config.world.scouts;
  j["items"] = config.world.items;
  j["method"] = floor_method_name(r.method);
  if (sampled) j["seed"] = floor.seed;
  j["placements"] = r.placements;
  j["seconds"] = r.seconds;
  if (exact) {
    // The optimum's fields, unwrapped: mean, ci95, distribution.
    const json::Json optimum = lengths_json(r.optimum, sampled);
    for (const auto& item : optimum.items()) j[item.key()] = item.value();
  } else {
    j["mean"] = nullptr;
    j["ci95"] = nullptr;
    j["distribution"] = nullptr;
    j["note"] = "bounds only: the optimum lies between lower and upper; it is known only for the placements where they meet";
  }
  if (sampled) {
    j["lower"] = lengths_json(r.lower, true);
    j["upper"] = lengths_json(r.upper, true);
    j["meet"] = r.meet;
    j["unplanned"] = r.unplanned;
    j["lower_is"] = "the relaxation (no blocking among scouts): a proven lower bound";
    j["upper_is"] = "a prioritised collision-free joint plan run through World: a proven upper bound";
  }
  j["optimum_is"] = exact ? "exact" : "unknown: bounded";
  return j;
}

void print_lengths(const char* what, const LengthCounts& lengths, bool sampled) {
  std::printf("%s %.3f", what, lengths.mean());
  if (sampled) std::printf(" ± %.3f (95%% CI)", lengths.ci95());
  std::printf("; distribution:");
  for (const auto& [length, times] : lengths.count)
    std::printf(" %d: %.1f%%", length, 100.0 * static_cast<double>(times) / static_cast<double>(lengths.total()));
  std::printf("\n");
}

void print_result(const Config& config, const FloorResult& r) {
  const bool sampled = r.method != FloorMethod::ExactEnumeration;
  std::printf("%s %dx%d, %d scouts, %d items: %s over %llu placements in %.1f s\n",
              scenario_name(config.world.scenario), config.world.grid, config.world.grid, config.world.scouts,
              config.world.items, floor_method_name(r.method), static_cast<unsigned long long>(r.placements),
              r.seconds);
  if (r.method != FloorMethod::Bounds) print_lengths("minimal episode length:", r.optimum, sampled);
  if (!sampled) return;
  print_lengths("lower bound (relaxation):", r.lower, true);
  print_lengths("upper bound (constructed plan):", r.upper, true);
  std::printf("bounds meet on %llu of %llu placements; no plan for %llu\n", static_cast<unsigned long long>(r.meet),
              static_cast<unsigned long long>(r.placements), static_cast<unsigned long long>(r.unplanned));
  if (r.unplanned > 0)
    std::printf("(the upper bound's mean leaves out the %llu placements with no plan: it bounds only the others)\n",
                static_cast<unsigned long long>(r.unplanned));
  if (r.method == FloorMethod::Bounds) std::printf("(bounds only: the optimum lies between them)\n");
}

void show_progress(const FloorProgress& p) {
  static double shown = -1;
  if (p.done != p.total && p.seconds - shown < 1.0) return;
  shown = p.seconds;
  const double rate = p.seconds > 0 ? static_cast<double>(p.done) / p.seconds : 0;
  const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0;
  std::fprintf(stderr, "\rgs-floor: %llu/%llu, %.1f/s, ETA %.0fs   ", static_cast<unsigned long long>(p.done),
               static_cast<unsigned long long>(p.total), rate, eta);
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"config", "placements", "seed", "method", "json"}, {});
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  const Config config = load_config(args.required("config"));
  FloorSpec floor;
  floor.method = default_floor_method(config.world);
  if (const auto method = args.value("method"))
    if (!parse_floor_method(*method, floor.method))
      throw cli::UsageError("--method: '" + *method + "' is not one of exact-enumeration, exact-sampled, bounds");
  floor.placements = static_cast<uint64_t>(args.integer("placements", 2000, 1, 100000000));
  floor.seed = static_cast<uint64_t>(args.integer("seed", static_cast<long>(config.seeds.eval), 0, INT64_MAX));
  FloorResult result;
  try {
    result = compute_floor(config.world, floor, show_progress);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(config.source + ": " + e.what());
  }
  std::fprintf(stderr, "\n");
  print_result(config, result);
  if (const auto json = args.value("json")) {
    json::write_atomic(*json, to_json(config, floor, result));
    std::printf("wrote %s\n", json->c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return gs::cli::main_guard({"gs-floor", kUsage}, argc, argv, run);
}
