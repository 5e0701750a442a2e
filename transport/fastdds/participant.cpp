// The Fast DDS 2.9 backend: one participant with one publisher and one subscriber,
// a DataWriter per Writer, a DataReader with a listener per Subscription. Types come
// from fastddsgen (gs::idl::*, without TypeObjects); gs::wire::* are converted to and
// from them field by field, by each type's field table.
//
// Ownership: the Participant, every Writer and every Subscription hold a shared_ptr to
// one FastDomain (the DomainParticipant, its publisher, subscriber and topics, and the
// factory). A Writer or Subscription deletes its own DataWriter/DataReader; the last
// owner to go deletes the DomainParticipant. So any destruction order is safe, and a
// Writer outliving its Participant still writes.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <cstring>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <stdexcept>

#include "backends.h"
#include "guidescoutPubSubTypes.h"  // fastddsgen's, from fastdds_gen/
#include "seam.h"

namespace gs::transport {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// ---- Conversion, generic over each type's field table (gs/transport/wire.h): the
// generated class has an accessor named as each field. ToVendor copies gs::wire ->
// gs::idl (and rejects what the IDL cannot carry), FromVendor the reverse; an
// overload per kind of field, and a field whose two sides differ in type matches none.

struct ToVendor {
  const std::string& topic;
  template <class F, class T> void operator()(const F&, const T& w, T& v) const { v = w; }
  template <class F> void operator()(const F& f, const std::vector<uint8_t>& w, std::vector<uint8_t>& v) const {
    seam::check_bound(topic, f.name, w.size(), f.bound);
    v = w;
  }
  template <class F, size_t N>
  void operator()(const F& f, const std::string& w, eprosima::fastrtps::fixed_string<N>& v) const {
    seam::check_bound(topic, f.name, w.size(), f.bound);  // fixed_string would truncate silently
    v = w;
  }
};

struct FromVendor {
  const std::string& topic;
  template <class F, class T> void operator()(const F&, T& w, const T& v) const { w = v; }
  template <class F> void operator()(const F& f, std::vector<uint8_t>& w, const std::vector<uint8_t>& v) const {
    seam::check_bound(topic, f.name, v.size(), f.bound);  // fastcdr does not check sequence bounds
    w = v;
  }
  template <class F, size_t N>
  void operator()(const F& f, std::string& w, const eprosima::fastrtps::fixed_string<N>& v) const {
    seam::check_bound(topic, f.name, v.size(), f.bound);
    w = v.to_string();
  }
};

// op(field, w's member, v's member) for each field; W is gs::wire::X or const gs::wire::X.
template <class W, class V, class Op> void fields(W& w, V& v, Op&& op) {
  wire::for_each_field<std::remove_const_t<W>>([&](const auto& f) { op(f, w.*f.member, f.named(v)); });
}

// ---- One wire type bound to its generated class and its TopicDataType, by name
// (gs::idl::X and gs::idl::XPubSubType), for every type of GS_WIRE_TYPES.

template <class Wire> struct Generated;
#define GS_FAST_GENERATED(T)                   \
  template <> struct Generated<wire::T> {      \
    using vendor_t = idl::T;                   \
    using pubsub_t = idl::T##PubSubType;       \
  };
GS_WIRE_TYPES(GS_FAST_GENERATED)
#undef GS_FAST_GENERATED

template <class Wire> struct Binding {
  using wire_t = Wire;
  using vendor_t = typename Generated<Wire>::vendor_t;
  using pubsub_t = typename Generated<Wire>::pubsub_t;
};

// ---- QoS, set explicitly on writers and readers alike (Fast's defaults differ:
// writers TRANSIENT_LOCAL, readers BEST_EFFORT). Resource limits follow the depth
// (one instance: the topics are unkeyed). Data sharing is off, so Fast-to-Fast goes
// over the XML profile's transports like everything else (no /dev/shm segments).
template <class Qos> void apply_qos(Qos& q, const TopicQos& t) {
  q.reliability().kind = t.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1, 0);  // as the Cyclone backend
  q.durability().kind = t.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = t.depth;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = t.depth;
  q.resource_limits().max_samples = t.depth;
  q.resource_limits().allocated_samples = t.depth;
  q.data_sharing().off();
}

