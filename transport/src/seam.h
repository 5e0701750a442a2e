#pragma once
// What both backends share, vendor-neutral: the IDL bounds check, the delivery of one
// received sample (drop it or hand it on), and the Participant both backends are.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "gs/transport/participant.h"

namespace gs::transport::seam {

// Throws std::length_error naming the topic and the field when n exceeds the bound.
inline void check_bound(const std::string& topic, const char* field, size_t n, size_t bound) {
  if (n > bound)
    throw std::length_error("topic '" + topic + "': field '" + field + "' has " + std::to_string(n) +
                            " elements, the IDL allows at most " + std::to_string(bound));
}

inline void check_depth(const std::string& topic, const TopicQos& qos) {
  if (qos.depth < 1)
    throw std::invalid_argument("topic '" + topic + "': KEEP_LAST depth " + std::to_string(qos.depth) +
                                " (must be at least 1)");
}

// Received samples that violate the IDL's bounds: dropped, counted, and logged on the
// 1st, 2nd, 4th, 8th ... drop of a reader (never a flood on stderr).
class DropCounter {
 public:
  void drop(const std::string& topic, const char* why) {
    uint64_t n = ++count_;
    if ((n & (n - 1)) == 0)
      std::fprintf(stderr, "gs transport: dropped a sample on '%s' (%s); %llu dropped so far\n", topic.c_str(), why,
                   static_cast<unsigned long long>(n));
  }
  uint64_t count() const { return count_.load(); }

 private:
  std::atomic<uint64_t> count_{0};
};

// Converts one received vendor sample with `convert(wire&)` (which throws
// std::length_error past a bound) and hands it to on_sample. Nothing escapes: this
// runs on a DDS thread, under C frames for Cyclone.
template <class Wire, class Convert>
void deliver(const std::string& topic, DropCounter& drops, const RawCallback& on_sample, const SampleOrigin& origin,
             Convert&& convert) noexcept {
  Wire sample;
  try {
    convert(sample);
  } catch (const std::exception& e) {
    drops.drop(topic, e.what());
    return;
  }
  try {
    on_sample(&sample, origin);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gs transport: on_sample for '%s' threw: %s\n", topic.c_str(), e.what());
  } catch (...) {
    std::fprintf(stderr, "gs transport: on_sample for '%s' threw\n", topic.c_str());
  }
}

// The Participant of a backend V, which provides:
//   V::kName                                 "fastdds" or "cyclonedds"
//   V::Domain(int)                           the vendor participant, shared by the
//                                            Participant and its writers and readers
//   V::Writer<B>(shared_ptr<Domain>, topic, qos)            a RawWriter
//   V::Reader<B>(shared_ptr<Domain>, topic, qos, on_sample)  a Subscription
//   V::with_binding(WireType, f)             f(B{}) for the type's binding B
template <class V> class VendorParticipant final : public Participant {
 public:
  explicit VendorParticipant(int domain_id) : domain_(std::make_shared<typename V::Domain>(domain_id)) {}
  const char* vendor() const override { return V::kName; }
  Discovery discovered() override { return domain_->discovered(); }

 protected:
  std::unique_ptr<RawWriter> make_writer(WireType type, const std::string& topic, const TopicQos& qos) override {
    check_depth(topic, qos);
    return V::with_binding(type, [&](auto b) -> std::unique_ptr<RawWriter> {
      return std::make_unique<typename V::template Writer<decltype(b)>>(domain_, topic, qos);
    });
  }
  std::unique_ptr<Subscription> make_reader(WireType type, const std::string& topic, const TopicQos& qos,
                                            RawCallback on_sample) override {
    check_depth(topic, qos);
    return V::with_binding(type, [&](auto b) -> std::unique_ptr<Subscription> {
      return std::make_unique<typename V::template Reader<decltype(b)>>(domain_, topic, qos, std::move(on_sample));
    });
  }

 private:
  std::shared_ptr<typename V::Domain> domain_;  // the Participant's share of it
};

}  // namespace gs::transport::seam
