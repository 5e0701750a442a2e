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
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "cli/cli.h"
#include "cli/json_file.h"
#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "gs/config/config.h"
#include "gs/sim/evaluation.h"
#include "plot/svg_plot.h"
#include "slurm.h"

extern char** environ;

namespace {

using namespace gs;
using Clock = std::chrono::steady_clock;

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

const std::vector<double> kPs = {0, 0.001, 0.01, 0.1, 0.2, 0.3, 0.4};
constexpr int kTopEpisodes = 100;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }

// The values each hyper-parameter takes; the grid is their product.
struct Grid {
  std::vector<double> lr;
  std::vector<int> batch;
  std::vector<double> decay;
  std::vector<double> tau;
  long episodes;
};

Grid report_grid(Scenario scenario) {
  const std::vector<double> taus = {5e-4, 1e-3, 5e-3, 1e-2, 5e-2};
  if (scenario == Scenario::Spread) return {{1e-4, 1e-3}, {64, 128, 256}, {14000, 16000, 18000, 20000}, taus, 150000};
  return {{1e-4, 1e-3}, {32, 64, 128, 256}, {8000, 10000, 12000, 14000, 16000, 20000}, taus, 100000};
}

// A smoke test of the whole pipeline: λ shrinks with the episodes so that ε still decays.
Grid quick_grid(const Config& base, long episodes) {
  return {{1e-4, 1e-3}, {base.train.dqn.batch}, {static_cast<double>(episodes) / 5}, {5e-3, 1e-2}, episodes};
}

struct Run {  // one grid point
  std::string name, dir;
  Config config;
  bool done = false, failed = false;
  double train_seconds = 0;
  EvalRow norm;
  std::vector<EvalRow> crc;  // the top 3 only
};

std::string num(double v) {  // 0.0001, 16000: as the report writes them; JSON has no NaN
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::vector<Run> make_runs(const Config& base, const Grid& grid, const std::string& out) {
  const std::string prefix = base.world.scenario == Scenario::Spread ? "Spread" : "FindingTreat";
  std::vector<Run> runs;
  for (double lr : grid.lr)
    for (int batch : grid.batch)
      for (double decay : grid.decay)
        for (double tau : grid.tau) {
          Run run;
          run.name = prefix + "_" + num(lr) + "_" + std::to_string(batch) + "_" + num(decay) + "_" + num(tau);
          run.dir = out + "/" + run.name;
          run.config = base;
          TrainSpec& train = run.config.train;
          train.dqn.lr = lr;
          train.dqn.batch = batch;
          train.epsilon_decay = decay;
          train.dqn.tau = tau;
          train.episodes = grid.episodes;
          parse_config(to_yaml(run.config), run.name);  // a bad point (replay < B) stops here, before any training
          runs.push_back(std::move(run));
        }
  return runs;
}

void make_folder(const std::string& dir) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error(dir + ": cannot create folder (" + std::strerror(errno) + ")");
}

bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// This executable, from /proc/self/exe.
std::string self_path() {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error(std::string("cannot read /proc/self/exe: ") + std::strerror(errno));
  return std::string(self, static_cast<size_t>(n));
}

// gs-train lies beside this executable.
std::string sibling_gs_train() {
  std::string path = self_path();
  path = path.substr(0, path.find_last_of('/')) + "/gs-train";
  if (::access(path.c_str(), X_OK) != 0) throw std::runtime_error(path + ": gs-train not found beside gs-sweep");
  return path;
}

std::string absolute(const std::string& path) {
  char* real = ::realpath(path.c_str(), nullptr);
  if (!real) throw std::runtime_error(path + ": " + std::strerror(errno));
  std::string result(real);
  std::free(real);
  return result;
}

// The grid point's folder and its train.yaml: what its training reads. Written by the
// sweep before the training starts, on this machine, whichever backend runs it.
void write_point(const Run& run) {
  make_folder(run.dir);
  write_file_atomic(run.dir + "/train.yaml", "# gs-sweep grid point " + run.name + ", from " + run.config.source +
                                                 "\n" + to_yaml(run.config));
}

