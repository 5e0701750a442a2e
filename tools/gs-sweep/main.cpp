// gs-sweep: the report's hyper-parameter study. Trains one model per grid point
// (α, B, λ, τ) with gs-train, each in a process of its own (LibTorch on Debian's
// OpenBLAS is not re-entrant, so training never shares a process), evaluates
// each in-process in norm mode, ranks them, and evaluates the best three under
// the CRC handling at the report's p values (Figures 6 and 10).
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
#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "gs/config/config.h"
#include "gs/sim/evaluation.h"
#include "plot/svg_plot.h"

extern char** environ;

namespace {

using namespace gs;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: gs-sweep --config BASE.yaml --out DIR [--quick] [--jobs N] [--episodes N] [--eval-episodes N]\n"
    "  trains the report's grid for the base config's scenario (FindingTreat: 240 configs of\n"
    "  100,000 episodes; Spread: 120 of 150,000), N gs-train processes at once (default: the\n"
    "  cores), into DIR/<name>/; ranks them by norm mean steps (--eval-episodes, default 1000)\n"
    "  and evaluates the top 3 with CRC handling at p 0 .. 0.4. --quick: 4 configs (lr 1e-4, 1e-3;\n"
    "  tau 5e-3, 1e-2; the base's B) of 3,000 episodes, lambda = episodes / 5. --episodes: per\n"
    "  config. A finished config is skipped, an interrupted one resumed, so rerunning continues.\n"
    "  Writes DIR/sweep.csv, DIR/sweep.json and DIR/top3.svg.\n";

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

// gs-train lies beside this executable.
std::string sibling_gs_train() {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error(std::string("cannot read /proc/self/exe: ") + std::strerror(errno));
  std::string path(self, static_cast<size_t>(n));
  path = path.substr(0, path.find_last_of('/')) + "/gs-train";
  if (::access(path.c_str(), X_OK) != 0) throw std::runtime_error(path + ": gs-train not found beside gs-sweep");
  return path;
}

// Starts gs-train on the run's train.yaml, its output to train.log; resumes an interrupted run.
pid_t start_training(const std::string& gs_train, const Run& run) {
  make_folder(run.dir);
  write_file_atomic(run.dir + "/train.yaml", "# gs-sweep grid point " + run.name + ", from " + run.config.source +
                                                 "\n" + to_yaml(run.config));
  const bool resume = exists(run.dir + "/checkpoint.safetensors");
  std::vector<std::string> args = {gs_train, "--config", run.dir + "/train.yaml", "--out", run.dir};
  if (resume) args.push_back("--resume");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = run.dir + "/train.log";
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | (resume ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, gs_train.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) throw std::runtime_error(gs_train + ": cannot start (" + std::strerror(error) + ")");
  return pid;
}

std::string log_tail(const std::string& path, size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "    " + all[i] + "\n";
  return out;
}

// The seconds gs-train reported in run.json, for a run trained by an earlier sweep.
double recorded_train_seconds(const std::string& dir) {
  std::ifstream in(dir + "/run.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "\"seconds_this_run\": ";
  const size_t at = text.find(key);
  return at == std::string::npos ? 0 : std::strtod(text.c_str() + at + key.size(), nullptr);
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

std::string run_json(const Run& r) {
  const TrainSpec& t = r.config.train;
  std::string j = "{\"name\": \"" + r.name + "\", \"lr\": " + num(t.dqn.lr) + ", \"batch\": " +
                  std::to_string(t.dqn.batch) + ", \"decay\": " + num(t.epsilon_decay) + ", \"tau\": " +
                  num(t.dqn.tau) + ", \"episodes\": " + std::to_string(t.episodes) +
                  ", \"train_seconds\": " + num(r.train_seconds) + ", \"status\": \"" + (r.failed ? "failed" : "ok") +
                  "\"";
  if (!r.failed)
    j += ", \"norm_mean_steps\": " + num(r.norm.mean_steps) + ", \"norm_ci95\": " + num(r.norm.ci95) +
         ", \"norm_capped\": " + std::to_string(r.norm.capped);
  if (!r.crc.empty()) {
    j += ", \"crc\": [";
    for (size_t i = 0; i < r.crc.size(); ++i)
      j += std::string(i ? ", " : "") + "{\"p\": " + num(r.crc[i].p) + ", \"mean_steps\": " +
           num(r.crc[i].mean_steps) + ", \"ci95\": " + num(r.crc[i].ci95) + ", \"capped\": " +
           std::to_string(r.crc[i].capped) + "}";
    j += "]";
  }
  return j + "}";
}

void write_json(const std::string& path, const Config& base, int eval_episodes, const std::vector<Run>& runs,
                const std::vector<Run*>& top) {
  std::string j = "{\n  \"base\": \"" + base.source + "\",\n  \"scenario\": \"" + scenario_name(base.world.scenario) +
                  "\",\n  \"norm_eval_episodes\": " + std::to_string(eval_episodes) +
                  ",\n  \"crc_eval_episodes\": " + std::to_string(kTopEpisodes) + ",\n  \"configs\": [\n";
  std::string sep;
  for (const Run& r : runs)
    if (r.done) j += std::exchange(sep, ",\n") + "    " + run_json(r);
  j += "\n  ],\n  \"top3\": [\n";
  for (size_t i = 0; i < top.size(); ++i) j += "    " + run_json(*top[i]) + (i + 1 < top.size() ? ",\n" : "\n");
  write_file_atomic(path, j + "  ]\n}\n");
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

int run(int argc, char** argv) {
  const cli::Args args(argc, argv, 1, {"config", "out", "jobs", "episodes", "eval-episodes"}, {"quick", "help"});
  if (args.flag("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!args.positionals().empty()) throw cli::UsageError("unexpected argument '" + args.positionals()[0] + "'");
  const Config base = load_config(args.required("config"));
  const std::string out = args.required("out");
  const bool quick = args.flag("quick");
  const int jobs = static_cast<int>(args.integer("jobs", std::max(1u, std::thread::hardware_concurrency()), 1, 256));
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

  const auto start = Clock::now();
  size_t finished = 0, trained = 0, to_train = 0;
  bool any_failed = false;
  // A run gs-train is done with: evaluate it unless it failed, and report progress.
  auto finish = [&](Run& r, const std::string& how) {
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
  };

  // A run whose last scout file exists was trained by an earlier sweep: gs-train writes them at its end.
  auto trained_before = [](const Run& r) { return exists(scout_model_path(r.dir, r.config.world.scouts - 1)); };
  std::vector<size_t> pending;
  for (size_t i = 0; i < runs.size(); ++i)
    if (!trained_before(runs[i])) pending.push_back(i);
  to_train = pending.size();
  std::printf("gs-sweep: %zu configs of %ld episodes, %zu to train, %d at a time -> %s\n", runs.size(), grid.episodes,
              to_train, jobs, out.c_str());
  for (Run& r : runs)
    if (trained_before(r)) {
      r.train_seconds = recorded_train_seconds(r.dir);
      finish(r, "(trained before)");
    }

  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;  // child -> its run, when it started
  size_t next = 0;
  while (!g_stop && (next < pending.size() || !running.empty())) {
    while (!g_stop && running.size() < static_cast<size_t>(jobs) && next < pending.size()) {
      const size_t i = pending[next++];
      running[start_training(gs_train, runs[i])] = {i, Clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto [i, started] = running.at(pid);
    running.erase(pid);
    Run& r = runs[i];
    ++trained;
    if (g_stop) break;  // it was interrupted with the rest, not failed
    r.train_seconds = std::chrono::duration<double>(Clock::now() - started).count();
    r.failed = !WIFEXITED(status) || WEXITSTATUS(status) != 0;
    if (!r.failed) {
      finish(r, "trained in " + duration(r.train_seconds));
    } else {
      finish(r, "FAILED: gs-train " + (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                          : "signal " + std::to_string(WTERMSIG(status))));
      std::printf("  the end of %s/train.log:\n%s", r.dir.c_str(), log_tail(r.dir + "/train.log", 10).c_str());
    }
  }
  if (g_stop) {  // gs-train checkpoints on SIGTERM; a rerun resumes each from there
    for (const auto& child : running) ::kill(child.first, SIGTERM);
    for (const auto& child : running) ::waitpid(child.first, nullptr, 0);
    std::printf("gs-sweep: interrupted; %zu of %zu configs done, the rest checkpointed. Rerun the same command to "
                "resume.\n", finished, runs.size());
    return 130;
  }

  std::vector<Run*> ranked;
  for (Run& r : runs)
    if (!r.failed) ranked.push_back(&r);
  std::sort(ranked.begin(), ranked.end(), [](const Run* a, const Run* b) {  // fewer steps; on a tie, fewer capped
    return std::tie(a->norm.mean_steps, a->norm.capped) < std::tie(b->norm.mean_steps, b->norm.capped);
  });
  ranked.resize(std::min<size_t>(ranked.size(), 3));
  for (Run* r : ranked)  // training is over, so the cores are free for the evaluation
    r->crc = evaluate_run(*r, EvalMode::Crc, kPs, kTopEpisodes, jobs);
  write_csv(out + "/sweep.csv", runs);
  write_json(out + "/sweep.json", base, eval_episodes, runs, ranked);
  if (!ranked.empty()) {
    write_top_plot(out + "/top3.svg", ranked);
    print_top(ranked);
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("gs-sweep: %zu configs in %s; wrote %s/sweep.csv, sweep.json%s\n", runs.size(), duration(elapsed).c_str(),
              out.c_str(), ranked.empty() ? "" : ", top3.svg");
  if (any_failed) std::printf("gs-sweep: some configs failed (status \"failed\" in sweep.csv)\n");
  return any_failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return gs::cli::main_guard("gs-sweep", argc, argv, run);
}
