#pragma once
// gs-sweep's Slurm client: submits an array job with sbatch, reads the state of its
// tasks from `scontrol -o show job` (no accounting database needed, unlike sacct),
// and cancels it. It runs the Slurm commands as child processes (no shell) and knows
// nothing of the grid: gs-sweep --backend slurm drives it (slurm_backend.cpp).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::slurm {

// A Slurm command that could not run or that Slurm refused: its message is one line.
struct SlurmError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CommandResult {
  int status = 0;      // the exit status; 128 + N for signal N
  std::string output;  // stdout and stderr together
};

// Runs argv[0] (looked up on PATH) and waits for it; throws SlurmError when it cannot start.
CommandResult run_command(const std::vector<std::string>& argv);

struct ArraySubmit {
  std::string script;                    // the batch script
  int tasks = 0;                         // --array=0-(tasks-1)
  int max_running = 0;                   // --array=...%N when > 0
  std::string job_name, workdir, output;  // --job-name, --chdir, --output (with %A and %a)
  std::string partition;                 // --partition when not empty
  std::vector<std::string> extra;        // more sbatch arguments, as given
};

// The sbatch command line for `spec`.
std::vector<std::string> sbatch_command(const ArraySubmit& spec);
// Submits the array job; returns its id. Throws SlurmError with sbatch's message.
std::string submit_array(const ArraySubmit& spec);

// One task of an array job, from scontrol: a task not yet started may be folded into
// a pending record ("ArrayTaskId=2-3") that names no single task, and is not listed.
struct TaskState {
  int task = -1;
  std::string job_id;  // this task's own job id
  std::string state;   // JobState: PENDING, RUNNING, COMPLETED, FAILED, ...
  std::string exit_code;  // "0:0": exit status, then the signal
  std::string reason;
  double run_seconds = 0;  // RunTime
  bool final() const;      // COMPLETED, FAILED, CANCELLED, TIMEOUT, ...: it will not change
  bool succeeded() const;  // COMPLETED with exit code 0:0
};

struct ArrayState {
  std::map<int, TaskState> tasks;  // by task index
  std::string pending_reason;      // of a folded pending record, if any ("Resources")
  bool all_final = true;           // every record, folded ones too, in a final state
};

// COMPLETED, FAILED, CANCELLED, TIMEOUT, NODE_FAIL, ...: a state that will not change.
bool final_state(const std::string& state);

// Parses `scontrol -o show job ID`'s output (one line a record).
ArrayState parse_scontrol_jobs(const std::string& text);

// The array's tasks, or nullopt with `error` set when scontrol fails; `gone` is set
// when Slurm no longer knows the job (it finished more than MinJobAge ago, or was purged).
std::optional<ArrayState> query_array(const std::string& job_id, std::string& error, bool& gone);

// scancel JOB_ID: SIGTERM to its tasks (gs-train checkpoints on it), SIGKILL after KillWait.
void cancel(const std::string& job_id);

// A word for /bin/sh: single-quoted.
std::string shell_quote(const std::string& word);
// Splits --sbatch-args on blanks; single and double quotes group words.
std::vector<std::string> split_words(const std::string& text);

}  // namespace gs::slurm
