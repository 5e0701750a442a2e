// The event loop: pop the earliest event, hand it to its node, check the invariants.
#include <chrono>

#include "simulation_parts.h"

namespace gs::simulate {

void Simulation::push(std::unique_ptr<Event> e) {
  e->seq = next_seq_++;
  if (e->kind != Event::Restart)  // a restart makes a new incarnation; the rest are for the current one
    e->incarnation = members_[static_cast<size_t>(e->member)]->incarnation;
  queue_.push(e.release());
}

bool Simulation::paused(int member, Time at) const {
  return member == victim_ && fault_ == Fault::Pause && at >= pause_from_ && at < pause_until_;
}

Outcome Simulation::run() {
  Outcome out;
  std::optional<Time> env_done;
  while (!queue_.empty()) {
    std::unique_ptr<Event> e(queue_.top());
    queue_.pop();
    now_ = e->at;
    if (paused(e->member, e->at)) {  // a stalled process: its events wait, in order
      Member& m = *members_[static_cast<size_t>(e->member)];
      if (e->kind == Event::Timer && m.armed == e->at) m.armed = pause_until_;
      e->at = pause_until_;
      push(std::move(e));
      continue;
    }
    ++events_;
    digest_ = hash_combine(hash_combine(digest_, static_cast<uint64_t>(now_.count())),
                           static_cast<uint64_t>(e->kind) << 16 | static_cast<uint64_t>(e->member) << 8 |
                               static_cast<uint64_t>(e->port));
    handle(*e);
    if (fault_ == Fault::Crash && events_ == crash_at_event_) crash(victim_);
    if (fault_ == Fault::JournalLoss && events_ >= crash_at_event_ && !store_.records().empty() && !first_fault_ &&
        crash(victim_))
      store_.forget_last();
    if (std::string bad = invariants_.after_event(store_.records(), now_, first_fault_); !bad.empty()) {
      out.ok = false;
      out.failure = "event " + std::to_string(events_) + " at " + std::to_string(seconds_of(now_)) + " s: " + bad;
      break;
    }
    if (!env_done && members_[0]->finished) env_done = now_;
    if (env_done && now_ - *env_done > kProgressBound) break;  // the rest never stopped: at_end says who
  }
  if (out.ok) {
    std::vector<std::string> unfinished;
    for (const auto& m : members_)
      if (m->alive && !m->finished) unfinished.push_back(m->name);
    out.failure = invariants_.at_end(store_.records(), unfinished);
    out.ok = out.failure.empty();
  }
  out.events = events_;
  out.end = now_;
  out.trace_digest = digest_;
  out.episodes = store_.records();
  out.fault = fault_note_;
  trace("end at %.6f s after %ld events: %s\n", seconds_of(now_), events_, out.ok ? "every invariant held" : out.failure.c_str());
  return out;
}

void Simulation::handle(Event& e) {
  Member& m = *members_[static_cast<size_t>(e.member)];
  if (e.kind == Event::Restart) {
    trace("%.6f restart %s\n", seconds_of(now_), m.name.c_str());
    m.incarnation++;
    m.node = make_node(e.member);
    m.reading.assign(m.node->ports().in.size(), true);
    for (auto& w : m.writers) w = next_writer_++;
    m.alive = true;
    m.started = m.finished = false;
    m.cx->finish_code.reset();
    m.armed.reset();
    auto s = std::make_unique<Event>();
    s->kind = Event::Start;
    s->member = e.member;
    s->at = now_ + Time(static_cast<int64_t>(50 + rng_.uniform(250)) * 1000000);  // discovery
    return push(std::move(s));
  }
  if (e.incarnation != m.incarnation || !m.alive || m.finished) return;  // for a node that is gone
  if (e.kind == Event::Start) return start(e.member);
  if (e.kind == Event::Timer) {
    if (!m.started || !m.armed || *m.armed != e.at) return;  // re-armed since
    m.armed.reset();
    trace("%.6f timer %s\n", seconds_of(now_), m.name.c_str());
    m.node->on_timer(*m.cx);
    return after_handler(e.member);
  }
  deliver(e);
}

void Simulation::deliver(Event& e) {
  Member& m = *members_[static_cast<size_t>(e.member)];
  if (!m.started || !m.reading[static_cast<size_t>(e.port)]) return;  // not matched, or no longer read
  const node::Port& port = m.node->ports().in[static_cast<size_t>(e.port)];
  trace("%.6f %s -> %s (%s)\n", seconds_of(now_), port.topic.c_str(), m.name.c_str(),
        transport::wire_type_name(port.type));
  if (const auto* f = std::get_if<wire::LinkFrame>(e.sample.get()); f && e.member >= 3) m.last_frame = {{f->episode, f->step}};
  std::visit([&](const auto& s) { m.node->on_sample(e.port, node::SampleView(s), transport::SampleOrigin{e.writer}, *m.cx); },
             *e.sample);
  after_handler(e.member);
}

void Simulation::start(int member) {
  Member& m = *members_[static_cast<size_t>(member)];
  trace("%.6f start %s\n", seconds_of(now_), m.name.c_str());
  if (m.incarnation > 0) invariants_.fault_lasts(now_);  // a restart is over when the node is back
  m.started = true;
  m.node->start(*m.cx);
  // A transient-local reader gets each live writer's last samples on matching.
  const auto& ins = m.node->ports().in;
  for (size_t q = 0; q < ins.size(); ++q) {
    if (!ins[q].qos.transient_local) continue;
    for (size_t w = 0; w < members_.size(); ++w) {
      Member& writer = *members_[w];
      if (!writer.alive || static_cast<int>(w) == member) continue;
      const auto& outs = writer.node->ports().out;
      for (size_t p = 0; p < outs.size(); ++p)
        if (outs[p].topic == ins[q].topic)
          for (const auto& s : writer.history[p]) send(member, static_cast<int>(q), s, writer.writers[p], true);
    }
  }
  after_handler(member);
}

bool Simulation::crash(int member) {
  Member& m = *members_[static_cast<size_t>(member)];
  if (!m.alive || m.finished) return false;
  trace("%.6f crash %s\n", seconds_of(now_), m.name.c_str());
  if (!first_fault_) first_fault_ = now_;
  fault_note_ = "crash " + m.name + " at event " + std::to_string(events_) + " (" + std::to_string(seconds_of(now_)) +
                " s), restart " + std::to_string(seconds_of(restart_after_)) + " s later";
  m.alive = false;
  m.node.reset();
  for (auto& h : m.history) h.clear();  // its writers are gone
  m.last_delivery.clear();
  auto e = std::make_unique<Event>();
  e->kind = Event::Restart;
  e->member = member;
  e->at = now_ + restart_after_;
  push(std::move(e));
  return true;
}

// After a node handled an event: it may have finished, and it may want its timer.
void Simulation::after_handler(int member) {
  Member& m = *members_[static_cast<size_t>(member)];
  if (m.cx->finish_code && !m.finished) {
    m.finished = true;
    trace("%.6f %s finished (%d)\n", seconds_of(now_), m.name.c_str(), *m.cx->finish_code);
    m.node->stop(*m.cx);
    return;
  }
  arm_timer(member);
}

void Simulation::arm_timer(int member) {
  Member& m = *members_[static_cast<size_t>(member)];
  const auto at = m.node->next_timer();
  if (!at) return;
  const Time when = std::max(*at, now_);
  if (m.armed && *m.armed == when) return;
  m.armed = when;
  auto e = std::make_unique<Event>();
  e->kind = Event::Timer;
  e->member = member;
  e->at = when;
  push(std::move(e));
}

}  // namespace gs::simulate
