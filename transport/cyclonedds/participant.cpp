// The Cyclone DDS 0.10 backend (C API): one participant, a writer per Writer, a
// reader with an on_data_available listener per Subscription. Types come from idlc
// (gs_idl_* C structs); gs::wire::* are converted to and from them field by field, by
// each type's field table.
// CYCLONEDDS_URI is read by the library itself when the domain is first created.
//
// Ownership: the Participant, every Writer and every Subscription hold a shared_ptr to
// one CycloneDomain (the participant and its topics). A Writer or Subscription deletes its
// own entity; the last owner to go deletes the participant (and with it the topics).
// So any destruction order is safe, and a Writer outliving its Participant still writes.
#include <dds/dds.h>

#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include "backends.h"
#include "guidescout.h"  // idlc's, from idl_cyclonedds/
#include "seam.h"

namespace gs::transport {
namespace {

[[noreturn]] void fail(const std::string& what, dds_return_t rc) {
  throw std::runtime_error("cyclonedds: " + what + ": " + dds_strretcode(rc));
}

// ---- Conversion, generic over each type's field table (gs/transport/wire.h): the
// generated C struct has a member named as each field. ToVendor copies gs::wire ->
// gs_idl_* (and rejects what the IDL cannot carry), FromVendor the reverse; an
// overload per kind of field, and a field whose two sides differ in type matches none.

struct ToVendor {
  const std::string& topic;
  template <class F, class T> void operator()(const F&, const T& w, T& v) const { v = w; }
  // The sequence borrows the vector's bytes: the sample lives only for one dds_write.
  template <class F> void operator()(const F& f, const std::vector<uint8_t>& w, dds_sequence_uint8& v) const {
    seam::check_bound(topic, f.name, w.size(), f.bound);
    v._buffer = const_cast<uint8_t*>(w.data());
    v._length = v._maximum = static_cast<uint32_t>(w.size());
    v._release = false;
  }
  template <class F, size_t N> void operator()(const F& f, const std::string& w, char (&v)[N]) const {
    static_assert(N > 0);
    seam::check_bound(topic, f.name, w.size(), f.bound < N - 1 ? f.bound : N - 1);
    std::memcpy(v, w.data(), w.size());
    v[w.size()] = '\0';
  }
};

struct FromVendor {
  const std::string& topic;
  template <class F, class T> void operator()(const F&, T& w, const T& v) const { w = v; }
  template <class F> void operator()(const F& f, std::vector<uint8_t>& w, const dds_sequence_uint8& v) const {
    seam::check_bound(topic, f.name, v._length, f.bound);
    w.assign(v._buffer, v._buffer + v._length);
  }
  template <class F, size_t N> void operator()(const F& f, std::string& w, const char (&v)[N]) const {
    size_t length = strnlen(v, N);  // N: unterminated, past any bound
    seam::check_bound(topic, f.name, length, f.bound);
    w.assign(v, length);
  }
};

// op(field, w's member, v's member) for each field; W is gs::wire::X or const gs::wire::X.
template <class W, class V, class Op> void fields(W& w, V& v, Op&& op) {
  wire::for_each_field<std::remove_const_t<W>>([&](const auto& f) { op(f, w.*f.member, f.named(v)); });
}

// ---- One wire type bound to its generated struct and its descriptor, by name
// (gs_idl_X and gs_idl_X_desc), for every type of GS_WIRE_TYPES.

template <class Wire> struct Binding;
#define GS_CYCLONE_BINDING(T)                                                       \
  template <> struct Binding<wire::T> {                                             \
    using wire_t = wire::T;                                                         \
    using vendor_t = gs_idl_##T;                                                    \
    static const dds_topic_descriptor_t* descriptor() { return &gs_idl_##T##_desc; } \
  };
GS_WIRE_TYPES(GS_CYCLONE_BINDING)
#undef GS_CYCLONE_BINDING

// ---- QoS, set explicitly on writers and readers alike. A transient-local writer
// keeps `depth` samples for late joiners: Cyclone takes that from durability_service
// (default KEEP_LAST 1), not from history.
struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(const TopicQos& t) {
  QosPtr q(dds_create_qos());
  // A reliable write blocks at most 1 s for acknowledgements (then write() throws).
  dds_qset_reliability(q.get(), t.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
  dds_qset_durability(q.get(), t.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, t.depth);
  if (t.transient_local)
    dds_qset_durability_service(q.get(), 0, DDS_HISTORY_KEEP_LAST, t.depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  return q;
}

// ---- Entities.

class CycloneDomain {
 public:
  explicit CycloneDomain(int domain_id) {
    dds_qos_t* qos = dds_create_qos();
    dds_qset_entity_name(qos, participant_name().c_str());  // what gsctl ls shows for it
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain_id), qos, nullptr);
    dds_delete_qos(qos);
    if (participant_ < 0) fail("cannot create a participant on domain " + std::to_string(domain_id), participant_);
  }
  ~CycloneDomain() { dds_delete(participant_); }
  CycloneDomain(const CycloneDomain&) = delete;
  CycloneDomain& operator=(const CycloneDomain&) = delete;

  dds_entity_t participant() const { return participant_; }

  // The built-in topics, read (not taken) whole each time: a reader created on them
  // gets every entity known so far at once.
  Discovery discovered() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!builtin_[0]) {
      const dds_entity_t topics[3] = {DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, DDS_BUILTIN_TOPIC_DCPSPUBLICATION,
                                      DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION};
      for (int i = 0; i < 3; ++i)
        if ((builtin_[i] = dds_create_reader(participant_, topics[i], nullptr, nullptr)) < 0)
          fail("cannot read the built-in topics", builtin_[i]);
    }
    dds_guid_t self{};
    dds_get_guid(participant_, &self);
    const std::string own = hex_bytes(self.v, 12);
    Discovery out;
    read_alive(builtin_[0], [&](const void* s) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(s);
      char* name = nullptr;
      const std::string guid = hex_bytes(p->key.v, 12);
      if (guid == own) return;
      DiscoveredParticipant d{guid, ""};
      if (dds_qget_entity_name(p->qos, &name) && name) d.name = name;
      dds_free(name);
      out.participants.push_back(d);
    });
    for (int i = 1; i < 3; ++i)
      read_alive(builtin_[i], [&](const void* s) {
        const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(s);
        const std::string participant = hex_bytes(e->participant_key.v, 12);
        if (participant != own) out.endpoints.push_back({participant, e->topic_name, e->type_name, i == 1});
      });
    return out;
  }

