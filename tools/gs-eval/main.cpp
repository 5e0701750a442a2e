// gs-eval: the report's evaluation (§7) in one process. Prints the table in the
// shape of Figures 8 and 12 (mean steps per episode ± 95% CI, a row per p, a
// column per mode), and writes it as JSON and as a plot.
#include <cstdio>
#include <map>
#include <sstream>

#include "cli/cli.h"
#include "cli/json_file.h"
#include "cli/main_guard.h"
#include "gs/config/config.h"
#include "gs/sim/evaluation.h"
#include "gs/world/world.h"
#include "plot/svg_plot.h"

namespace {

using namespace gs;

constexpr const char* kUsage =
    "usage: gs-eval --config FILE --mode M[,M...] [options]\n"
    "  The report's evaluation (section 7) in one process: mean steps per episode (95% CI)\n"
    "  for each mode and p, printed as Figures 8 and 12 show it.\n"
    "  Exit status: 0 on success, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --config FILE      the config; it names the model (model:, default its own folder) (required)\n"
    "  --mode M[,M...]    norm (p = 0, no handling), noised (noise, no handling), crc and checksum\n"
    "                     (the paper's handling with that check), random (uniform random actions),\n"
    "                     belief (the coded link and the belief-tracking scouts), coded (the same\n"
    "                     frames decoded one at a time), all (the first four) (required)\n"
    "  --p P,P,...        flip probabilities (default 0,0.001,0.01,0.1,0.2,0.3,0.4)\n"
    "  --channel MODEL    bsc, gilbert_elliott, fading or erasure (default the config's channel.model,\n"
    "                     with its burst, depth and period); p is the mean flip rate (erasure: erasure rate)\n"
    "  --episodes N       episodes per mode and p (default 100)\n"
    "  --max-steps N      the step cap (default 5000)\n"
    "  --seed N           the evaluation worlds' seed (default the config's seeds.eval)\n"
    "  --threads N        runs evaluated in parallel (default 2)\n"
    "  --no-escape        the report's pure greedy policy (default: escape repeated states)\n"
    "  --json FILE        also write the table as JSON (atomically)\n"
    "  --plot FILE        also write it as an SVG plot\n"
    "  --help, --version\n";

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');) parts.push_back(part);
  return parts;
}

std::string p_text(double p) {
  std::ostringstream s;
  s << p;
  return s.str();
}

void print_table(const Config& config, const EvalSpec& spec, const std::vector<EvalRow>& rows) {
  std::printf("\n%s %dx%d, %d scouts, %d items: mean steps per episode (95%% CI), %d episodes per p, cap %d\n",
              scenario_name(config.world.scenario), config.world.grid, config.world.grid, config.world.scouts,
              config.world.items, spec.episodes, spec.max_steps);
  std::printf("%-7s", "p");
  for (EvalMode m : spec.modes) std::printf(" %20s", mode_name(m));
  std::printf("\n");
  std::map<std::pair<int, double>, const EvalRow*> by_key;
  for (const EvalRow& r : rows) by_key[{static_cast<int>(r.mode), r.p}] = &r;
  for (double p : spec.ps) {
    std::printf("%-7s", p_text(p).c_str());
    for (EvalMode m : spec.modes) {
      const EvalRow* r = by_key[{static_cast<int>(m), m == EvalMode::Norm ? 0.0 : p}];
      char cell[64];
      std::snprintf(cell, sizeof cell, "%.2f ± %.2f%s", r->mean_steps, r->ci95, r->capped ? "*" : "");
      std::printf(" %20s", cell);
    }
    std::printf("\n");
  }
  bool any_capped = false;
  for (const EvalRow& r : rows) any_capped = any_capped || r.capped;
  if (any_capped) std::printf("* some episodes hit the %d-step cap (see \"capped\" in the JSON)\n", spec.max_steps);
}

json::Json to_json(const Config& config, const EvalSpec& spec, const std::vector<EvalRow>& rows) {
  json::Json out;
  out["config"] = config.source;
  out["model"] = config.model_dir;
  out["channel"] = {{"model", spec.channel.model},
                    {"burst", spec.channel.burst},
                    {"depth", spec.channel.depth},
                    {"period", spec.channel.period}};
  out["seed"] = spec.seed;
  out["noise_seed"] = spec.noise_seed;
  out["max_steps"] = spec.max_steps;
  out["escape_loops"] = spec.escape_loops;
  out["rows"] = json::Json::array();
  for (const EvalRow& r : rows) {
    json::Json row;
    row["scenario"] = scenario_name(config.world.scenario);
    row["mode"] = mode_name(r.mode);
    row["p"] = r.p;
    row["episodes"] = r.episodes;
    row["mean_steps"] = r.mean_steps;
    row["ci95"] = r.ci95;
    row["capped"] = r.capped;
    row["check_failure_rate"] = r.check_failure_rate;
    row["bit_error_rate"] = r.bit_error_rate;
    row["mean_copies"] = r.mean_copies;
    row["channel_bits_per_step"] = r.bits_per_step;
    row["max_channel_bits_per_step"] = r.max_bits_per_step;
    row["holds_per_episode"] = r.holds_per_episode;
    row["losses_per_episode"] = r.losses_per_episode;
    row["steps"] = r.steps;
    row["seconds"] = r.seconds;
    row["steps_per_second"] = r.seconds > 0 ? static_cast<double>(r.steps) / r.seconds : 0.0;
    row["episode_steps"] = r.episode_steps;
    row["episode_returns"] = r.episode_returns;
    json::Json digests = json::Json::array();
    for (uint64_t d : r.episode_digests) digests.push_back(digest_hex(d));
    row["episode_digests"] = std::move(digests);
    out["rows"].push_back(std::move(row));
  }
  return out;
}

