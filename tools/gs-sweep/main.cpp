// gs-sweep: the report's hyper-parameter study. Trains one model per grid point
// (α, B, λ, τ) with gs-train, each in a process of its own (LibTorch on Debian's
// OpenBLAS is not re-entrant, so training never shares a process), evaluates
// each in-process in norm mode, ranks them, and evaluates the best three under
// the CRC handling at the report's p values (Figures 6 and 10).
//
// Two backends train the grid: local (N gs-train children at once) and slurm (one
// Slurm array job, a task per grid point: `gs-sweep --slurm-task` in the task picks
// its point from SLURM_ARRAY_TASK_ID and runs the very command the local backend
// would, train_command()). Both feed the same collection and ranking.
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <thread>
#include <tuple>

#include "cli/cli.h"
#include "cli/main_guard.h"
#include "slurm.h"
#include "sweep.h"

namespace {

using namespace gs;
using namespace gs::sweep;

constexpr const char* kUsage =
    "usage: gs-sweep --config BASE.yaml --out DIR [options]\n"
    "  The report's hyper-parameter study: trains its grid for the base config's scenario\n"
    "  (FindingTreat: 240 configs of 100,000 episodes; Spread: 120 of 150,000) into DIR/<name>/,\n"
    "  ranks them by norm mean steps and evaluates the top 3 with CRC handling at p 0 .. 0.4.\n"
    "  A finished config is skipped, an interrupted one resumed, so rerunning continues.\n"
    "  Writes DIR/sweep.csv, DIR/sweep.json and DIR/top3.svg.\n"
    "  Exit status: 0 when every config ranked; 1 when one failed (named, with its log); 2 on bad input.\n"
    "options:\n"
    "  --config FILE        the base config (required)\n"
    "  --out DIR            where the configs train (required)\n"
    "  --quick              4 configs (lr 1e-4, 1e-3; tau 5e-3, 1e-2; the base's B) of 3,000 episodes,\n"
    "                       lambda = episodes / 5 (default: the report's whole grid)\n"
    "  --episodes N         training episodes per config (default the grid's)\n"
    "  --eval-episodes N    norm episodes each config is ranked on (default 1000)\n"
    "  --jobs N             gs-train processes at once (default: the cores; slurm: the array's %N limit)\n"
    "  --backend B          local (processes here) or slurm: the configs to train as one Slurm array job\n"
    "                       (a task per config, 1 CPU each, DIR on a file system the nodes share),\n"
    "                       waited for, then evaluated and ranked here as local does (default local)\n"
    "  --partition P        slurm: the partition (default Slurm's)\n"
    "  --sbatch-args ARGS   slurm: more sbatch options, e.g. '--time=2:00:00 --mem=2G' (default none)\n"
    "  --slurm-task POINTS  what each array task runs; not for use by hand\n"
    "  --help, --version\n"
    "  Slurm's own output: DIR/slurm/<job>_<task>.out.\n";

struct Options {
  Config base;
  std::string out, backend;
  SlurmOptions slurm;
  bool quick = false;
  int jobs = 1, eval_episodes = 1000;
  long episodes = 0;
};

Options parse_options(const cli::Args& args) {
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  Options o;
  o.backend = args.value_or("backend", "local");
  if (o.backend != "local" && o.backend != "slurm")
    throw cli::UsageError("--backend " + o.backend + ": expected local or slurm");
  if (o.backend != "slurm" && (args.value("partition") || args.value("sbatch-args")))
    throw cli::UsageError("--partition and --sbatch-args go with --backend slurm");
  o.slurm.partition = args.value_or("partition", "");
  try {
    o.slurm.extra = slurm::split_words(args.value_or("sbatch-args", ""));
  } catch (const slurm::SlurmError& e) {
    throw cli::UsageError(e.what());
  }
  o.base = load_config(args.required("config"));
  o.out = args.required("out");
  o.quick = args.flag("quick");
  o.jobs = static_cast<int>(args.integer("jobs", std::max(1u, std::thread::hardware_concurrency()), 1, 256));
  if (args.value("jobs")) o.slurm.max_running = o.jobs;
  o.eval_episodes = static_cast<int>(args.integer("eval-episodes", 1000, 1, 100000000));
  o.episodes = args.integer("episodes", o.quick ? 3000 : report_grid(o.base.world.scenario).episodes, 1, 1000000000L);
  return o;
}

// The runs not trained before; those that were are finished (evaluated) at once.
std::vector<size_t> pending_runs(Sweep& sweep) {
  std::vector<size_t> pending;
  for (size_t i = 0; i < sweep.runs.size(); ++i)
    if (!trained_before(sweep.runs[i])) pending.push_back(i);
  sweep.to_train = pending.size();
  return pending;
}

void finish_trained_before(Sweep& sweep) {
  for (Run& r : sweep.runs)
    if (trained_before(r)) {
      r.train_seconds = recorded_train_seconds(r.dir);
      sweep.finish(r, "(trained before)");
    }
}

// The top 3 by norm mean steps (on a tie, fewer capped), each evaluated with CRC
// handling at the report's p values: training is over, so the cores are free.
std::vector<Run*> rank_top(std::vector<Run>& runs, int jobs) {
  std::vector<Run*> ranked;
  for (Run& r : runs)
    if (!r.failed) ranked.push_back(&r);
  std::sort(ranked.begin(), ranked.end(), [](const Run* a, const Run* b) {
    return std::tie(a->norm.mean_steps, a->norm.capped) < std::tie(b->norm.mean_steps, b->norm.capped);
  });
  ranked.resize(std::min<size_t>(ranked.size(), 3));
  for (Run* r : ranked) r->crc = evaluate_run(*r, EvalMode::Crc, kPs, kTopEpisodes, jobs);
  return ranked;
}

int report(const Sweep& sweep, const Options& o, const std::vector<Run*>& ranked) {
  write_csv(o.out + "/sweep.csv", sweep.runs);
  write_json(o.out + "/sweep.json", o.base, o.eval_episodes, sweep.runs, ranked);
  if (!ranked.empty()) {
    write_top_plot(o.out + "/top3.svg", ranked);
    print_top(ranked);
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - sweep.start).count();
  std::printf("gs-sweep: %zu configs in %s; wrote %s/sweep.csv, sweep.json%s\n", sweep.runs.size(),
              duration(elapsed).c_str(), o.out.c_str(), ranked.empty() ? "" : ", top3.svg");
  if (sweep.any_failed) std::printf("gs-sweep: some configs failed (status \"failed\" in sweep.csv)\n");
  return sweep.any_failed ? 1 : 0;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1,
                       {"config", "out", "jobs", "episodes", "eval-episodes", "backend", "partition", "sbatch-args",
                        "slurm-task"},
                       {"quick"});
  if (const auto points = args.value("slurm-task")) return slurm_task(*points);
  const Options o = parse_options(args);
  Grid grid = o.quick ? quick_grid(o.base, o.episodes) : report_grid(o.base.world.scenario);
  grid.episodes = o.episodes;
  std::vector<Run> runs = make_runs(o.base, grid, o.out);
  const std::string gs_train = sibling_gs_train();
  if (::mkdir(o.out.c_str(), 0755) != 0 && errno != EEXIST)
    throw cli::UsageError("--out " + o.out + ": cannot create folder (" + std::strerror(errno) + ")");
  stop_on_signals();

  Sweep sweep{runs, o.out, o.eval_episodes};
  const std::vector<size_t> pending = pending_runs(sweep);
  const std::string how = o.backend == "slurm" ? "on Slurm (one array job)" : std::to_string(o.jobs) + " at a time";
  std::printf("gs-sweep: %zu configs of %ld episodes, %zu to train, %s -> %s\n", runs.size(), grid.episodes,
              sweep.to_train, how.c_str(), o.out.c_str());
  finish_trained_before(sweep);
  const bool complete = o.backend == "slurm" ? train_slurm(sweep, pending, o.slurm)
                                              : train_local(sweep, pending, gs_train, o.jobs);
  if (!complete) {
    std::printf("gs-sweep: interrupted; %zu of %zu configs done, the rest checkpointed. Rerun the same command to "
                "resume.\n", sweep.finished, runs.size());
    return 130;
  }
  const std::vector<Run*> ranked = rank_top(runs, o.jobs);
  return report(sweep, o, ranked);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return gs::cli::main_guard({"gs-sweep", kUsage}, argc, argv, run);
}
