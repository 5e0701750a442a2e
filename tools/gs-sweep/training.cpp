// A grid point's training as a process, whichever backend runs it, and what the
// sweep does when one is done (Sweep::finish: evaluated in norm mode, progress said).
#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "cli/json_file.h"
#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "model_folder/model_folder.h"
#include "sweep.h"

extern char** environ;

namespace gs::sweep {

const std::vector<double> kPs = {0, 0.001, 0.01, 0.1, 0.2, 0.3, 0.4};
volatile std::sig_atomic_t g_stop = 0;

namespace {

extern "C" void on_signal(int) { g_stop = 1; }

std::string log_tail(const std::string& path, size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "    " + all[i] + "\n";
  return out;
}

}  // namespace

void stop_on_signals() {
  struct sigaction sa {};  // no SA_RESTART: a signal wakes waitpid()
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

std::string sibling_gs_train() {
  std::string path = cli::program_path();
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

void write_point(const Run& run) {
  model_folder::make_folder(run.dir);
  write_file_atomic(run.dir + "/train.yaml", "# gs-sweep grid point " + run.name + ", from " + run.config.source +
                                                 "\n" + to_yaml(run.config));
}

TrainCommand train_command(const std::string& gs_train, const std::string& dir) {
  TrainCommand c;
  c.resume = exists(dir + "/checkpoint.safetensors");
  c.argv = {gs_train, "--config", dir + "/train.yaml", "--out", dir};
  if (c.resume) c.argv.push_back("--resume");
  c.log = dir + "/train.log";
  return c;
}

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

bool trained_before(const Run& r) { return exists(scout_model_path(r.dir, r.config.world.scouts - 1)); }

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

void Sweep::finish(Run& r, const std::string& how) {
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

void Sweep::fail(Run& r, const std::string& how, const std::string& log) {
  r.failed = true;
  finish(r, "FAILED: " + how);
  std::printf("  the end of %s:\n%s", log.c_str(), log_tail(log, 10).c_str());
}

}  // namespace gs::sweep
