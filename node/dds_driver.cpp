// run_on_dds: a node's ports as DDS writers and readers, and its events in order.
// Samples are handed to the node at once on the DDS thread that delivers them, one
// at a time under one lock: a step then costs no hand-over to another thread at
// any hop (a futex wake and a context switch each, which on two cores dominate the
// loop). A write inside a handler may deliver to a reader of this very process on
// the same thread; that sample waits until the handler returns, so a node never
// sees an event while it handles another. A write on a topic the node also reads
// (the control topic) would deliver into that reader, whose listener may be the one
// running, or waiting for the lock: the vendor then waits for it, and it for us. So
// such writes go out from the main thread, outside the lock.
//
// The main thread sleeps until the node's next timer and is woken only when it must
// act sooner: a handler that sets an earlier timer, a looped write, a stopped reader,
// the end, a signal. No polling: an idle process does not wake.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <sstream>
#include <thread>

#include "gs/record/tap.h"
#include "process.h"

namespace gs::node {

namespace {

using Clock = std::chrono::steady_clock;

struct OutEnd {
  std::function<void(const void*)> write;
  std::function<int()> matched;
};

class DdsDriver : public Context {
 public:
  DdsDriver(Node& node, transport::Participant& dds, const std::string& tap) : node_(node) {
    if (!tap.empty()) tap_ = std::make_unique<record::TapWriter>(tap);
    for (const Port& port : node.ports().out) outs_.push_back(open_writer(dds, port, tap_.get()));
    // Before any reader opens: a transient-local sample may be delivered as it does.
    reading_.assign(node.ports().in.size(), true);
    for (size_t i = 0; i < node.ports().in.size(); ++i) {
      auto reader = open_reader(dds, static_cast<int>(i));
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      ins_.push_back(std::move(reader));
    }
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    find_loops();
  }

  std::optional<int> run(std::chrono::seconds match_timeout) {
    if (!wait_for_peers(match_timeout)) return signalled() ? std::nullopt : std::optional<int>(3);
    // Registered and removed outside the lock: the signal thread takes it to wake us.
    wake_on_signal([this] {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      wake_.notify_all();
    });
    struct Unregister {
      ~Unregister() { wake_on_signal({}); }
    } unregister;
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      handle([&] { node_.start(*this); });
      started_ = true;
      drain();
    }
    tick_until_done();
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      done_ = true;  // samples that still come are not handled
      node_.stop(*this);
    }
    flush_deferred();  // its last words
    return exit_code_;
  }

  Time now() const override { return Clock::now().time_since_epoch(); }
  void write_sample(int port, transport::WireType type, const void* sample) override {
    if (!looped(port)) return outs_.at(static_cast<size_t>(port)).write(sample);
    transport::with_wire_type(type, [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      deferred_.push_back({port, *static_cast<const T*>(sample), {}});
    });
    wake_.notify_all();
  }
  void stop_reading(int in_port) override {
    reading_.at(static_cast<size_t>(in_port)) = false;
    wake_.notify_all();
  }
  void log_line(const std::string& line) override { gs::node::log("%s", line.c_str()); }
  void finish(int exit_code) override {
    if (!exit_code_) exit_code_ = exit_code;
    wake_.notify_all();
  }

 private:
  struct Pending {
    int port;
    wire::Sample sample;
    transport::SampleOrigin from;
  };

  static OutEnd open_writer(transport::Participant& dds, const Port& port, record::TapWriter* tap) {
    OutEnd end;
    transport::with_wire_type(port.type, [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      auto w = std::make_shared<transport::Writer<T>>(dds.writer<T>(port.topic, port.qos));
      // Stamped before it goes: a reader may answer before write() returns, and the
      // answer must not come first in the recording.
      end.write = [w, tap, topic = port.topic, type = port.type](const void* s) {
        if (tap) tap->add(topic, type, s);
        w->write(*static_cast<const T*>(s));
      };
      end.matched = [w] { return w->matched(); };
    });
    return end;
  }

  std::unique_ptr<transport::Subscription> open_reader(transport::Participant& dds, int index) {
    const Port& port = node_.ports().in[static_cast<size_t>(index)];
    std::unique_ptr<transport::Subscription> sub;
    transport::with_wire_type(port.type, [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      record::TapWriter* tap = port.tap_reads ? tap_.get() : nullptr;
      sub = dds.subscribe_with_origin<T>(port.topic, port.qos,
                                         [this, index, tap, &port](const T& s, const transport::SampleOrigin& o) {
                                           if (tap) tap->add(port.topic, port.type, &s);
                                           deliver(index, s, o);
                                         });
    });
    return sub;
  }

