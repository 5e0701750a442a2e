#pragma once
// One schedule of a whole run in one process: every node (env server, guide, proxy,
// scouts) on a simulated clock and network, seeded. The network gives each topic
// its QoS's guarantees and no more: a reliable topic keeps each writer's order to
// each reader but may delay; best effort may also drop; transient local hands a
// (re)started reader the writers' last samples. On top, the schedule's fault. After
// every event the invariants are checked (simulate/invariants.h); the first broken
// one ends the schedule with a failure that names its seed.
#include <cstdio>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "episode_store.h"
#include "guide_node.h"
#include "invariants.h"
#include "machine.h"
#include "proxy_node.h"
#include "reference.h"
#include "gs/base/rng.h"

namespace gs::simulate {

struct Outcome {
  bool ok = true;
  std::string failure;  // the broken invariant, at which event and time
  long events = 0;
  Time end{};
  uint64_t trace_digest = 0;  // every event folded in: the same seed gives the same digest
  std::vector<EpisodeRecord> episodes;
  std::string fault;  // what the fault did ("crash guide at event 412, restart at 1.53 s")
};

// The env server's journal in memory; forget_last is the JournalLoss fault.
class SimulatedJournal : public MemoryEpisodeStore {
 public:
  void forget_last();
};

class Simulation {
 public:
  // trace: where --trace prints each event and each node's log lines (null: nowhere).
  Simulation(const RunSpec& run, const std::vector<ReferenceEpisode>& reference, uint64_t seed, Fault fault,
             std::FILE* trace);
  ~Simulation();
  Outcome run();

 private:
  struct Event;
  struct Member;
  class MemberContext;
  struct Later {
    bool operator()(const Event* a, const Event* b) const;
  };

  void build_members();
  std::unique_ptr<node::Node> make_node(int member);
  void plan_fault();
  void push(std::unique_ptr<Event> e);
  void handle(Event& e);
  void deliver(Event& e);
  void start(int member);
  bool crash(int member);  // false when the node is already gone or finished
  void after_handler(int member);
  void arm_timer(int member);
  void route(int member, int out_port, const wire::Sample& sample);
  void send(int to, int port, const std::shared_ptr<const wire::Sample>& sample, uint64_t writer, bool reliable);
  Time delay(bool reliable);
  bool paused(int member, Time at) const;
  void trace(const char* format, ...) __attribute__((format(printf, 2, 3)));
  std::string name(int member) const;

  const RunSpec& run_;
  const std::vector<ReferenceEpisode>& reference_;
  uint64_t seed_;
  Fault fault_;
  std::FILE* trace_;
  Rng rng_;
  SimulatedJournal store_;  // the env server's journal: it outlives a crash
  std::unique_ptr<node::ChannelMemory> channel_memory_;  // the proxy's --channel-state
  std::unique_ptr<node::CopiesMemory> copies_memory_;    // the guide's --copies-state
  Invariants invariants_;
  std::vector<std::unique_ptr<Member>> members_;
  std::priority_queue<Event*, std::vector<Event*>, Later> queue_;
  uint64_t next_seq_ = 0, next_writer_ = 1;
  Time now_{};
  long events_ = 0;
  uint64_t digest_ = 0;
  // The fault's plan, drawn at the start.
  int victim_ = -1;
  long crash_at_event_ = -1;
  Time restart_after_{}, pause_from_{}, pause_until_{};
  std::string fault_note_;
  std::optional<Time> first_fault_;
};

}  // namespace gs::simulate