// A grid point's training, whichever backend runs it: gs-train on the folder's
// train.yaml into the folder, its output to train.log; an interrupted run (a
// checkpoint left) resumes, its log appended to.
struct TrainCommand {
  std::vector<std::string> argv;
  std::string log;
  bool resume = false;
};

TrainCommand train_command(const std::string& gs_train, const std::string& dir) {
  TrainCommand c;
  c.resume = exists(dir + "/checkpoint.safetensors");
  c.argv = {gs_train, "--config", dir + "/train.yaml", "--out", dir};
  if (c.resume) c.argv.push_back("--resume");
  c.log = dir + "/train.log";
  return c;
}

// Starts a grid point's training (train_command) as a child process.
pid_t spawn_training(const std::string& gs_train, const std::string& dir) {
  TrainCommand c = train_command(gs_train, dir);
  std::vector<char*> argv;
  for (std::string& a : c.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, c.log.c_str(), O_WRONLY | O_CREAT | (c.resume ? O_APPEND : O_TRUNC),
                                   0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, gs_train.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) throw std::runtime_error(gs_train + ": cannot start (" + std::strerror(error) + ")");
  return pid;
}

// The local backend's start of a grid point.
pid_t start_training(const std::string& gs_train, const Run& run) {
  write_point(run);
  return spawn_training(gs_train, run.dir);
}

std::string log_tail(const std::string& path, size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "    " + all[i] + "\n";
  return out;
}

// The seconds gs-train reported in run.json, for a run trained by an earlier sweep:
// 0 when it wrote none, and when the file is bad (said on stderr: the sweep goes on).
double recorded_train_seconds(const std::string& dir) {
  const std::string path = dir + "/run.json";
  if (!exists(path)) return 0;
  try {
    return json::number(json::read(path), "seconds_this_run", path);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "gs-sweep: %s; its training time counts as 0\n", e.what());
    return 0;
  }
}

std::vector<EvalRow> evaluate_run(const Run& run, EvalMode mode, const std::vector<double>& ps, int episodes,
                                  int threads) {
  EvalSpec spec;
  spec.modes = {mode};
  spec.ps = ps;
  spec.episodes = episodes;
  spec.seed = run.config.seeds.eval;
  spec.noise_seed = run.config.seeds.noise;
  spec.threads = threads;
  return evaluate(run.config.world, run.config.link, load_model(run.dir, run.config.world.scouts), spec,
                  [](const EvalProgress&) {});
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s % 3600 / 60);
  else std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

void write_csv(const std::string& path, const std::vector<Run>& runs) {
  std::string csv = "name,lr,batch,decay,tau,episodes,norm_mean_steps,norm_ci95,norm_capped,train_seconds,status\n";
  for (const Run& r : runs) {
    if (!r.done) continue;
    const TrainSpec& t = r.config.train;
    csv += r.name + "," + num(t.dqn.lr) + "," + std::to_string(t.dqn.batch) + "," + num(t.epsilon_decay) + "," +
           num(t.dqn.tau) + "," + std::to_string(t.episodes) + "," +
           (r.failed ? ",,," : num(r.norm.mean_steps) + "," + num(r.norm.ci95) + "," + std::to_string(r.norm.capped) + ",") +
           num(r.train_seconds) + "," + (r.failed ? "failed" : "ok") + "\n";
  }
  write_file_atomic(path, csv);
}

json::Json run_json(const Run& r) {
  const TrainSpec& t = r.config.train;
  json::Json j;
  j["name"] = r.name;
  j["lr"] = t.dqn.lr;
  j["batch"] = t.dqn.batch;
  j["decay"] = t.epsilon_decay;
  j["tau"] = t.dqn.tau;
  j["episodes"] = t.episodes;
  j["train_seconds"] = r.train_seconds;
  j["status"] = r.failed ? "failed" : "ok";
  if (!r.failed) {
    j["norm_mean_steps"] = r.norm.mean_steps;
    j["norm_ci95"] = r.norm.ci95;
    j["norm_capped"] = r.norm.capped;
  }
  if (!r.crc.empty()) {
    json::Json crc = json::Json::array();
    for (const EvalRow& row : r.crc)
      crc.push_back({{"p", row.p}, {"mean_steps", row.mean_steps}, {"ci95", row.ci95}, {"capped", row.capped}});
    j["crc"] = std::move(crc);
  }
  return j;
}

