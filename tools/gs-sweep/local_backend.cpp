// The local backend: `jobs` gs-train children at once on this machine.
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <map>
#include <utility>

#include "sweep.h"

namespace gs::sweep {

namespace {

// The local backend's start of a grid point.
pid_t start_training(const std::string& gs_train, const Run& run) {
  write_point(run);
  return spawn_training(gs_train, run.dir);
}

}  // namespace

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

}  // namespace gs::sweep
