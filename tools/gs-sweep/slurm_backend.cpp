// The slurm backend: the pending runs as one array job, task k trains pending[k]
// (its folder is line k of DIR/slurm/points.txt). It waits for every task, polling
// scontrol, and finishes each run as it ends, as the local backend does; when
// interrupted it cancels the job (gs-train checkpoints on Slurm's SIGTERM). Each
// array task runs `gs-sweep --slurm-task POINTS` (slurm_task).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <optional>

#include "cli/cli.h"
#include "cli/main_guard.h"
#include "gs/base/atomic_file.h"
#include "model_folder/model_folder.h"
#include "slurm.h"
#include "sweep.h"

namespace gs::sweep {

namespace {

void pause_briefly(double seconds) {  // a signal ends it early
  timespec t{static_cast<time_t>(seconds), static_cast<long>((seconds - std::floor(seconds)) * 1e9)};
  ::nanosleep(&t, nullptr);
}

// The array job of the pending runs, as submitted.
struct ArrayJob {
  std::string id, dir, points_file;  // dir: DIR/slurm, where Slurm's output goes too
  size_t tasks = 0;
  std::string output(size_t k) const { return dir + "/" + id + "_" + std::to_string(k) + ".out"; }
};

// Writes each pending point's folder, the points file and the batch script, and submits.
ArrayJob submit(const Sweep& sweep, const std::vector<size_t>& pending, const SlurmOptions& options) {
  ArrayJob job;
  job.dir = absolute(sweep.out) + "/slurm";
  model_folder::make_folder(job.dir);
  std::string points;
  for (size_t i : pending) {
    write_point(sweep.runs[i]);
    points += absolute(sweep.out) + "/" + sweep.runs[i].name + "\n";
  }
  job.points_file = job.dir + "/points.txt";
  write_file_atomic(job.points_file, points);
  const std::string script = job.dir + "/sweep.sbatch";
  write_file_atomic(script, "#!/bin/sh\n# gs-sweep --backend slurm: array task k trains the grid point whose folder is "
                            "line k (from 0) of points.txt\nexec " +
                                slurm::shell_quote(cli::program_path()) + " --slurm-task " +
                                slurm::shell_quote(job.points_file) + "\n");
  char cwd[4096];
  if (!::getcwd(cwd, sizeof cwd)) throw std::runtime_error(std::string("getcwd: ") + std::strerror(errno));
  slurm::ArraySubmit spec;
  spec.script = script;
  spec.tasks = static_cast<int>(pending.size());
  spec.max_running = options.max_running;
  spec.job_name = "gs-sweep";
  spec.workdir = cwd;
  spec.output = job.dir + "/%A_%a.out";
  spec.partition = options.partition;
  spec.extra = options.extra;
  job.id = slurm::submit_array(spec);
  job.tasks = pending.size();
  std::printf("gs-sweep: Slurm array job %s: %zu tasks (0-%zu), one per config to train (%s)\n", job.id.c_str(),
              job.tasks, job.tasks - 1, job.points_file.c_str());
  return job;
}

// The wait for an array job's tasks: which have been finished, and the progress said.
class ArrayWait {
 public:
  ArrayWait(Sweep& sweep, const std::vector<size_t>& pending, ArrayJob job)
      : sweep_(sweep), pending_(pending), job_(std::move(job)), collected_(job_.tasks, false) {}

  bool over() const { return done_ == job_.tasks; }
  const std::string& job_id() const { return job_.id; }

  // slurmctld unreachable, say: said once, then retried for 2 minutes before giving up.
  void bear_unreachable(const std::string& error) {
    if (!unreachable_since_) {
      unreachable_since_ = Clock::now();
      std::fprintf(stderr, "gs-sweep: %s (retrying)\n", error.c_str());
    } else if (Clock::now() - *unreachable_since_ > std::chrono::minutes(2)) {
      throw slurm::SlurmError("cannot query Slurm job " + job_.id + " for 2 minutes: " + error +
                              "; its tasks may still run (scancel " + job_.id + ")");
    }
    pause_briefly(1.0);
  }

  // Finishes every task that ended since the last look; returns how many run now.
  size_t collect(const slurm::ArrayState& state) {
    unreachable_since_.reset();
    size_t running = 0;
    for (const auto& [k, task] : state.tasks) {
      if (k < 0 || static_cast<size_t>(k) >= job_.tasks) continue;
      if (!task.final()) running += task.state == "RUNNING" ? 1 : 0;
      else if (!collected_[static_cast<size_t>(k)]) finish_task(static_cast<size_t>(k), task);
    }
    return running;
  }