void write_json(const std::string& path, const Config& base, int eval_episodes, const std::vector<Run>& runs,
                const std::vector<Run*>& top) {
  json::Json j;
  j["base"] = base.source;
  j["scenario"] = scenario_name(base.world.scenario);
  j["norm_eval_episodes"] = eval_episodes;
  j["crc_eval_episodes"] = kTopEpisodes;
  j["configs"] = json::Json::array();
  for (const Run& r : runs)
    if (r.done) j["configs"].push_back(run_json(r));
  j["top3"] = json::Json::array();
  for (const Run* r : top) j["top3"].push_back(run_json(*r));
  json::write_atomic(path, j);
}

void write_top_plot(const std::string& path, const std::vector<Run*>& top) {
  plot::Figure fig;
  fig.title = "The sweep's top 3, CRC handling: mean steps per episode against p";
  fig.x_label = "bit-flip probability p";
  fig.y_label = "mean steps per episode (log)";
  fig.log_y = true;
  for (double p : kPs) fig.x_categories.push_back(num(p));
  for (const Run* r : top) {
    plot::Series s{r->name, {}, {}, {}};
    for (size_t i = 0; i < r->crc.size(); ++i) {
      s.x.push_back(static_cast<double>(i));
      s.y.push_back(r->crc[i].mean_steps);
      s.error.push_back(r->crc[i].ci95);
    }
    fig.series.push_back(s);
  }
  plot::write_svg(path, fig);
}

void print_top(const std::vector<Run*>& top) {
  std::printf("\ntop %zu by norm mean steps; CRC handling, mean steps (95%% CI) over %d episodes at each p:\n",
              top.size(), kTopEpisodes);
  std::printf("%-4s %-38s %14s", "rank", "config", "norm");
  for (double p : kPs) std::printf(" %14s", ("p=" + num(p)).c_str());
  std::printf("\n");
  auto cell = [](const EvalRow& r) {
    char text[48];
    std::snprintf(text, sizeof text, "%.2f±%.2f%s", r.mean_steps, r.ci95, r.capped ? "*" : "");
    return std::string(text);
  };
  for (size_t i = 0; i < top.size(); ++i) {
    // %15s: "±" is two bytes, one column
    std::printf("%-4zu %-38s %15s", i + 1, top[i]->name.c_str(), cell(top[i]->norm).c_str());
    for (const EvalRow& r : top[i]->crc) std::printf(" %15s", cell(r).c_str());
    std::printf("\n");
  }
  bool any_capped = false;
  for (const Run* r : top)
    for (const EvalRow& row : r->crc) any_capped = any_capped || row.capped;
  if (any_capped) std::printf("* some episodes hit the 5000-step cap\n");
}

// What both backends share: the grid's runs, and what happens when one is done.
struct Sweep {
  std::vector<Run>& runs;
  std::string out;
  int eval_episodes;
  Clock::time_point start = Clock::now();
  size_t finished = 0, trained = 0, to_train = 0;
  bool any_failed = false;

