// The simulated network: who reads what a node writes, and when it arrives.
#include "simulation_parts.h"

namespace gs::simulate {

namespace {

Time micros(uint32_t n) { return Time(static_cast<int64_t>(n) * 1000); }

bool is_progress(int member, const wire::Sample& s) {
  if (member != 0) return false;
  if (std::holds_alternative<wire::WorldState>(s)) return true;
  const auto* c = std::get_if<wire::EpisodeControl>(&s);
  return c && wire::ends_episode(*c);
}

}  // namespace

void Simulation::route(int member, int out_port, const wire::Sample& sample) {
  Member& from = *members_[static_cast<size_t>(member)];
  const node::Port& port = from.node->ports().out.at(static_cast<size_t>(out_port));
  auto shared = std::make_shared<const wire::Sample>(sample);
  if (port.qos.transient_local) {
    auto& h = from.history[static_cast<size_t>(out_port)];
    h.push_back(shared);
    if (static_cast<int>(h.size()) > port.qos.depth) h.pop_front();
  }
  if (is_progress(member, sample)) invariants_.progressed(now_);
  if (const auto* a = std::get_if<wire::ScoutAction>(&sample)) {
    const auto step = std::make_pair(a->episode, a->step);
    if (from.last_frame != step) invariants_.acted_blind(now_, from.name);
  }
  const uint64_t writer = from.writers[static_cast<size_t>(out_port)];
  for (size_t j = 0; j < members_.size(); ++j) {
    Member& to = *members_[j];
    if (!to.alive || !to.started) continue;  // not matched: a volatile sample is not for it
    const auto& ins = to.node->ports().in;
    for (size_t q = 0; q < ins.size(); ++q)
      if (ins[q].topic == port.topic) send(static_cast<int>(j), static_cast<int>(q), shared, writer, port.qos.reliable);
  }
}

// Loopback latency as measured here (tens of microseconds), with a tail.
Time Simulation::delay(bool reliable) {
  Time d = micros(20 + rng_.uniform(200));
  if (rng_.uniform(10) == 0) d += micros(rng_.uniform(5000));
  if (fault_ == Fault::Spikes && reliable && rng_.uniform(50) == 0) {
    if (!first_fault_) first_fault_ = now_;
    fault_note_ = "late messages (up to 3 s)";
    d += micros(200000 + rng_.uniform(2800000));
    invariants_.fault_lasts(now_ + d);
  }
  return d;
}

void Simulation::send(int to, int port, const std::shared_ptr<const wire::Sample>& sample, uint64_t writer, bool reliable) {
  if (!reliable && rng_.uniform(20) == 0) return;  // best effort: lost
  Member& m = *members_[static_cast<size_t>(to)];
  Time& last = m.last_delivery[{writer, port}];
  const Time at = std::max(now_ + delay(reliable), last + Time(1));  // each writer's order, to each reader
  last = at;
  auto e = std::make_unique<Event>();
  e->kind = Event::Deliver;
  e->member = to;
  e->port = port;
  e->sample = sample;
  e->writer = writer;
  e->at = at;
  if (fault_ == Fault::Duplicates && reliable && rng_.uniform(30) == 0) {
    if (!first_fault_) first_fault_ = now_;
    fault_note_ = "samples delivered twice";
    auto again = std::make_unique<Event>(*e);
    again->at = at + micros(rng_.uniform(3000));
    last = std::max(last, again->at);
    invariants_.fault_lasts(again->at);
    push(std::move(again));
  }
  push(std::move(e));
}

}  // namespace gs::simulate
