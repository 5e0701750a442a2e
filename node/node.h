#pragma once
// What the four processes share, so each one's main is only its own logic:
// the common options, a log with the process's name, termination signals, an
// inbox that turns DDS callbacks into one ordered stream, and the readiness
// handshake that starts a run only when every path is matched at both ends.
#include <chrono>
#include <condition_variable>
#include <cstdarg>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <variant>

#include "cli/cli.h"
#include "gs/config/config.h"
#include "gs/sim/evaluation.h"
#include "gs/transport/participant.h"
#include "gs/transport/topics.h"
#include "control_gate.h"

namespace gs::node {

// Role ids in READY messages: scouts use their id (1..M).
constexpr uint16_t kRoleGuide = 0;
constexpr uint16_t kRoleProxy = 900;
constexpr uint16_t kRoleEnvServer = 901;

// Options every process takes: --config FILE --mode M [--p P] [--seed N]
// [--domain D] [--dds fastdds|cyclonedds].
struct Options {
  Config config;
  EvalMode mode = EvalMode::Crc;
  double p = 0;            // the channel's p (the mode may override it: norm runs at 0)
  uint64_t seed = 1;       // the run's evaluation seed (worlds and policies)
  int domain = 0;
  std::string vendor;
};
std::set<std::string> option_names(std::set<std::string> own);  // own plus the common ones
// The common options as --help lists them.
extern const char* const kCommonUsage;
Options parse_options(const cli::Args& args);

// printf-style lines on stdout, line-buffered, prefixed "[name] ".
void init_log(const std::string& name);
void log(const char* format, ...) __attribute__((format(printf, 1, 2)));

// Blocks SIGINT and SIGTERM in this thread (call before creating a participant:
// DDS threads inherit the mask) and starts a thread that waits for them and then
// calls on_signal once.
void handle_termination(std::function<void()> on_signal);

// Everything a process receives, in arrival order.
using Event = std::variant<wire::LinkFrame, wire::WorldState, wire::ScoutAction, wire::CopyAdjust,
                           wire::EpisodeControl, wire::ChannelControl, RefusedControl>;

// Until dispatch() is called, events queue for pop(). After it, each event is
// handled at once on the DDS thread that delivers it, one at a time: a step then
// costs no hand-over to another thread at any hop (a futex wake and a context
// switch each, which on two cores dominate the loop).
class Inbox {
 public:
  void push(Event e);
  // Waits until an event arrives (true), the deadline passes or the inbox closes (false).
  bool pop(Event& out, std::chrono::steady_clock::time_point deadline);
  // From now on events go to handler (those queued first). Handlers run one at a
  // time, under the inbox's lock; a handler may write to DDS.
  void dispatch(std::function<void(Event&)> handler);
  // Runs f under the same lock, between handlers (timers, final reports).
  void locked(const std::function<void()>& f);
  void close();
  bool closed() const;
  // The main thread's loop in dispatch mode: calls on_tick (under the lock) every
  // tick until the inbox closes (a signal, or a handler saying the run is over).
  void wait_closed(std::chrono::milliseconds tick, const std::function<void()>& on_tick);

  // A subscription whose samples land here.
  template <class T>
  std::unique_ptr<transport::Subscription> subscribe(transport::Participant& p, const std::string& topic,
                                                     const transport::TopicQos& qos) {
    return p.subscribe<T>(topic, qos, [this](const T& s) { push(s); });
  }
  // Episode control through a ControlGate: what it refuses arrives as RefusedControl.
  std::unique_ptr<transport::Subscription> subscribe_control(transport::Participant& p);

 private:
  // Recursive: a write inside a handler may deliver to a reader of this very
  // process synchronously, on the same thread.
  mutable std::recursive_mutex mutex_;
  std::condition_variable_any ready_;
  std::deque<Event> events_;
  std::function<void(Event&)> handler_;
  bool closed_ = false;
};

// Waits until every check() is true (matching at this end), polling; false on
// timeout or when `stop` closes. Logs what it still waits for every second.
bool wait_until(const std::function<bool()>& matched, const std::function<std::string()>& waiting_for,
                std::chrono::milliseconds timeout, const Inbox& stop);

// A READY message for this role.
wire::EpisodeControl ready(uint16_t role);

}  // namespace gs::node