  // A run gs-train is done with: evaluate it unless it failed, and report progress.
  void finish(Run& r, const std::string& how) {
    try {
      if (!r.failed) r.norm = evaluate_run(r, EvalMode::Norm, {0.0}, eval_episodes, 1)[0];
    } catch (const std::exception& e) {
      r.failed = true;
      std::printf("%s: cannot evaluate: %s\n", r.name.c_str(), e.what());
    }
    r.done = true;
    any_failed = any_failed || r.failed;
    ++finished;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double eta = trained ? elapsed / static_cast<double>(trained) * static_cast<double>(to_train - trained) : 0;
    std::printf("[%zu/%zu] %-38s %s", finished, runs.size(), r.name.c_str(), how.c_str());
    if (!r.failed) std::printf("  norm %.2f ± %.2f, %d capped", r.norm.mean_steps, r.norm.ci95, r.norm.capped);
    std::printf("  | elapsed %s, ETA %s\n", duration(elapsed).c_str(),
                trained || !to_train ? duration(eta).c_str() : "-");
    write_csv(out + "/sweep.csv", runs);  // after each, so a long sweep shows its results as it goes
  }

  // A run whose training failed: recorded as failed, the end of its log shown.
  void fail(Run& r, const std::string& how, const std::string& log) {
    r.failed = true;
    finish(r, "FAILED: " + how);
    std::printf("  the end of %s:\n%s", log.c_str(), log_tail(log, 10).c_str());
  }
};

// A run whose last scout file exists was trained: gs-train writes them at its end.
bool trained_before(const Run& r) { return exists(scout_model_path(r.dir, r.config.world.scouts - 1)); }

