#pragma once
// What the node tests share: a fake Context (a settable clock, every write with its
// port and a copy of its sample, the log, the exit code, the ports no longer read),
// the shipped FindingTreat config and model, and a Wiring that routes each write to
// the nodes whose in-port has its topic (the four processes by hand, no DDS).
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/config/config.h"
#include "gs/sim/modes.h"
#include "link_wire.h"
#include "gs/world/world.h"
#include "machine.h"

namespace gs::nodetest {

using namespace std::chrono_literals;
using node::Time;

struct Written {
  int port = 0;
  std::string topic;
  wire::Sample sample;
};

class FakeContext : public node::Context {
 public:
  explicit FakeContext(const node::Ports& ports) : ports_(&ports) {}

  Time now() const override { return now_; }
  void set_now(Time t) { now_ = t; }

  void write_sample(int port, transport::WireType type, const void* sample) override {
    if (port < 0 || port >= static_cast<int>(ports_->out.size())) {
      ADD_FAILURE() << "a write on out-port " << port << ", which the node does not have";
      return;
    }
    const node::Port& p = ports_->out[static_cast<size_t>(port)];
    EXPECT_EQ(type, p.type) << "a write of another type on " << p.topic;
    transport::with_wire_type(type, [&](auto* typed) {
      using T = std::remove_pointer_t<decltype(typed)>;
      writes.push_back({port, p.topic, wire::Sample(*static_cast<const T*>(sample))});
    });
  }
  void log_line(const std::string& line) override { logs.push_back(line); }
  void stop_reading(int in_port) override { stopped.insert(in_port); }
  void finish(int exit_code) override {
    if (!exit_code_) exit_code_ = exit_code;
  }

  // The samples of type T written on `port`, in order.
  template <class T>
  std::vector<T> on(int port) const {
    std::vector<T> out;
    for (const Written& w : writes)
      if (w.port == port) out.push_back(std::get<T>(w.sample));
    return out;
  }
  // The one sample written since the last clear(); fails the test otherwise.
  template <class T>
  T only(int port) const {
    const std::vector<T> all = on<T>(port);
    EXPECT_EQ(all.size(), 1u) << "writes on " << ports_->out[static_cast<size_t>(port)].topic;
    return all.empty() ? T{} : all.front();
  }
  bool logged(const std::string& part) const {
    for (const std::string& l : logs)
      if (l.find(part) != std::string::npos) return true;
    return false;
  }
  void clear() {
    writes.clear();
    logs.clear();
  }
  std::optional<int> exit_code() const { return exit_code_; }

  std::vector<Written> writes;
  std::vector<std::string> logs;
  std::set<int> stopped;