  template <class T>
  void deliver(int port, const T& sample, const transport::SampleOrigin& from) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (done_ || exit_code_ || !reading_[static_cast<size_t>(port)]) return;
    if (!started_ || in_handler_) {
      pending_.push_back({port, sample, from});
      return;
    }
    handle([&] { node_.on_sample(port, SampleView(sample), from, *this); });
    drain();
    wake_if_due_sooner();
  }

  // Under the lock, after a handler on a DDS thread: the main thread is woken when the
  // node's next timer now comes before the one it sleeps until.
  void wake_if_due_sooner() {
    if (const auto due = node_.next_timer(); due && *due < waiting_until_) wake_.notify_all();
  }

  bool looped(int port) const { return looped_[static_cast<size_t>(port)]; }
  // Which out-ports' topics an open reader of this node reads (again when one closes).
  void find_loops() {
    looped_.assign(outs_.size(), false);
    for (size_t o = 0; o < outs_.size(); ++o)
      for (size_t i = 0; i < ins_.size(); ++i)
        if (ins_[i] && node_.ports().in[i].topic == node_.ports().out[o].topic) looped_[o] = true;
  }

  // Under the lock: the samples that waited for start, or for a handler to return.
  void drain() {
    while (!pending_.empty() && !exit_code_) {
      const Pending p = std::move(pending_.front());
      pending_.pop_front();
      if (!reading_[static_cast<size_t>(p.port)]) continue;
      std::visit([&](const auto& s) { handle([&] { node_.on_sample(p.port, SampleView(s), p.from, *this); }); },
                 p.sample);
    }
  }

  // A handler that throws ends the process with status 1, its reason logged.
  template <class F>
  void handle(F&& f) {
    in_handler_ = true;
    try {
      f();
    } catch (const std::exception& e) {
      log("error: %s", e.what());
      finish(1);
    }
    in_handler_ = false;
  }

  bool peers_matched(std::string& waiting) const {
    std::ostringstream w;
    bool all = true;
    auto check = [&](const Port& port, int matched) {
      if (matched >= port.peers) return;
      all = false;
      w << (w.tellp() > 0 ? ", " : "") << port.peer_name << " " << matched << "/" << port.peers << " on " << port.topic;
    };
    for (size_t i = 0; i < outs_.size(); ++i) check(node_.ports().out[i], outs_[i].matched());
    for (size_t i = 0; i < ins_.size(); ++i) check(node_.ports().in[i], ins_[i]->matched());
    waiting = w.str();
    return all;
  }

  bool wait_for_peers(std::chrono::seconds timeout) {
    const auto start = Clock::now();
    auto last_log = start;
    std::string waiting;
    while (!peers_matched(waiting)) {
      const auto now = Clock::now();
      if (signalled() || now - start > timeout) {
        if (!signalled()) log("gave up after %lld s waiting for %s", static_cast<long long>(timeout.count()), waiting.c_str());
        return false;
      }
      if (now - last_log > std::chrono::seconds(1)) {
        log("waiting for %s", waiting.c_str());
        last_log = now;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  // The main thread: the node's timers, the readers it stopped and its looped
  // writes, until it finishes or a signal. With no timer set it sleeps at most 1 s.
  void tick_until_done() {
    std::unique_lock<std::recursive_mutex> lock(mutex_);
    while (!signalled()) {
      if (deferred_.empty() && !stopped_reader() && !exit_code_) {
        const auto timer = node_.next_timer();
        waiting_until_ = timer ? *timer : now() + std::chrono::seconds(1);
        wake_.wait_for(lock, std::max(waiting_until_ - now(), Time::zero()));
        waiting_until_ = Time::min();  // awake: it reads next_timer() again before it sleeps
      }
      lock.unlock();
      close_stopped_readers();
      flush_deferred();
      lock.lock();
      if (exit_code_) break;
      if (const auto due = node_.next_timer(); due && *due <= now()) {
        handle([&] { node_.on_timer(*this); });
        drain();
      }
    }
  }

  bool stopped_reader() const {
    for (size_t i = 0; i < ins_.size(); ++i)
      if (ins_[i] && !reading_[i]) return true;
    return false;
  }

  // Outside the lock: deleting a reader waits for its listener, which may wait for the lock.
  void close_stopped_readers() {
    std::vector<std::unique_ptr<transport::Subscription>> closing;
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      for (size_t i = 0; i < ins_.size(); ++i)
        if (ins_[i] && !reading_[i]) closing.push_back(std::move(ins_[i]));
    }
    if (closing.empty()) return;
    closing.clear();
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    find_loops();  // only now: until the reader is gone, a write to its topic must wait
  }

  // Outside the lock, in order; a reader of this process gets them as any sample.
  void flush_deferred() {
    std::deque<Pending> out;
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      out.swap(deferred_);
    }
    for (const Pending& w : out)
      std::visit([&](const auto& s) { outs_.at(static_cast<size_t>(w.port)).write(&s); }, w.sample);
  }

  Node& node_;
  std::unique_ptr<record::TapWriter> tap_;  // first in, last out: every writer and reader uses it
  std::recursive_mutex mutex_;
  std::condition_variable_any wake_;
  std::deque<Pending> pending_;   // samples in, waiting for start or for a handler to return
  std::deque<Pending> deferred_;  // looped writes, for the main thread
  std::vector<bool> reading_;     // per in-port: samples are still handled
  std::vector<bool> looped_;      // per out-port: an open reader here reads its topic
  bool started_ = false, in_handler_ = false, done_ = false;
  Time waiting_until_ = Time::min();  // what the main thread sleeps until; min while it is awake
  std::optional<int> exit_code_;
  std::vector<OutEnd> outs_;
  // Last, so the readers go first: no callback runs into a driver half destroyed.
  std::vector<std::unique_ptr<transport::Subscription>> ins_;
};

}  // namespace

std::optional<int> run_on_dds(Node& node, transport::Participant& dds, const std::string& tap,
                              std::chrono::seconds match_timeout) {
  DdsDriver driver(node, dds, tap);
  return driver.run(match_timeout);
}

}  // namespace gs::node
