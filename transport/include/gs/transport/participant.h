#pragma once
// The transport seam: a DDS participant with typed writers and callback readers,
// and nothing vendor-specific. One backend per vendor (Fast DDS, Cyclone DDS) is
// built into every binary; the vendor is picked per process at start, as ROS 2
// picks its RMW implementation.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gs/transport/wire.h"
#include "gs/transport/wire_types.h"  // WireType, WireTypeOf, wire::Sample, with_wire_type

namespace gs::transport {

// Which writer a received sample came from: the vendor's handle of that remote writer,
// the same for all of its samples on this reader (not comparable across readers or
// processes). Enough to tell a peer's samples from an outsider's on one topic.
struct SampleOrigin {
  uint64_t writer = 0;
  friend bool operator==(SampleOrigin a, SampleOrigin b) { return a.writer == b.writer; }
  friend bool operator!=(SampleOrigin a, SampleOrigin b) { return a.writer != b.writer; }
};
using RawCallback = std::function<void(const void* sample, const SampleOrigin& origin)>;

// What a participant's discovery knows of the domain (the DCPS built-in topics): the
// other participants, and every writer and reader on each topic, the vendors' own
// names for things. gsctl ls prints it.
struct DiscoveredParticipant {
  std::string guid;  // its GUID prefix, hex
  std::string name;  // its QoS name: "PROGRAM pid N" for guidescout's processes
};
struct DiscoveredEndpoint {
  std::string participant;  // the GUID prefix of the participant it belongs to, hex
  std::string topic, type;
  bool writer = false;      // else a reader
};
struct Discovery {
  std::vector<DiscoveredParticipant> participants;
  std::vector<DiscoveredEndpoint> endpoints;
};
// The name this process gives its participants: "PROGRAM pid N".
std::string participant_name();
// Hex of n bytes, as GUIDs are shown.
std::string hex_bytes(const uint8_t* bytes, size_t n);

struct TopicQos {
  bool reliable = true;
  bool transient_local = false;  // late joiners get the last `depth` samples
  int depth = 64;                // KEEP_LAST depth (writer history and reader queue)
};

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  virtual void write(const void* sample) = 0;  // the wire struct of the writer's type
  virtual int matched() const = 0;             // matched remote readers
};

class Subscription {
 public:
  virtual ~Subscription() = default;
  virtual int matched() const = 0;  // matched remote writers
};

template <class T>
class Writer {
 public:
  explicit Writer(std::unique_ptr<RawWriter> raw) : raw_(std::move(raw)) {}
  void write(const T& sample) { raw_->write(&sample); }
  int matched() const { return raw_->matched(); }

 private:
  std::unique_ptr<RawWriter> raw_;
};

class Participant {
 public:
  virtual ~Participant() = default;
  virtual const char* vendor() const = 0;  // "fastdds" or "cyclonedds"
  // What discovery has found so far (not this participant itself).
  virtual Discovery discovered() = 0;

  template <class T>
  Writer<T> writer(const std::string& topic, const TopicQos& qos) {
    return Writer<T>(make_writer(WireTypeOf<T>::value, topic, qos));
  }

  // on_sample runs on a DDS thread, once per sample, in arrival order per writer.
  // Samples that violate the IDL's bounds never reach it (the backend counts them).
  template <class T>
  std::unique_ptr<Subscription> subscribe(const std::string& topic, const TopicQos& qos,
                                          std::function<void(const T&)> on_sample) {
    return make_reader(WireTypeOf<T>::value, topic, qos,
                       [f = std::move(on_sample)](const void* s, const SampleOrigin&) { f(*static_cast<const T*>(s)); });
  }
  // The same, with the writer each sample came from.
  template <class T>
  std::unique_ptr<Subscription> subscribe_with_origin(const std::string& topic, const TopicQos& qos,
                                                      std::function<void(const T&, const SampleOrigin&)> on_sample) {
    return make_reader(WireTypeOf<T>::value, topic, qos, [f = std::move(on_sample)](const void* s, const SampleOrigin& o) {
      f(*static_cast<const T*>(s), o);
    });
  }

 protected:
  virtual std::unique_ptr<RawWriter> make_writer(WireType type, const std::string& topic, const TopicQos& qos) = 0;
  virtual std::unique_ptr<Subscription> make_reader(WireType type, const std::string& topic, const TopicQos& qos,
                                                    RawCallback on_sample) = 0;
};

// "fastdds" or "cyclonedds"; throws std::invalid_argument naming the valid ones.
std::unique_ptr<Participant> open_participant(const std::string& vendor, int domain);

// The vendor a process runs: the --dds flag if given, else $GS_DDS, else cyclonedds.
// Throws std::invalid_argument for an unknown name (saying where it came from).
std::string choose_vendor(const std::optional<std::string>& flag);

}  // namespace gs::transport