// A reliable writer also heartbeats every 100 ms (as Cyclone does; Fast's default is
// 3 s): a Cyclone late joiner waits for a heartbeat before it asks for the history, and
// a sample lost just after matching is repaired only on the next one.
void apply_qos(dds::DataWriterQos& q, const TopicQos& t) {
  apply_qos<dds::DataWriterQos>(q, t);
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
}

// ---- Entities.

// What discovery reports, kept up to date from the participant's listener (Fast DDS
// has no readers on the built-in topics): participants and endpoints by GUID.
class DiscoveryLog final : public dds::DomainParticipantListener {
 public:
  Discovery snapshot() {
    std::lock_guard<std::mutex> lock(mutex_);
    Discovery out;
    for (const auto& [guid, p] : participants_) out.participants.push_back(p);
    for (const auto& [guid, e] : endpoints_) out.endpoints.push_back(e);
    return out;
  }

  void on_participant_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    const std::string guid = hex_bytes(info.info.m_guid.guidPrefix.value, 12);
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT)
      participants_.erase(guid);
    else
      participants_[guid] = {guid, info.info.m_participantName.to_string()};
  }
  void on_publisher_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    endpoint(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), true,
             info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER);
  }
  void on_subscriber_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    endpoint(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), false,
             info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::REMOVED_READER);
  }

 private:
  void endpoint(const eprosima::fastrtps::rtps::GUID_t& guid, std::string topic, std::string type, bool writer, bool removed) {
    const std::string key = hex_bytes(guid.guidPrefix.value, 12) + hex_bytes(guid.entityId.value, 4);
    std::lock_guard<std::mutex> lock(mutex_);
    if (removed) endpoints_.erase(key);
    else endpoints_[key] = {hex_bytes(guid.guidPrefix.value, 12), std::move(topic), std::move(type), writer};
  }

  std::mutex mutex_;
  std::map<std::string, DiscoveredParticipant> participants_;
  std::map<std::string, DiscoveredEndpoint> endpoints_;
};

class FastDomain {
 public:
  explicit FastDomain(int domain_id) : factory_(dds::DomainParticipantFactory::get_shared_instance()) {
    factory_->load_profiles();  // FASTRTPS_DEFAULT_PROFILES_FILE; before the default QoS is read
    dds::DomainParticipantQos qos = factory_->get_default_participant_qos();
    qos.name(participant_name());  // what gsctl ls shows for it
    // The listener from the start, with no status of its own: only discovery reaches it.
    participant_ = factory_->create_participant(static_cast<dds::DomainId_t>(domain_id), qos, &discovery_,
                                                dds::StatusMask::none());
    if (participant_ == nullptr)
      throw std::runtime_error("fastdds: cannot create a participant on domain " + std::to_string(domain_id));
    publisher_ = participant_->create_publisher(participant_->get_default_publisher_qos());
    subscriber_ = participant_->create_subscriber(participant_->get_default_subscriber_qos());
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      release();
      throw std::runtime_error("fastdds: cannot create a publisher and a subscriber on domain " +
                               std::to_string(domain_id));
    }
  }
  ~FastDomain() { release(); }
  FastDomain(const FastDomain&) = delete;
  FastDomain& operator=(const FastDomain&) = delete;

  dds::Publisher* publisher() const { return publisher_; }
  Discovery discovered() { return discovery_.snapshot(); }
  dds::Subscriber* subscriber() const { return subscriber_; }

  // The topic `name` of `type`, created on first use (a participant has one Topic per
  // name; writers and readers share it); kept until the participant goes.
  dds::Topic* topic(const std::string& name, dds::TypeSupport type) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (dds::TopicDescription* existing = participant_->lookup_topicdescription(name)) {
      if (existing->get_type_name() != type.get_type_name())
        throw std::invalid_argument("fastdds: topic '" + name + "' has type " + existing->get_type_name() + ", not " +
                                    type.get_type_name());
      return static_cast<dds::Topic*>(existing);  // this backend creates no other TopicDescription
    }
    if (participant_->find_type(type.get_type_name()).empty() &&
        type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("fastdds: cannot register type " + type.get_type_name());
    dds::Topic* topic = participant_->create_topic(name, type.get_type_name(), participant_->get_default_topic_qos());
    if (topic == nullptr) throw std::runtime_error("fastdds: cannot create topic '" + name + "'");
    return topic;
  }

 private:
  void release() {
    participant_->delete_contained_entities();
    factory_->delete_participant(participant_);
  }

  DiscoveryLog discovery_;  // declared first: it outlives the participant that calls it
  std::shared_ptr<dds::DomainParticipantFactory> factory_;  // outlives every participant, even at exit
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
};