  // The topic `name` of type `desc`, created on first use and shared by the writers
  // and readers of this participant; kept until the participant goes.
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t* desc) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (it->second.desc != desc)
        throw std::invalid_argument("cyclonedds: topic '" + name + "' has type " + it->second.desc->m_typename +
                                    ", not " + desc->m_typename);
      return it->second.entity;
    }
    dds_entity_t topic = dds_create_topic(participant_, desc, name.c_str(), nullptr, nullptr);
    if (topic < 0) fail("cannot create topic '" + name + "'", topic);
    topics_.emplace(name, Topic{topic, desc});
    return topic;
  }

 private:
  struct Topic {
    dds_entity_t entity;
    const dds_topic_descriptor_t* desc;
  };
  // f(sample) for each alive sample of a built-in reader (loaned, returned after).
  template <class F> static void read_alive(dds_entity_t reader, F&& f) {
    constexpr size_t kMost = 512;
    void* samples[kMost] = {nullptr};
    dds_sample_info_t infos[kMost];
    const dds_return_t n = dds_read(reader, samples, infos, kMost, kMost);
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE) f(samples[i]);
    if (n > 0) dds_return_loan(reader, samples, n);
  }

  dds_entity_t participant_;
  dds_entity_t builtin_[3] = {0, 0, 0};  // participants, publications, subscriptions: made by discovered()
  std::mutex mutex_;
  std::map<std::string, Topic> topics_;
};

