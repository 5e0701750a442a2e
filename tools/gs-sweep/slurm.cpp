#include "slurm.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>
#include <utility>

extern char** environ;

namespace gs::slurm {

namespace {

std::string first_line(const std::string& text) {
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  return "(no output)";
}

std::string joined(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

// "1-02:03:04", "02:03:04" or "03:04" -> seconds
double parse_run_time(const std::string& text) {
  double days = 0;
  std::string rest = text;
  if (const size_t dash = rest.find('-'); dash != std::string::npos) {
    days = std::atof(rest.substr(0, dash).c_str());
    rest = rest.substr(dash + 1);
  }
  double seconds = 0;
  std::istringstream in(rest);
  for (std::string part; std::getline(in, part, ':');) seconds = seconds * 60 + std::atof(part.c_str());
  return days * 86400 + seconds;
}

}  // namespace

CommandResult run_command(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw SlurmError(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_adddup2(&files, fds[1], 1);
  posix_spawn_file_actions_adddup2(&files, fds[1], 2);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> args = argv;
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, args[0].c_str(), &files, nullptr, cargs.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  ::close(fds[1]);
  if (error != 0) {
    ::close(fds[0]);
    throw SlurmError(args[0] + ": cannot run it (" + std::strerror(error) + ")" +
                     (error == ENOENT ? ": is Slurm's client (Debian: slurm-client) installed and on PATH?" : ""));
  }
  CommandResult result;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n > 0) result.output.append(buffer, static_cast<size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

std::vector<std::string> sbatch_command(const ArraySubmit& spec) {
  std::string array = "--array=0-" + std::to_string(spec.tasks - 1);
  if (spec.max_running > 0) array += "%" + std::to_string(spec.max_running);
  std::vector<std::string> argv = {"sbatch", "--parsable", array, "--job-name=" + spec.job_name,
                                   "--chdir=" + spec.workdir, "--output=" + spec.output};
  if (!spec.partition.empty()) argv.push_back("--partition=" + spec.partition);
  argv.insert(argv.end(), spec.extra.begin(), spec.extra.end());
  argv.push_back(spec.script);
  return argv;
}

std::string submit_array(const ArraySubmit& spec) {
  const std::vector<std::string> argv = sbatch_command(spec);
  const CommandResult r = run_command(argv);
  if (r.status != 0)
    throw SlurmError("sbatch refused the array job (exit status " + std::to_string(r.status) +
                     "): " + first_line(r.output) + " (the command: " + joined(argv) + ")");
  // --parsable prints "JOBID" or "JOBID;CLUSTER" on a line of its own, after any warning
  std::istringstream in(r.output);
  std::string id;
  for (std::string line; std::getline(in, line);) {
    const std::string word = line.substr(0, line.find(';'));
    if (!word.empty() && word.find_first_not_of("0123456789") == std::string::npos) id = word;
  }
  if (id.empty()) throw SlurmError("sbatch printed no job id: " + first_line(r.output));
  return id;
}

bool final_state(const std::string& state) {
  static const std::set<std::string> finals = {"COMPLETED", "FAILED",        "CANCELLED", "TIMEOUT",
                                               "NODE_FAIL", "PREEMPTED",     "BOOT_FAIL", "DEADLINE",
                                               "OUT_OF_MEMORY", "SPECIAL_EXIT", "REVOKED"};
  return finals.count(state) != 0;
}

bool TaskState::final() const { return final_state(state); }

bool TaskState::succeeded() const { return state == "COMPLETED" && exit_code == "0:0"; }

ArrayState parse_scontrol_jobs(const std::string& text) {
  ArrayState result;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("JobId=", 0) != 0) continue;
    std::map<std::string, std::string> field;
    std::istringstream words(line);
    for (std::string word; words >> word;)
      if (const size_t eq = word.find('='); eq != std::string::npos)
        field.emplace(word.substr(0, eq), word.substr(eq + 1));
    const std::string& task = field["ArrayTaskId"];
    if (!final_state(field["JobState"])) result.all_final = false;
    if (task.empty() || task.find_first_not_of("0123456789") != std::string::npos) {  // "2-3", "2,3%1": not started
      if (result.pending_reason.empty()) result.pending_reason = field["Reason"];
      continue;
    }
    TaskState t;
    t.task = std::atoi(task.c_str());
    t.job_id = field["JobId"];
    t.state = field["JobState"];
    t.exit_code = field["ExitCode"];
    t.reason = field["Reason"];
    t.run_seconds = parse_run_time(field["RunTime"]);
    result.tasks[t.task] = t;
  }
  return result;
}

std::optional<ArrayState> query_array(const std::string& job_id, std::string& error, bool& gone) {
  gone = false;
  const CommandResult r = run_command({"scontrol", "-o", "show", "job", job_id});
  if (r.status != 0) {
    error = "scontrol show job " + job_id + ": " + first_line(r.output);
    gone = r.output.find("Invalid job id") != std::string::npos;
    return std::nullopt;
  }
  return parse_scontrol_jobs(r.output);
}

void cancel(const std::string& job_id) {
  const CommandResult r = run_command({"scancel", job_id});
  if (r.status != 0) throw SlurmError("scancel " + job_id + ": " + first_line(r.output));
}

std::string shell_quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
      else word += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(std::exchange(word, {}));
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quote) throw SlurmError("--sbatch-args: unterminated quote in '" + text + "'");
  if (in_word) words.push_back(word);
  return words;
}

}  // namespace gs::slurm
