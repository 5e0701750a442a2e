// gs-env-server: the env server node (node/env_server_node.h) on DDS, with its
// journal, and the results file at the end.
#include <thread>

#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "env_server_node.h"
#include "journal.h"
#include "process.h"
#include "run_results.h"

namespace {

using namespace gs;

const std::string kUsage = std::string(
    "usage: gs-env-server --config FILE [options]\n"
    "  Runs the episodes: publishes each step's world state, waits for every scout's\n"
    "  action, steps the world; journals each finished episode and writes the results.\n"
    "  Topics: writes gs/world/state, gs/episode/control, gs/run/control; reads gs/scout/action,\n"
    "  gs/episode/control.\n"
    "  Exit status: 0 when every episode ran, 1 on a failure, 2 on bad input.\n"
    "options:\n"
    "  --episodes N         episodes to run (default 100)\n"
    "  --max-steps N        the step cap (default 5000)\n"
    "  --step-timeout-ms MS a scout's action this late counts as missing (default 2000; 10000 with --train,\n"
    "                       where a step taken without an action would part the run from gs-train's)\n"
    "  --on-missing P       stay (a missing action becomes STAY) or abort (the episode ends, marked) (default stay)\n"
    "  --results FILE       write the results as JSON (atomically) at the end\n"
    "  --journal FILE       append each finished episode; a run restarted on it goes on after the last one\n"
    "  --view-every N       every N-th episode's states also go to gs/view/world, for gs-view (default 0: none)\n"
    "  --out DIR            training (--train): write DIR's config.yaml, run.json and curve at the end\n"
    "                       (the scouts write their networks there)\n") +
                           node::kCommonUsage;

node::EnvServerSettings settings(const cli::Args& args, const node::Options& o) {
  node::EnvServerSettings s;
  s.world = o.config.world;
  s.config_source = o.config.source;
  s.mode = o.mode;
  s.p = o.p;
  s.seed = o.seed;
  if (o.train) s.train = o.config.train;
  s.episodes = args.integer("episodes", o.train ? o.config.train.episodes : 100, 1, 100000000);
  s.max_steps = static_cast<int>(args.integer("max-steps", o.train ? o.config.train.max_steps : 5000, 1, 100000000));
  s.step_timeout = std::chrono::milliseconds(args.integer("step-timeout-ms", o.train ? 10000 : 2000, 1, 600000));
  const std::string on_missing = args.value_or("on-missing", "stay");
  if (on_missing != "stay" && on_missing != "abort")
    throw cli::UsageError("--on-missing: '" + on_missing + "' is not stay or abort");
  s.abort_on_missing = on_missing == "abort";
  s.view_every = args.integer("view-every", 0, 0, 100000000);
  s.stats_every = std::chrono::milliseconds(500);
  return s;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1,
                       node::option_names({"episodes", "max-steps", "step-timeout-ms", "results", "journal", "on-missing", "out",
                                           "view-every"}),
                       node::flag_names());
  if (args.flag("train") && !args.value("out")) throw cli::UsageError("--train needs --out DIR");
  const node::Options o = node::parse_options(args);
  const node::EnvServerSettings s = settings(args, o);
  auto dds = node::open_dds("gs-env-server", o);
  MemoryEpisodeStore memory;
  std::unique_ptr<JournalStore> journal;
  if (const auto path = args.value("journal")) journal = std::make_unique<JournalStore>(*path);
  node::EnvServerNode env(s, journal ? static_cast<EpisodeStore&>(*journal) : memory);
  node::log("seed %llu, %ld episodes", static_cast<unsigned long long>(s.seed), s.episodes);
  const std::optional<int> code = node::run_on_dds(env, *dds, o.tap);
  const double seconds = env.seconds_running();
  if (const auto path = args.value("results")) write_file_atomic(*path, node::results_json(s, dds->vendor(), env, seconds));
  if (o.train && env.complete()) node::write_training_files(*args.value("out"), o.config, s, env, seconds, dds->vendor());
  double mean = 0, ci = 0;
  node::mean_steps(env.runs(), mean, ci);
  node::log("done: %zu episodes, mean steps %.3f ± %.3f, %.0f steps/s", env.runs().size(), mean, ci,
            seconds > 0 ? static_cast<double>(env.steps_this_run()) / seconds : 0.0);
  // Give reliable writers a moment to deliver SHUTDOWN before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  if (code && *code != 0) return *code;
  return env.complete() ? 0 : 130;
}

}  // namespace

int main(int argc, char** argv) { return gs::cli::main_guard({"gs-env-server", kUsage.c_str()}, argc, argv, run); }