 private:
  const node::Ports* ports_;
  Time now_{};
  std::optional<int> exit_code_;
};

// A node with its context: samples in, timers fired at their time.
template <class N>
struct Driven {
  template <class... A>
  explicit Driven(A&&... args) : node(std::forward<A>(args)...), cx(node.ports()) {}
  template <class T>
  void give(int port, const T& sample, transport::SampleOrigin from = {1}) {
    node.on_sample(port, node::SampleView(sample), from, cx);
  }
  // Moves the clock to the node's timer and fires it; false when none is set.
  bool fire() {
    const std::optional<Time> at = node.next_timer();
    if (!at) return false;
    cx.set_now(std::max(cx.now(), *at));
    node.on_timer(cx);
    return true;
  }
  N node;
  FakeContext cx;
};

// The shipped FindingTreat config and its trained model (2 scouts, crc8, adaptive V 5..10).
inline const Config& shipped_config() {
  static const Config c = load_config(std::string(GS_SOURCE_DIR) + "/models/finding_treat/config.yaml");
  return c;
}
inline const std::vector<std::shared_ptr<const QNetwork>>& shipped_nets() {
  static const auto nets = load_model(shipped_config().model_dir, shipped_config().world.scouts);
  return nets;
}

// The state the env server publishes for `world` (its wire form).
inline wire::WorldState state_of(const World& world, uint32_t episode, uint32_t step, int reward) {
  Fields f;
  world.observe(f);
  return {episode, step, reward, static_cast<uint8_t>(world.items_in_play()), std::vector<uint8_t>(f.begin(), f.end())};
}

// The guide's end of a mode's link as gs-eval builds it: the frame a state must become
// (the guide node's oracle, and the frames a scout node is fed).
struct ReferenceGuide {
  explicit ReferenceGuide(EvalMode mode = EvalMode::Crc, double p = 0.1)
      : link(link_for_mode(mode, shipped_config().world, shipped_config().link, p)),
        guide(make_encoder(link), link.copies->clone()) {}
  wire::LinkFrame frame(const wire::WorldState& s) {
    if (s.step == 0) guide.begin_episode();
    const Fields f(s.fields.begin(), s.fields.end());
    wire::LinkFrame out;
    pack_copies(guide.frames({f, s.reward, s.items_in_play}), guide.copies(), out);
    out.episode = s.episode;
    out.step = s.step;
    return out;
  }
  ModeLink link;
  Guide guide;
};

inline wire::EpisodeControl control(wire::ControlKind kind, uint16_t sender, uint32_t episode = 0, uint64_t seed = 0) {
  wire::EpisodeControl c;
  c.kind = static_cast<uint8_t>(kind);
  c.sender = sender;
  c.episode = episode;
  c.seed = seed;
  return c;
}

// Nodes wired by topic, as DDS would: each write goes, in order, to every in-port
// (of any node, the writer's own included, unless it stopped reading it) with the
// write's topic; a node's writer is its own SampleOrigin. When nothing is in flight
// the clock moves to the earliest timer. Zero latency: a lockstep run never waits.
class Wiring {
 public:
  void add(node::Node& n) {
    nodes_.push_back({&n, std::make_unique<FakeContext>(n.ports())});
  }
  FakeContext& cx(size_t i) { return *nodes_[i].cx; }
  void start() {
    for (size_t i = 0; i < nodes_.size(); ++i) {
      nodes_[i].node->start(*nodes_[i].cx);
      route(i);
    }
  }
  // Delivers until `done` holds or nothing is left (then timers); false when the run stalled.
  template <class Done>
  bool run(Done&& done, long max_events = 10000000) {
    for (long n = 0; n < max_events; ++n) {
      if (done()) return true;
      if (!queue_.empty()) {
        deliver_front();
        continue;
      }
      if (!fire_earliest()) return false;
    }
    return false;
  }
  void stop(size_t i) {
    nodes_[i].node->stop(*nodes_[i].cx);
    route(i);
  }
  std::vector<Written> delivered;  // everything written, in delivery order

 private:
  struct Entry {
    node::Node* node;
    std::unique_ptr<FakeContext> cx;
    size_t routed = 0;  // writes already queued
  };
  struct InFlight {
    size_t from;
    Written w;
  };
  void route(size_t i) {
    Entry& e = nodes_[i];
    for (; e.routed < e.cx->writes.size(); ++e.routed) queue_.push_back({i, e.cx->writes[e.routed]});
  }
  void deliver_front() {
    const InFlight f = queue_.front();
    queue_.pop_front();
    delivered.push_back(f.w);
    const auto type = static_cast<transport::WireType>(f.w.sample.index());
    for (size_t i = 0; i < nodes_.size(); ++i) {
      Entry& e = nodes_[i];
      if (e.cx->exit_code()) continue;
      const auto& in = e.node->ports().in;
      for (size_t p = 0; p < in.size(); ++p) {
        if (in[p].topic != f.w.topic || e.cx->stopped.count(static_cast<int>(p))) continue;
        EXPECT_EQ(in[p].type, type) << f.w.topic;
        std::visit([&](const auto& s) { e.node->on_sample(static_cast<int>(p), node::SampleView(s), {f.from + 1}, *e.cx); },
                   f.w.sample);
        route(i);
      }
    }
  }
  bool fire_earliest() {
    std::optional<size_t> next;
    Time at{};
    for (size_t i = 0; i < nodes_.size(); ++i) {
      if (nodes_[i].cx->exit_code()) continue;
      const auto t = nodes_[i].node->next_timer();
      if (t && (!next || *t < at)) next = i, at = *t;
    }
    if (!next) return false;
    for (auto& e : nodes_) e.cx->set_now(std::max(e.cx->now(), at));
    nodes_[*next].node->on_timer(*nodes_[*next].cx);
    route(*next);
    return true;
  }
  std::vector<Entry> nodes_;
  std::deque<InFlight> queue_;
};

}  // namespace gs::nodetest
