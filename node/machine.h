#pragma once
// A process's logic as a state machine with no DDS in it: samples and timer ticks
// in, samples out. The same node runs under the DDS driver (node/process.h, one per
// process) and under the deterministic simulator (simulate/), which is how its
// schedules are explored; it never reads a clock or touches the transport itself.
#include <chrono>
#include <cstdarg>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "gs/transport/participant.h"
#include "gs/transport/topics.h"
#include "gs/transport/wire.h"
#include "gs/transport/wire_types.h"

namespace gs::node {

// Time as the driver keeps it: steady time in a process, simulated time in a simulation.
using Time = std::chrono::nanoseconds;

// A received sample, borrowed for the handler's duration: the driver's own copy
// (DDS's, or the simulator's queue), never copied again on the way in.
class SampleView {
 public:
  template <class T>
  SampleView(const T& sample) : type_(transport::WireTypeOf<T>::value), sample_(&sample) {}  // NOLINT: a view of any wire type
  SampleView(transport::WireType type, const void* sample) : type_(type), sample_(sample) {}
  transport::WireType type() const { return type_; }
  const void* raw() const { return sample_; }
  // Throws std::logic_error when the sample is of another type (a port wired wrong).
  template <class T>
  const T& as() const {
    if (type_ != transport::WireTypeOf<T>::value) throw std::logic_error("a sample read as a type it is not");
    return *static_cast<const T*>(sample_);
  }

 private:
  transport::WireType type_;
  const void* sample_;
};

// A topic a node reads or writes. `peers`: how many remote ends must match before the
// node starts (a DDS driver waits for them; a simulation connects them at once).
struct Port {
  std::string topic;
  transport::WireType type{};
  transport::TopicQos qos;
  int peers = 0;
  std::string peer_name;  // whom those peers are, for "waiting for ..." lines
  // Recording (--tap): every process records what it writes; an in-port marked so
  // also records what it receives (a topic no process of the run writes: gsctl's).
  bool tap_reads = false;
};
struct Ports {
  std::vector<Port> in, out;
};

// What a node may do while it handles an event. Writes go out in call order.
class Context {
 public:
  virtual ~Context() = default;
  virtual Time now() const = 0;
  // The sample's type must be the port's.
  template <class T>
  void write(int out_port, const T& sample) {
    write_sample(out_port, transport::WireTypeOf<T>::value, &sample);
  }
  // sample: the wire struct of `type` (no copy is made on the way to DDS).
  virtual void write_sample(int out_port, transport::WireType type, const void* sample) = 0;
  virtual void log_line(const std::string& line) = 0;
  // No more samples on this in-port (the env server, once every process is READY,
  // stops reading the control topic it then writes).
  virtual void stop_reading(int in_port) = 0;
  // The node is done (SHUTDOWN, its run is over, it gave up): the driver stops it.
  virtual void finish(int exit_code) = 0;
  void log(const char* format, ...) __attribute__((format(printf, 2, 3)));
};

class Node {
 public:
  virtual ~Node() = default;
  virtual const Ports& ports() const = 0;
  // Every port has its peers: the node may speak.
  virtual void start(Context& cx) = 0;
  // A sample on in-port `port`, from the writer `from`.
  virtual void on_sample(int port, SampleView sample, const transport::SampleOrigin& from, Context& cx) = 0;
  // When the node next wants on_timer (nullopt: no timer set). Asked after each event.
  virtual std::optional<Time> next_timer() const = 0;
  virtual void on_timer(Context& cx) = 0;
  // The process is stopping (finish, a signal): last words and the final report.
  virtual void stop(Context& cx) = 0;
};

}  // namespace gs::node
