#pragma once
// gs-sweep's parts (main.cpp drives them): the grid and its runs (grid.cpp), a grid
// point's training as a process (training.cpp), the two backends that train the
// pending points (local_backend.cpp, slurm_backend.cpp), and what the sweep writes
// (report.cpp).
#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <string>
#include <vector>

#include "gs/config/config.h"
#include "gs/sim/evaluation.h"

namespace gs::sweep {

using Clock = std::chrono::steady_clock;

extern const std::vector<double> kPs;  // the report's p values, for the top 3
constexpr int kTopEpisodes = 100;      // CRC episodes per p for each of the top 3

// Set by SIGINT or SIGTERM (no SA_RESTART: the signal also wakes waitpid()).
extern volatile std::sig_atomic_t g_stop;
void stop_on_signals();

// ---- grid.cpp

// The values each hyper-parameter takes; the grid is their product.
struct Grid {
  std::vector<double> lr;
  std::vector<int> batch;
  std::vector<double> decay;
  std::vector<double> tau;
  long episodes;
};

Grid report_grid(Scenario scenario);
// A smoke test of the whole pipeline: λ shrinks with the episodes so that ε still decays.
Grid quick_grid(const Config& base, long episodes);

struct Run {  // one grid point
  std::string name, dir;
  Config config;
  bool done = false, failed = false;
  double train_seconds = 0;
  EvalRow norm;
  std::vector<EvalRow> crc;  // the top 3 only
};

std::string num(double v);  // 0.0001, 16000: as the report writes them; "null" for NaN
// One run per grid point, each config checked (a bad point stops the sweep before any training).
std::vector<Run> make_runs(const Config& base, const Grid& grid, const std::string& out);

// ---- training.cpp

bool exists(const std::string& path);
std::string sibling_gs_train();  // gs-train, beside this executable
std::string absolute(const std::string& path);
std::string duration(double seconds);  // 1m05s, 2h03m

// The grid point's folder and its train.yaml: what its training reads. Written by the
// sweep before the training starts, on this machine, whichever backend runs it.
void write_point(const Run& run);

// A grid point's training, whichever backend runs it: gs-train on the folder's
// train.yaml into the folder, its output to train.log; an interrupted run (a
// checkpoint left) resumes, its log appended to.
struct TrainCommand {
  std::vector<std::string> argv;
  std::string log;
  bool resume = false;
};

TrainCommand train_command(const std::string& gs_train, const std::string& dir);
// Starts a grid point's training (train_command) as a child process.
pid_t spawn_training(const std::string& gs_train, const std::string& dir);

// The seconds gs-train reported in run.json, for a run trained by an earlier sweep:
// 0 when it wrote none, and when the file is bad (said on stderr: the sweep goes on).
double recorded_train_seconds(const std::string& dir);
// A run whose last scout file exists was trained: gs-train writes them at its end.
bool trained_before(const Run& r);
std::vector<EvalRow> evaluate_run(const Run& run, EvalMode mode, const std::vector<double>& ps, int episodes,
                                  int threads);

// What both backends share: the grid's runs, and what happens when one is done.
struct Sweep {
  std::vector<Run>& runs;
  std::string out;
  int eval_episodes;
  Clock::time_point start = Clock::now();
  size_t finished = 0, trained = 0, to_train = 0;
  bool any_failed = false;

  // A run gs-train is done with: evaluate it unless it failed, and report progress.
  void finish(Run& r, const std::string& how);
  // A run whose training failed: recorded as failed, the end of its log shown.
  void fail(Run& r, const std::string& how, const std::string& log);
};

// ---- the backends: each trains the pending runs and finishes each as it ends;
// false when interrupted (every training stopped, each checkpointed).

bool train_local(Sweep& sweep, const std::vector<size_t>& pending, const std::string& gs_train, int jobs);

struct SlurmOptions {
  std::string partition;
  std::vector<std::string> extra;  // --sbatch-args
  int max_running = 0;             // --jobs, when given
};

bool train_slurm(Sweep& sweep, const std::vector<size_t>& pending, const SlurmOptions& options);
// What an array task runs (--slurm-task POINTS); its exit status is gs-train's.
int slurm_task(const std::string& points_file);

// ---- report.cpp

void write_csv(const std::string& path, const std::vector<Run>& runs);
void write_json(const std::string& path, const Config& base, int eval_episodes, const std::vector<Run>& runs,
                const std::vector<Run*>& top);
void write_top_plot(const std::string& path, const std::vector<Run*>& top);
void print_top(const std::vector<Run*>& top);

}  // namespace gs::sweep