// The local backend: `jobs` gs-train children at once. False when interrupted (the
// children are stopped, each checkpointed).
bool train_local(Sweep& sweep, const std::vector<size_t>& pending, const std::string& gs_train, int jobs) {
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;  // child -> its run, when it started
  size_t next = 0;
  while (!g_stop && (next < pending.size() || !running.empty())) {
    while (!g_stop && running.size() < static_cast<size_t>(jobs) && next < pending.size()) {
      const size_t i = pending[next++];
      running[start_training(gs_train, sweep.runs[i])] = {i, Clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto [i, started] = running.at(pid);
    running.erase(pid);
    Run& r = sweep.runs[i];
    ++sweep.trained;
    if (g_stop) break;  // it was interrupted with the rest, not failed
    r.train_seconds = std::chrono::duration<double>(Clock::now() - started).count();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      sweep.finish(r, "trained in " + duration(r.train_seconds));
    } else {
      sweep.fail(r, "gs-train " + (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                     : "signal " + std::to_string(WTERMSIG(status))),
                 r.dir + "/train.log");
    }
  }
  if (!g_stop) return true;
  for (const auto& child : running) ::kill(child.first, SIGTERM);  // gs-train checkpoints on SIGTERM
  for (const auto& child : running) ::waitpid(child.first, nullptr, 0);
  return false;
}

struct SlurmOptions {
  std::string partition;
  std::vector<std::string> extra;  // --sbatch-args
  int max_running = 0;             // --jobs, when given
};

void pause_briefly(double seconds) {  // a signal ends it early
  timespec t{static_cast<time_t>(seconds), static_cast<long>((seconds - std::floor(seconds)) * 1e9)};
  ::nanosleep(&t, nullptr);
}

// The slurm backend: the pending runs as one array job, task k trains pending[k]
// (its folder is line k of DIR/slurm/points.txt). Waits for every task, polling
// scontrol, and finishes each run as it ends, as the local backend does. False
// when interrupted (the job cancelled: gs-train checkpoints on Slurm's SIGTERM).
bool train_slurm(Sweep& sweep, const std::vector<size_t>& pending, const SlurmOptions& options) {
  if (pending.empty()) return true;
  const std::string out = absolute(sweep.out);
  const std::string slurm_dir = out + "/slurm";
  make_folder(slurm_dir);
  std::string points;
  for (size_t i : pending) {
    const Run& r = sweep.runs[i];
    write_point(r);
    points += out + "/" + r.name + "\n";
  }
  const std::string points_file = slurm_dir + "/points.txt";
  write_file_atomic(points_file, points);
  const std::string script = slurm_dir + "/sweep.sbatch";
  write_file_atomic(script, "#!/bin/sh\n# gs-sweep --backend slurm: array task k trains the grid point whose folder is "
                            "line k (from 0) of points.txt\nexec " +
                                slurm::shell_quote(self_path()) + " --slurm-task " + slurm::shell_quote(points_file) +
                                "\n");
  char cwd[4096];
  if (!::getcwd(cwd, sizeof cwd)) throw std::runtime_error(std::string("getcwd: ") + std::strerror(errno));
  slurm::ArraySubmit spec;
  spec.script = script;
  spec.tasks = static_cast<int>(pending.size());
  spec.max_running = options.max_running;
  spec.job_name = "gs-sweep";
  spec.workdir = cwd;
  spec.output = slurm_dir + "/%A_%a.out";
  spec.partition = options.partition;
  spec.extra = options.extra;
  const std::string job = slurm::submit_array(spec);
  const size_t n = pending.size();
  std::printf("gs-sweep: Slurm array job %s: %zu tasks (0-%zu), one per config to train (%s)\n", job.c_str(), n,
              n - 1, points_file.c_str());
  auto slurm_log = [&](int k) { return slurm_dir + "/" + job + "_" + std::to_string(k) + ".out"; };

  const auto submitted = Clock::now();
  std::vector<bool> collected(n, false);
  size_t done = 0;
  std::string last_progress;
  auto last_print = Clock::now();
  std::optional<Clock::time_point> unreachable_since;
  while (done < n && !g_stop) {
    std::string error;
    bool gone = false;
    const std::optional<slurm::ArrayState> state = slurm::query_array(job, error, gone);
    if (!state && gone) {  // Slurm forgot it: whatever did not end before is lost
      for (size_t k = 0; k < n; ++k)
        if (!collected[k]) {
          Run& r = sweep.runs[pending[k]];
          ++sweep.trained;
          std::fprintf(stderr, "gs-sweep: grid point %s: Slurm no longer knows job %s (task %zu); log: %s/train.log\n",
                       r.name.c_str(), job.c_str(), k, r.dir.c_str());
          sweep.fail(r, "job " + job + " vanished from Slurm", r.dir + "/train.log");
        }
      break;
    }
    if (!state) {  // slurmctld unreachable, say: keep trying for a while
      if (!unreachable_since) {
        unreachable_since = Clock::now();
        std::fprintf(stderr, "gs-sweep: %s (retrying)\n", error.c_str());
      } else if (Clock::now() - *unreachable_since > std::chrono::minutes(2)) {
        throw slurm::SlurmError("cannot query Slurm job " + job + " for 2 minutes: " + error +
                                "; its tasks may still run (scancel " + job + ")");
      }
      pause_briefly(1.0);
      continue;
    }
    unreachable_since.reset();
    size_t running = 0;
    for (const auto& [k, task] : state->tasks) {
      if (k < 0 || static_cast<size_t>(k) >= n) continue;
      if (!task.final()) {
        running += task.state == "RUNNING" ? 1 : 0;
        continue;
      }
      if (collected[static_cast<size_t>(k)]) continue;
      collected[static_cast<size_t>(k)] = true;
      ++done;
      Run& r = sweep.runs[pending[static_cast<size_t>(k)]];
      ++sweep.trained;
      r.train_seconds = recorded_train_seconds(r.dir);
      if (r.train_seconds <= 0) r.train_seconds = task.run_seconds;
      const std::string where = "Slurm task " + job + "_" + std::to_string(k);
      if (task.succeeded() && trained_before(r)) {
        sweep.finish(r, "trained in " + duration(r.train_seconds) + " (" + where + ")");
        continue;
      }
      const std::string why =
          task.succeeded() ? where + " completed, but gs-train wrote no model"
                           : where + " " + task.state + ", exit code " + task.exit_code +
                                 (task.reason.empty() || task.reason == "None" ? "" : " (" + task.reason + ")");
      const bool has_log = exists(r.dir + "/train.log");
      std::fprintf(stderr, "gs-sweep: grid point %s failed: %s; its log: %s (Slurm's output: %s)\n", r.name.c_str(),
                   why.c_str(), has_log ? (r.dir + "/train.log").c_str() : "none", slurm_log(k).c_str());
      sweep.fail(r, why, has_log ? r.dir + "/train.log" : slurm_log(k));
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - submitted).count();
    const size_t waiting = n - done - std::min(running, n - done);
    const std::string progress = std::to_string(done) + "/" + std::to_string(n) + " done, " + std::to_string(running) +
                                 " running, " + std::to_string(waiting) + " pending" +
                                 (waiting && !state->pending_reason.empty() && state->pending_reason != "None"
                                      ? " (" + state->pending_reason + ")"
                                      : "");
    if (progress != last_progress || Clock::now() - last_print > std::chrono::seconds(15)) {
      const double eta = done ? elapsed / static_cast<double>(done) * static_cast<double>(n - done) : 0;
      std::fprintf(stderr, "gs-sweep: Slurm job %s: %s | elapsed %s, ETA %s\n", job.c_str(), progress.c_str(),
                   duration(elapsed).c_str(), done ? duration(eta).c_str() : "-");
      last_progress = progress;
      last_print = Clock::now();
    }
    if (done < n) pause_briefly(0.5);
  }
  if (!g_stop) return true;
  std::fprintf(stderr, "gs-sweep: interrupted: cancelling Slurm job %s (gs-train checkpoints on its SIGTERM)\n",
               job.c_str());
  g_stop = 0;  // so that the waits below are not cut short
  slurm::cancel(job);
  for (const auto until = Clock::now() + std::chrono::seconds(90); Clock::now() < until;) {
    std::string error;
    bool gone = false;
    const auto state = slurm::query_array(job, error, gone);
    if (gone || (state && state->all_final)) break;
    pause_briefly(0.5);
  }
  return false;
}

// What an array task runs (--slurm-task POINTS): the grid point on line
// SLURM_ARRAY_TASK_ID of POINTS, trained by train_command() as the local backend
// trains it. Its exit status is gs-train's.
int slurm_task(const std::string& points_file) {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  if (!id) throw cli::UsageError("--slurm-task is what a Slurm array task runs: SLURM_ARRAY_TASK_ID is not set");
  const long k = cli::parse_integer(id, "SLURM_ARRAY_TASK_ID", 0, 1000000);
  std::ifstream in(points_file);
  if (!in) throw std::runtime_error(points_file + ": cannot read it");
  std::vector<std::string> dirs;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) dirs.push_back(line);
  if (static_cast<size_t>(k) >= dirs.size())
    throw std::runtime_error("task " + std::to_string(k) + ": " + points_file + " has " + std::to_string(dirs.size()) +
                             " grid points");
  const std::string& dir = dirs[static_cast<size_t>(k)];
  const std::string gs_train = sibling_gs_train();
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const TrainCommand c = train_command(gs_train, dir);
  std::printf("gs-sweep: array task %ld on %s: %s%s, its output in %s\n", k, dir.c_str(), gs_train.c_str(),
              c.resume ? " --resume" : "", c.log.c_str());
  std::fflush(stdout);
  const pid_t pid = spawn_training(gs_train, dir);
  bool forwarded = false;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (g_stop && !forwarded) {  // Slurm signals the whole task, but it may signal the batch shell only
      ::kill(pid, SIGTERM);
      forwarded = true;
    }
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::printf("gs-sweep: array task %ld: gs-train %s %d\n", k, WIFEXITED(status) ? "exit status" : "signal",
              WIFEXITED(status) ? code : WTERMSIG(status));
  return code;
}

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1,
                       {"config", "out", "jobs", "episodes", "eval-episodes", "backend", "partition", "sbatch-args",
                        "slurm-task"},
                       {"quick"});
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  if (const auto points = args.value("slurm-task")) return slurm_task(*points);
  const std::string backend = args.value_or("backend", "local");
  if (backend != "local" && backend != "slurm")
    throw cli::UsageError("--backend " + backend + ": expected local or slurm");
  SlurmOptions slurm_options;
  if (backend != "slurm" && (args.value("partition") || args.value("sbatch-args")))
    throw cli::UsageError("--partition and --sbatch-args go with --backend slurm");
  slurm_options.partition = args.value_or("partition", "");
  try {
    slurm_options.extra = slurm::split_words(args.value_or("sbatch-args", ""));
  } catch (const slurm::SlurmError& e) {
    throw cli::UsageError(e.what());
  }
  const Config base = load_config(args.required("config"));
  const std::string out = args.required("out");
  const bool quick = args.flag("quick");
  const int jobs = static_cast<int>(args.integer("jobs", std::max(1u, std::thread::hardware_concurrency()), 1, 256));
  if (args.value("jobs")) slurm_options.max_running = jobs;
  const int eval_episodes = static_cast<int>(args.integer("eval-episodes", 1000, 1, 100000000));
  const long episodes =
      args.integer("episodes", quick ? 3000 : report_grid(base.world.scenario).episodes, 1, 1000000000L);
  Grid grid = quick ? quick_grid(base, episodes) : report_grid(base.world.scenario);
  grid.episodes = episodes;
  std::vector<Run> runs = make_runs(base, grid, out);
  const std::string gs_train = sibling_gs_train();
  if (::mkdir(out.c_str(), 0755) != 0 && errno != EEXIST)
    throw cli::UsageError("--out " + out + ": cannot create folder (" + std::strerror(errno) + ")");

  struct sigaction sa {};  // no SA_RESTART: a signal wakes waitpid()
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  Sweep sweep{runs, out, eval_episodes};
  std::vector<size_t> pending;
  for (size_t i = 0; i < runs.size(); ++i)
    if (!trained_before(runs[i])) pending.push_back(i);
  sweep.to_train = pending.size();
  const std::string how = backend == "slurm" ? "on Slurm (one array job)" : std::to_string(jobs) + " at a time";
  std::printf("gs-sweep: %zu configs of %ld episodes, %zu to train, %s -> %s\n", runs.size(), grid.episodes,
              sweep.to_train, how.c_str(), out.c_str());
  for (Run& r : runs)
    if (trained_before(r)) {
      r.train_seconds = recorded_train_seconds(r.dir);
      sweep.finish(r, "(trained before)");
    }

  const bool complete = backend == "slurm" ? train_slurm(sweep, pending, slurm_options)
                                            : train_local(sweep, pending, gs_train, jobs);
  if (!complete) {
    std::printf("gs-sweep: interrupted; %zu of %zu configs done, the rest checkpointed. Rerun the same command to "
                "resume.\n", sweep.finished, runs.size());
    return 130;
  }

  std::vector<Run*> ranked;
  for (Run& r : runs)
    if (!r.failed) ranked.push_back(&r);
  std::sort(ranked.begin(), ranked.end(), [](const Run* a, const Run* b) {  // fewer steps; on a tie, fewer capped
    return std::tie(a->norm.mean_steps, a->norm.capped) < std::tie(b->norm.mean_steps, b->norm.capped);
  });
  ranked.resize(std::min<size_t>(ranked.size(), 3));
  for (Run* r : ranked)  // training is over, so the cores are free for the evaluation (in-process, either backend)
    r->crc = evaluate_run(*r, EvalMode::Crc, kPs, kTopEpisodes, jobs);
  write_csv(out + "/sweep.csv", runs);
  write_json(out + "/sweep.json", base, eval_episodes, runs, ranked);
  if (!ranked.empty()) {
    write_top_plot(out + "/top3.svg", ranked);
    print_top(ranked);
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - sweep.start).count();
  std::printf("gs-sweep: %zu configs in %s; wrote %s/sweep.csv, sweep.json%s\n", runs.size(), duration(elapsed).c_str(),
              out.c_str(), ranked.empty() ? "" : ", top3.svg");
  if (sweep.any_failed) std::printf("gs-sweep: some configs failed (status \"failed\" in sweep.csv)\n");
  return sweep.any_failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return gs::cli::main_guard({"gs-sweep", kUsage}, argc, argv, run);
}
