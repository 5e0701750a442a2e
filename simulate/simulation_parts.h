#pragma once
// The simulation's own parts, shared by its source files: an event, a member (one
// node and what the network knows of it), and the context a node writes through.
#include <deque>
#include <map>

#include "simulation.h"

namespace gs::simulate {

struct Simulation::Event {
  enum Kind : uint8_t { Deliver, Timer, Start, Restart };  // a crash happens between events, not as one
  Time at{};
  uint64_t seq = 0;
  Kind kind = Deliver;
  int member = 0, incarnation = 0, port = 0;
  std::shared_ptr<const wire::Sample> sample;
  uint64_t writer = 0;
};


class Simulation::MemberContext : public node::Context {
 public:
  MemberContext(Simulation& sim, int member) : sim_(sim), member_(member) {}
  Time now() const override { return sim_.now_; }
  void write_sample(int port, transport::WireType type, const void* sample) override {
    transport::with_wire_type(type, [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      sim_.route(member_, port, wire::Sample(*static_cast<const T*>(sample)));
    });
  }
  void log_line(const std::string& line) override {
    sim_.digest_ = hash_combine(sim_.digest_, line.size());
    sim_.trace("    [%s] %s\n", sim_.name(member_).c_str(), line.c_str());
  }
  void finish(int exit_code) override {
    if (!finish_code) finish_code = exit_code;
  }
  void stop_reading(int in_port) override;

  std::optional<int> finish_code;

 private:
  Simulation& sim_;
  int member_;
};

struct Simulation::Member {
  std::string name;
  std::unique_ptr<node::Node> node;
  std::unique_ptr<MemberContext> cx;
  int incarnation = 0;
  bool alive = true, started = false, finished = false;
  std::vector<bool> reading;
  std::vector<uint64_t> writers;                                        // per out-port, this incarnation's
  std::vector<std::deque<std::shared_ptr<const wire::Sample>>> history;  // per out-port: transient local
  std::map<std::pair<uint64_t, int>, Time> last_delivery;               // (writer, in-port): keeps its order
  std::optional<Time> armed;                                            // the timer event in the queue
  std::optional<std::pair<uint32_t, uint32_t>> last_frame;              // a scout's: the last frame it got
};

}  // namespace gs::simulate