template <class B> class CycloneWriter final : public RawWriter {
 public:
  CycloneWriter(std::shared_ptr<CycloneDomain> domain, const std::string& topic, const TopicQos& qos)
      : domain_(std::move(domain)), topic_(topic) {
    writer_ = dds_create_writer(domain_->participant(), domain_->topic(topic_, B::descriptor()), make_qos(qos).get(),
                                nullptr);
    if (writer_ < 0) fail("cannot create a writer on '" + topic_ + "'", writer_);
  }
  ~CycloneWriter() override { dds_delete(writer_); }

  void write(const void* sample) override {
    typename B::vendor_t v{};
    fields(*static_cast<const typename B::wire_t*>(sample), v, ToVendor{topic_});
    if (dds_return_t rc = dds_write(writer_, &v); rc < 0) fail("write on '" + topic_ + "'", rc);
  }
  int matched() const override {
    dds_publication_matched_status_t status{};
    dds_get_publication_matched_status(writer_, &status);
    return static_cast<int>(status.current_count);
  }

 private:
  std::shared_ptr<CycloneDomain> domain_;
  std::string topic_;
  dds_entity_t writer_;
};

template <class B> class CycloneReader final : public Subscription {
 public:
  CycloneReader(std::shared_ptr<CycloneDomain> domain, const std::string& topic, const TopicQos& qos,
                RawCallback on_sample)
      : domain_(std::move(domain)), topic_(topic), on_sample_(std::move(on_sample)) {
    dds_entity_t t = domain_->topic(topic_, B::descriptor());
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneReader::on_data_available);
    reader_ = dds_create_reader(domain_->participant(), t, make_qos(qos).get(), listener);
    dds_delete_listener(listener);  // the reader keeps a copy
    if (reader_ < 0) fail("cannot create a reader on '" + topic_ + "'", reader_);
  }
  // dds_delete resets the listener and waits for a call in progress: on_sample never
  // runs after this.
  ~CycloneReader() override { dds_delete(reader_); }

  int matched() const override {
    dds_subscription_matched_status_t status{};
    dds_get_subscription_matched_status(reader_, &status);
    return static_cast<int>(status.current_count);
  }

 private:
  // Takes everything available (the samples are loaned), valid data only.
  static void on_data_available(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    constexpr size_t kBatch = 16;
    void* samples[kBatch];
    dds_sample_info_t infos[kBatch];
    for (;;) {
      samples[0] = nullptr;  // loan
      dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
      if (n <= 0) return;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        auto& v = *static_cast<typename B::vendor_t*>(samples[i]);
        seam::deliver<typename B::wire_t>(self->topic_, self->drops_, self->on_sample_,
                                          SampleOrigin{infos[i].publication_handle},
                                          [&](auto& w) { fields(w, v, FromVendor{self->topic_}); });
      }
      dds_return_loan(reader, samples, n);
      if (static_cast<size_t>(n) < kBatch) return;
    }
  }

  std::shared_ptr<CycloneDomain> domain_;
  std::string topic_;
  RawCallback on_sample_;
  seam::DropCounter drops_;
  dds_entity_t reader_ = 0;
};

// ---- The backend, as seam::VendorParticipant uses it.
struct Cyclone {
  static constexpr const char* kName = "cyclonedds";
  using Domain = CycloneDomain;
  template <class B> using Writer = CycloneWriter<B>;
  template <class B> using Reader = CycloneReader<B>;
  template <class F> static decltype(auto) with_binding(WireType type, F&& f) {
    return with_wire_type(type, [&](auto* w) { return f(Binding<std::remove_pointer_t<decltype(w)>>{}); });
  }
};

}  // namespace

std::unique_ptr<Participant> open_cyclonedds(int domain) {
  return std::make_unique<seam::VendorParticipant<Cyclone>>(domain);
}

}  // namespace gs::transport