void write_plot(const std::string& path, const Config& config, const EvalSpec& spec, const std::vector<EvalRow>& rows) {
  plot::Figure fig;
  fig.title = std::string(scenario_name(config.world.scenario)) + ": mean steps per episode against p";
  fig.x_label = "bit-flip probability p";
  fig.y_label = "mean steps per episode (log)";
  fig.log_y = true;
  for (double p : spec.ps) fig.x_categories.push_back(p_text(p));
  for (EvalMode m : spec.modes) {
    plot::Series s{mode_name(m), {}, {}, {}};
    for (size_t i = 0; i < spec.ps.size(); ++i)
      for (const EvalRow& r : rows)
        if (r.mode == m && (m == EvalMode::Norm || r.p == spec.ps[i])) {
          s.x.push_back(static_cast<double>(i));
          s.y.push_back(r.mean_steps);
          s.error.push_back(r.ci95);
        }
    fig.series.push_back(s);
  }
  plot::write_svg(path, fig);
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1,
                       {"config", "mode", "p", "channel", "episodes", "max-steps", "seed", "threads", "json", "plot"},
                       {"no-escape"});
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  const Config config = load_config(args.required("config"));
  EvalSpec spec;
  for (const std::string& name : split(args.required("mode"))) {
    if (name == "all") {
      for (EvalMode m : {EvalMode::Norm, EvalMode::Noised, EvalMode::Crc, EvalMode::Checksum}) spec.modes.push_back(m);
      continue;
    }
    EvalMode m{};
    if (!parse_mode(name, m))
      throw cli::UsageError("--mode: '" + name + "' is not a mode (" + mode_names() + ", all)");
    spec.modes.push_back(m);
  }
  for (const std::string& p : split(args.value_or("p", "0,0.001,0.01,0.1,0.2,0.3,0.4")))
    spec.ps.push_back(cli::parse_real(p, "--p", 0.0, 0.5));
  spec.episodes = static_cast<int>(args.integer("episodes", 100, 1, 100000000));
  spec.max_steps = static_cast<int>(args.integer("max-steps", 5000, 1, 100000000));
  spec.seed = static_cast<uint64_t>(args.integer("seed", static_cast<long>(config.seeds.eval), 0, INT64_MAX));
  spec.noise_seed = config.seeds.noise;
  spec.threads = static_cast<int>(args.integer("threads", 2, 1, 256));
  spec.escape_loops = !args.flag("no-escape");
  spec.channel = config.channel;
  spec.channel.model = args.value_or("channel", config.channel.model);
  try {
    make_channel(spec.channel);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--channel: ") + e.what());
  }

  std::vector<std::shared_ptr<const QNetwork>> nets;
  bool need_model = false;
  for (EvalMode m : spec.modes) need_model = need_model || mode_needs_model(m);
  if (need_model) nets = load_model(config.model_dir, config.world.scouts);

  const std::vector<EvalRow> rows = evaluate(config.world, config.link, nets, spec, [](const EvalProgress& p) {
    const double rate = p.seconds > 0 ? static_cast<double>(p.steps) / p.seconds : 0;
    const double eta = p.episodes_done > 0 ? p.seconds * static_cast<double>(p.episodes_total - p.episodes_done) /
                                                 static_cast<double>(p.episodes_done)
                                           : 0;
    std::fprintf(stderr, "\rgs-eval: %ld/%ld episodes, %.0f steps/s, ETA %.0fs   ", p.episodes_done, p.episodes_total,
                 rate, eta);
  });
  std::fprintf(stderr, "\n");
  print_table(config, spec, rows);
  if (const auto json = args.value("json")) {
    json::write_atomic(*json, to_json(config, spec, rows));
    std::printf("wrote %s\n", json->c_str());
  }
  if (const auto svg = args.value("plot")) {
    write_plot(*svg, config, spec, rows);
    std::printf("wrote %s\n", svg->c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return gs::cli::main_guard({"gs-eval", kUsage}, argc, argv, run);
}