template <class B> class FastWriter final : public RawWriter {
 public:
  FastWriter(std::shared_ptr<FastDomain> domain, const std::string& topic, const TopicQos& qos)
      : domain_(std::move(domain)), topic_(topic) {
    dds::DataWriterQos q = domain_->publisher()->get_default_datawriter_qos();
    apply_qos(q, qos);
    writer_ = domain_->publisher()->create_datawriter(
        domain_->topic(topic_, dds::TypeSupport(new typename B::pubsub_t())), q);
    if (writer_ == nullptr) throw std::runtime_error("fastdds: cannot create a writer on '" + topic_ + "'");
  }
  ~FastWriter() override { domain_->publisher()->delete_datawriter(writer_); }

  void write(const void* sample) override {
    typename B::vendor_t v;
    fields(*static_cast<const typename B::wire_t*>(sample), v, ToVendor{topic_});
    if (!writer_->write(&v)) throw std::runtime_error("fastdds: write on '" + topic_ + "' failed");
  }
  int matched() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  std::shared_ptr<FastDomain> domain_;
  std::string topic_;
  dds::DataWriter* writer_ = nullptr;
};

// The sample's writer: its publication handle (the writer's GUID, 16 bytes) folded to 64 bits.
SampleOrigin origin_of(const dds::SampleInfo& info) {
  uint64_t hi = 0, lo = 0;
  std::memcpy(&hi, info.publication_handle.value, 8);
  std::memcpy(&lo, info.publication_handle.value + 8, 8);
  return SampleOrigin{hi * 0x9E3779B97F4A7C15ULL ^ lo};
}

template <class B> class FastReader final : public Subscription, private dds::DataReaderListener {
 public:
  FastReader(std::shared_ptr<FastDomain> domain, const std::string& topic, const TopicQos& qos,
             RawCallback on_sample)
      : domain_(std::move(domain)), topic_(topic), on_sample_(std::move(on_sample)) {
    dds::DataReaderQos q = domain_->subscriber()->get_default_datareader_qos();
    apply_qos(q, qos);
    reader_ = domain_->subscriber()->create_datareader(
        domain_->topic(topic_, dds::TypeSupport(new typename B::pubsub_t())), q, this,
        dds::StatusMask::data_available());
    if (reader_ == nullptr) throw std::runtime_error("fastdds: cannot create a reader on '" + topic_ + "'");
  }
  // Deleting the DataReader waits for a listener call in progress (it takes the RTPS
  // reader's mutex, which Fast holds while notifying): on_sample never runs after this.
  ~FastReader() override { domain_->subscriber()->delete_datareader(reader_); }

  int matched() const override {
    dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  void on_data_available(dds::DataReader* reader) override {
    typename B::vendor_t v;
    dds::SampleInfo info;
    // A payload that does not deserialize is removed by take_next_sample itself.
    while (reader->take_next_sample(&v, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      seam::deliver<typename B::wire_t>(topic_, drops_, on_sample_, origin_of(info),
                                        [&](auto& w) { fields(w, v, FromVendor{topic_}); });
    }
  }

  std::shared_ptr<FastDomain> domain_;
  std::string topic_;
  RawCallback on_sample_;
  seam::DropCounter drops_;
  dds::DataReader* reader_ = nullptr;
};

// ---- The backend, as seam::VendorParticipant uses it.
struct Fast {
  static constexpr const char* kName = "fastdds";
  using Domain = FastDomain;
  template <class B> using Writer = FastWriter<B>;
  template <class B> using Reader = FastReader<B>;
  template <class F> static decltype(auto) with_binding(WireType type, F&& f) {
    return with_wire_type(type, [&](auto* w) { return f(Binding<std::remove_pointer_t<decltype(w)>>{}); });
  }
};

}  // namespace

std::unique_ptr<Participant> open_fastdds(int domain) {
  return std::make_unique<seam::VendorParticipant<Fast>>(domain);
}

}  // namespace gs::transport