  // Slurm forgot the job: whatever did not end before is lost.
  void fail_the_rest() {
    for (size_t k = 0; k < job_.tasks; ++k) {
      if (collected_[k]) continue;
      Run& r = sweep_.runs[pending_[k]];
      ++sweep_.trained;
      std::fprintf(stderr, "gs-sweep: grid point %s: Slurm no longer knows job %s (task %zu); log: %s/train.log\n",
                   r.name.c_str(), job_.id.c_str(), k, r.dir.c_str());
      sweep_.fail(r, "job " + job_.id + " vanished from Slurm", r.dir + "/train.log");
    }
  }

  // On stderr, when it changed or every 15 s: done, running, pending (and why), ETA.
  void say_progress(const slurm::ArrayState& state, size_t running) {
    const size_t n = job_.tasks;
    const size_t waiting = n - done_ - std::min(running, n - done_);
    const bool why = waiting && !state.pending_reason.empty() && state.pending_reason != "None";
    const std::string progress = std::to_string(done_) + "/" + std::to_string(n) + " done, " +
                                 std::to_string(running) + " running, " + std::to_string(waiting) + " pending" +
                                 (why ? " (" + state.pending_reason + ")" : "");
    if (progress == last_progress_ && Clock::now() - last_print_ <= std::chrono::seconds(15)) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - submitted_).count();
    const double eta = done_ ? elapsed / static_cast<double>(done_) * static_cast<double>(n - done_) : 0;
    std::fprintf(stderr, "gs-sweep: Slurm job %s: %s | elapsed %s, ETA %s\n", job_.id.c_str(), progress.c_str(),
                 duration(elapsed).c_str(), done_ ? duration(eta).c_str() : "-");
    last_progress_ = progress;
    last_print_ = Clock::now();
  }

 private:
  // Task k ended: its run is finished, or failed with what Slurm and gs-train said.
  void finish_task(size_t k, const slurm::TaskState& task) {
    collected_[k] = true;
    ++done_;
    Run& r = sweep_.runs[pending_[k]];
    ++sweep_.trained;
    r.train_seconds = recorded_train_seconds(r.dir);
    if (r.train_seconds <= 0) r.train_seconds = task.run_seconds;
    const std::string where = "Slurm task " + job_.id + "_" + std::to_string(k);
    if (task.succeeded() && trained_before(r))
      return sweep_.finish(r, "trained in " + duration(r.train_seconds) + " (" + where + ")");
    const bool no_reason = task.reason.empty() || task.reason == "None";
    const std::string why = task.succeeded() ? where + " completed, but gs-train wrote no model"
                                             : where + " " + task.state + ", exit code " + task.exit_code +
                                                   (no_reason ? "" : " (" + task.reason + ")");
    const bool has_log = exists(r.dir + "/train.log");
    std::fprintf(stderr, "gs-sweep: grid point %s failed: %s; its log: %s (Slurm's output: %s)\n", r.name.c_str(),
                 why.c_str(), has_log ? (r.dir + "/train.log").c_str() : "none", job_.output(k).c_str());
    sweep_.fail(r, why, has_log ? r.dir + "/train.log" : job_.output(k));
  }

  Sweep& sweep_;
  const std::vector<size_t>& pending_;
  const ArrayJob job_;
  std::vector<bool> collected_;
  size_t done_ = 0;
  const Clock::time_point submitted_ = Clock::now();
  std::string last_progress_;
  Clock::time_point last_print_ = Clock::now();
  std::optional<Clock::time_point> unreachable_since_;
};

// Interrupted: the job cancelled, and up to 90 s for its tasks to end.
void cancel_interrupted(const std::string& job) {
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
}

}  // namespace

bool train_slurm(Sweep& sweep, const std::vector<size_t>& pending, const SlurmOptions& options) {
  if (pending.empty()) return true;
  ArrayWait wait(sweep, pending, submit(sweep, pending, options));
  while (!wait.over() && !g_stop) {
    std::string error;
    bool gone = false;
    const std::optional<slurm::ArrayState> state = slurm::query_array(wait.job_id(), error, gone);
    if (!state && gone) {
      wait.fail_the_rest();
      break;
    }
    if (!state) {
      wait.bear_unreachable(error);
      continue;
    }
    wait.say_progress(*state, wait.collect(*state));
    if (!wait.over()) pause_briefly(0.5);
  }
  if (!g_stop) return true;
  cancel_interrupted(wait.job_id());
  return false;
}

// The grid point on line SLURM_ARRAY_TASK_ID of POINTS, trained by train_command()
// as the local backend trains it.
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
  stop_on_signals();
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

}  // namespace gs::sweep
