// The DDS transport seam, end to end in one process: every writer/reader vendor pair
// (fast->fast, cyclone->cyclone, fast->cyclone, cyclone->fast) carries every wire
// type exactly, keeps a reliable stream in order, serves transient-local late joiners;
// readers drop malformed samples from a foreign writer; destruction in any order is
// clean; choose_vendor and open_participant validate names.
//
// Every test has its own DDS domain id, 40-59 (tests/system uses 71-75), and every
// wait has a deadline.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>
#include <vector>

// The foreign writer of the malformed-sample tests: raw CDR bytes through Fast DDS.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "gs/transport/participant.h"
#include "gs/transport/topics.h"

namespace {

namespace gt = gs::transport;
namespace wire = gs::wire;
namespace topics = gs::topics;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// PairTest 40-51 (4 per kind of test), MalformedTest 52-53, VendorTest 54-59.
constexpr int kFirstDomain = 40;
constexpr auto kMatchTimeout = 8s;    // cross-vendor discovery can take ~1.3 s; 2 busy cores
constexpr auto kArriveTimeout = 5s;

bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

// What a subscription received, in order; safe to read while DDS threads append.
template <class T> class Inbox {
 public:
  std::function<void(const T&)> sink() {
    return [this](const T& sample) {
      std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(sample);
      changed_.notify_all();
    };
  }
  // Waits until done(samples) holds; false at the deadline.
  bool wait(const std::function<bool(const std::vector<T>&)>& done, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(samples_); });
  }
  std::vector<T> samples() {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<T> samples_;
};

// Every field of each wire type, for exact comparison (gtest prints both on a mismatch).
auto fields_of(const wire::LinkFrame& s) {
  return std::tie(s.episode, s.step, s.sender, s.receiver, s.copies, s.bit_length, s.bits, s.erased);
}
auto fields_of(const wire::WorldState& s) { return std::tie(s.episode, s.step, s.reward, s.items_in_play, s.fields); }
auto fields_of(const wire::ScoutAction& s) { return std::tie(s.episode, s.step, s.scout, s.action); }
auto fields_of(const wire::CopyAdjust& s) { return std::tie(s.episode, s.step, s.scout, s.check_passed, s.copies, s.locked); }
auto fields_of(const wire::EpisodeControl& s) {
  return std::tie(s.kind, s.sender, s.episode, s.seed, s.steps, s.capped, s.team_return, s.missed_actions);
}
auto fields_of(const wire::ChannelControl& s) { return std::tie(s.sequence, s.model, s.p, s.burst, s.depth, s.period, s.seed); }
auto fields_of(const wire::ChannelStats& s) { return std::tie(s.scout, s.frames, s.bits, s.flipped, s.model); }
auto fields_of(const wire::ScoutStats& s) { return std::tie(s.scout, s.frames, s.check_failures, s.copies); }

// A writer on one participant and a subscription on another, on one topic.
template <class T> class Link {
 public:
  Link(gt::Participant& writer_side, gt::Participant& reader_side, const std::string& topic, const gt::TopicQos& qos)
      : subscription_(reader_side.subscribe<T>(topic, qos, inbox_.sink())),
        writer_(writer_side.writer<T>(topic, qos)) {}

  bool matched() const { return writer_.matched() >= 1 && subscription_->matched() >= 1; }
  gt::Writer<T>& writer() { return writer_; }
  Inbox<T>& inbox() { return inbox_; }

  // Writes `sample` every 50 ms until it arrives: a writer's match does not mean the
  // remote reader is ready, and best-effort may drop one. Returns what arrived.
  std::vector<T> send_until_received(const T& sample) {
    const auto deadline = Clock::now() + kArriveTimeout;
    do {
      writer_.write(sample);
      if (inbox_.wait([](const std::vector<T>& s) { return !s.empty(); }, 50ms)) break;
    } while (Clock::now() < deadline);
    return inbox_.samples();
  }

 private:
  Inbox<T> inbox_;  // first: outlives the subscription that feeds it
  std::unique_ptr<gt::Subscription> subscription_;
  gt::Writer<T> writer_;
};

template <class T> void expect_exact(Link<T>& link, const T& sample) {
  std::vector<T> got = link.send_until_received(sample);
  ASSERT_FALSE(got.empty()) << "nothing arrived";
  for (const T& g : got) EXPECT_EQ(fields_of(g), fields_of(sample));
}

std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
  std::vector<uint8_t> bytes(n);
  for (size_t i = 0; i < n; ++i) bytes[i] = static_cast<uint8_t>(seed + 31 * i + (i >> 8));
  return bytes;
}

// ---- Vendor pairs.

struct Pair {
  const char* writer;
  const char* reader;
  int index;  // 0..3: the test's domain is kFirstDomain + 4 * kind + index
};

void PrintTo(const Pair& pair, std::ostream* os) { *os << pair.writer << "->" << pair.reader; }  // ctest names

std::string pair_name(const testing::TestParamInfo<Pair>& info) {
  return std::string(info.param.writer) + "_to_" + info.param.reader;
}

class PairTest : public testing::TestWithParam<Pair> {
 protected:
  int domain(int kind) const { return kFirstDomain + 4 * kind + GetParam().index; }
  void open(int kind) {
    writer_side = gt::open_participant(GetParam().writer, domain(kind));
    reader_side = gt::open_participant(GetParam().reader, domain(kind));
  }
  std::unique_ptr<gt::Participant> writer_side, reader_side;
};

TEST_P(PairTest, EveryTypeArrivesExactly) {
  open(0);
  wire::LinkFrame frame{0xA1B2C3D4u, 0x0BADF00Du, 0, 0, 5, 3200, pattern(2000, 7), {}};
  wire::LinkFrame full{7, 8, 2, 3, 10, 6553, pattern(wire::kMaxFrameBytes, 99), pattern(wire::kMaxFrameBytes, 5)};
  wire::WorldState state{41, 42, -123456, 2, pattern(wire::kMaxFields, 3)};
  wire::ScoutAction action{43, 44, 65535, 4};
  wire::CopyAdjust adjust{45, 46, 2, true, 9, false};
  wire::EpisodeControl control{2, 513, 47, 0xFEDCBA9876543210ull, 250, true, -9876543210ll, 17};
  wire::ChannelControl channel{0xFFFFFFFEu, "bsc-sixteen-chr!", 0.123456789012345, 16.5, 0.0625, 4000000000u,
                               0x0123456789ABCDEFull};
  wire::ChannelStats channel_stats{3, 1ull << 40, (1ull << 50) + 1, 12345678901ull,
                                   "fading(p=0.0123456789,depth=0.1,period=64)-64-chars-exactly!!!!!"};
  wire::ScoutStats scout_stats{4, 99999, 1234, 7};
  ASSERT_EQ(channel.model.size(), wire::kMaxModelName);
  ASSERT_EQ(channel_stats.model.size(), wire::kMaxModelDescription);

  Link<wire::LinkFrame> tx(*writer_side, *reader_side, topics::kLinkTx, topics::data_qos());
  Link<wire::LinkFrame> rx(*writer_side, *reader_side, topics::link_rx(2), topics::data_qos());
  Link<wire::WorldState> world(*writer_side, *reader_side, topics::kWorldState, topics::data_qos());
  Link<wire::ScoutAction> actions(*writer_side, *reader_side, topics::kScoutAction, topics::data_qos());
  Link<wire::CopyAdjust> adjusts(*writer_side, *reader_side, topics::kCopyAdjust, topics::data_qos());
  Link<wire::EpisodeControl> episodes(*writer_side, *reader_side, topics::kEpisodeControl, topics::control_qos());
  Link<wire::ChannelControl> channels(*writer_side, *reader_side, topics::kChannelControl,
                                      topics::channel_control_qos());
  Link<wire::ChannelStats> channel_stats_link(*writer_side, *reader_side, topics::kChannelStats, topics::stats_qos());
  Link<wire::ScoutStats> scout_stats_link(*writer_side, *reader_side, topics::kScoutStats, topics::stats_qos());
  const auto start = Clock::now();
  ASSERT_TRUE(eventually(
      [&] {
        return tx.matched() && rx.matched() && world.matched() && actions.matched() && adjusts.matched() &&
               episodes.matched() && channels.matched() && channel_stats_link.matched() &&
               scout_stats_link.matched();
      },
      kMatchTimeout))
      << "not all 9 writer/reader pairs matched";
  std::printf(
      "[ info ] %s -> %s: 9 topics matched in %lld ms\n", GetParam().writer, GetParam().reader,
      static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count()));

  expect_exact(tx, frame);
  expect_exact(rx, full);
  expect_exact(world, state);
  expect_exact(actions, action);
  expect_exact(adjusts, adjust);
  expect_exact(episodes, control);
  expect_exact(channels, channel);
  expect_exact(channel_stats_link, channel_stats);
  expect_exact(scout_stats_link, scout_stats);
}

TEST_P(PairTest, ReliableStreamKeepsAllFiftyInOrder) {
  open(1);
  Link<wire::WorldState> world(*writer_side, *reader_side, topics::kWorldState, topics::data_qos());
  ASSERT_TRUE(eventually([&] { return world.matched(); }, kMatchTimeout));
  // Until one sample has arrived, the head of a volatile stream may be lost.
  ASSERT_FALSE(world.send_until_received(wire::WorldState{0, 0, 0, 0, {}}).empty());

  constexpr uint32_t kCount = 50;
  auto sample = [](uint32_t i) {
    return wire::WorldState{1, i, -static_cast<int32_t>(i), static_cast<uint8_t>(i % 3), pattern(1 + i % wire::kMaxFields, static_cast<uint8_t>(i))};
  };
  for (uint32_t i = 0; i < kCount; ++i) world.writer().write(sample(i));
  auto streamed = [](const std::vector<wire::WorldState>& all) {
    std::vector<wire::WorldState> out;
    for (const auto& s : all)
      if (s.episode == 1) out.push_back(s);
    return out;
  };
  EXPECT_TRUE(world.inbox().wait([&](const auto& all) { return streamed(all).size() >= kCount; }, kArriveTimeout));
  std::this_thread::sleep_for(100ms);  // nothing more may follow
  std::vector<wire::WorldState> got = streamed(world.inbox().samples());
  ASSERT_EQ(got.size(), kCount);
  for (uint32_t i = 0; i < kCount; ++i) EXPECT_EQ(fields_of(got[i]), fields_of(sample(i))) << "sample " << i;
}

TEST_P(PairTest, TransientLocalServesLateJoiners) {
  writer_side = gt::open_participant(GetParam().writer, domain(2));
  gt::Writer<wire::EpisodeControl> episodes = writer_side->writer<wire::EpisodeControl>(topics::kEpisodeControl,
                                                                                       topics::control_qos());
  gt::Writer<wire::ChannelControl> channels = writer_side->writer<wire::ChannelControl>(topics::kChannelControl,
                                                                                       topics::channel_control_qos());
  auto episode = [](uint16_t sender) { return wire::EpisodeControl{0, sender, 0, 0, 0, false, 0, 0}; };
  auto channel = [](uint32_t sequence) { return wire::ChannelControl{sequence, "bsc", 0.01 * sequence, 32, 0.1, 64, 42}; };
  for (uint16_t i = 1; i <= 3; ++i) {
    episodes.write(episode(i));
    channels.write(channel(i));
  }

  // A process that starts later.
  reader_side = gt::open_participant(GetParam().reader, domain(2));
  Inbox<wire::EpisodeControl> got_episodes;
  Inbox<wire::ChannelControl> got_channels;
  auto sub_episodes = reader_side->subscribe<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos(),
                                                                   got_episodes.sink());
  auto sub_channels = reader_side->subscribe<wire::ChannelControl>(
      topics::kChannelControl, topics::channel_control_qos(), got_channels.sink());

  // control_qos keeps 64: all three arrive, in order; channel_control_qos keeps 1.
  const auto start = Clock::now();
  EXPECT_TRUE(got_episodes.wait([](const auto& s) { return s.size() >= 3; }, kMatchTimeout + kArriveTimeout));
  std::printf(
      "[ info ] %s -> late %s: history arrived %lld ms after the reader was created (matched: %d)\n", GetParam().writer,
      GetParam().reader,
      static_cast<long long>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count()),
      sub_episodes->matched());
  EXPECT_TRUE(got_channels.wait([](const auto& s) { return !s.empty(); }, kArriveTimeout));
  std::this_thread::sleep_for(200ms);  // nothing more may follow
  std::vector<wire::EpisodeControl> e = got_episodes.samples();
  ASSERT_EQ(e.size(), 3u);
  for (uint16_t i = 1; i <= 3; ++i) EXPECT_EQ(fields_of(e[i - 1u]), fields_of(episode(i)));
  std::vector<wire::ChannelControl> c = got_channels.samples();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(fields_of(c[0]), fields_of(channel(3)));
}

INSTANTIATE_TEST_SUITE_P(Vendors, PairTest,
                         testing::Values(Pair{"fastdds", "fastdds", 0}, Pair{"cyclonedds", "cyclonedds", 1},
                                         Pair{"fastdds", "cyclonedds", 2}, Pair{"cyclonedds", "fastdds", 3}),
                         pair_name);

// ---- Malformed samples from a foreign writer: raw CDR under the IDL's type name.

namespace fdds = eprosima::fastdds::dds;

class RawWorldStateType : public fdds::TopicDataType {
 public:
  RawWorldStateType() {
    setName("gs::idl::WorldState");
    m_typeSize = 4 + 4096;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& body = *static_cast<std::vector<uint8_t>*>(data);
    if (body.size() + 4 > payload->max_size) return false;
    const uint8_t header[4] = {0x00, 0x01, 0x00, 0x00};  // CDR, little endian
    std::memcpy(payload->data, header, 4);
    std::memcpy(payload->data + 4, body.data(), body.size());
    payload->length = static_cast<uint32_t>(body.size() + 4);
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const size_t n = static_cast<std::vector<uint8_t>*>(data)->size();
    return [n] { return static_cast<uint32_t>(n + 4); };
  }
  void* createData() override { return new std::vector<uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<uint8_t>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// WorldState in XCDR1: episode, step, reward, items_in_play (one byte, then three
// of padding: the length is 4-aligned), then the sequence length and `bytes` (which
// need not match the length: that is the point).
std::vector<uint8_t> world_state_cdr(uint32_t episode, uint32_t length, const std::vector<uint8_t>& bytes) {
  std::vector<uint8_t> out;
  auto word = [&](uint32_t w) {
    for (int b = 0; b < 4; ++b) out.push_back(static_cast<uint8_t>(w >> (8 * b)));
  };
  word(episode);
  word(0);
  word(0);
  out.insert(out.end(), {2, 0, 0, 0});
  word(length);
  out.insert(out.end(), bytes.begin(), bytes.end());
  if (length == bytes.size()) out.push_back(0);  // ending; a sample whose length lies has none
  return out;
}

class ForeignWriter {
 public:
  ForeignWriter(int domain, const std::string& topic) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_profiles();
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain),
                                               factory->get_default_participant_qos());
    fdds::TypeSupport type(new RawWorldStateType());
    type.register_type(participant_);
    fdds::Topic* t = participant_->create_topic(topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::Publisher* publisher = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriterQos q = publisher->get_default_datawriter_qos();
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    q.history().depth = 64;
    writer_ = publisher->create_datawriter(t, q);
  }
  ~ForeignWriter() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  bool ok() const { return writer_ != nullptr; }
  void write(std::vector<uint8_t> body) { writer_->write(&body); }
  int matched() const {
    fdds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
};

std::string vendor_name(const testing::TestParamInfo<const char*>& info) { return info.param; }

class MalformedTest : public testing::TestWithParam<const char*> {};

TEST_P(MalformedTest, ReaderDropsThemAndGoesOn) {
  const int domain = kFirstDomain + 12 + (std::string(GetParam()) == "fastdds" ? 0 : 1);
  const std::string topic = "gs/test/malformed";
  ForeignWriter raw(domain, topic);
  ASSERT_TRUE(raw.ok());
  auto reader_side = gt::open_participant(GetParam(), domain);
  Inbox<wire::WorldState> inbox;
  auto subscription = reader_side->subscribe<wire::WorldState>(topic, topics::data_qos(), inbox.sink());
  ASSERT_TRUE(eventually([&] { return raw.matched() >= 1 && subscription->matched() >= 1; }, kMatchTimeout));

  auto valid = [](uint32_t episode) { return world_state_cdr(episode, 3, {1, 2, 3}); };
  const auto deadline = Clock::now() + kArriveTimeout;
  do raw.write(valid(1));
  while (!inbox.wait([](const auto& s) { return !s.empty(); }, 50ms) && Clock::now() < deadline);
  ASSERT_FALSE(inbox.samples().empty()) << "no valid sample arrived";

  testing::internal::CaptureStderr();
  raw.write(world_state_cdr(665, 65, pattern(65, 1)));    // one past sequence<uint8, 64>
  raw.write(world_state_cdr(666, 100, pattern(100, 1)));  // past it, and past Fast's payload size
  raw.write(world_state_cdr(667, 40, {1, 2, 3, 4}));     // truncated
  raw.write(world_state_cdr(668, 0xFFFFFFF0u, {}));      // absurd length
  raw.write(valid(777));
  const bool last_arrived =
      inbox.wait([](const auto& s) { return !s.empty() && s.back().episode == 777; }, kArriveTimeout);
  std::this_thread::sleep_for(100ms);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(last_arrived) << "the valid sample after the malformed ones did not arrive";
  for (const auto& s : inbox.samples()) {
    EXPECT_TRUE(s.episode == 1 || s.episode == 777) << "malformed sample delivered: episode " << s.episode;
    EXPECT_EQ(s.fields, (std::vector<uint8_t>{1, 2, 3}));
  }
  // Cyclone rejects them all while deserializing. Fast rejects the payload bigger than
  // the type's maximum and the truncated ones; it deserializes the 65-byte sequence,
  // which the backend drops and counts.
  if (std::string(GetParam()) == "fastdds") {
    EXPECT_NE(log.find("dropped a sample on 'gs/test/malformed'"), std::string::npos) << log;
  }
}

INSTANTIATE_TEST_SUITE_P(Readers, MalformedTest, testing::Values("fastdds", "cyclonedds"),
                         vendor_name);

// ---- One vendor at a time.

class VendorTest : public testing::TestWithParam<const char*> {
 protected:
  // kind 0, 1, 2 -> two domains each, from kFirstDomain + 14
  int domain(int kind) const { return kFirstDomain + 14 + 2 * kind + (std::string(GetParam()) == "fastdds" ? 0 : 1); }
};

TEST_P(VendorTest, OneParticipantWritesAndReadsItsOwnTopic) {
  auto p = gt::open_participant(GetParam(), domain(0));
  EXPECT_STREQ(p->vendor(), GetParam());
  Inbox<wire::EpisodeControl> first, second;
  auto sub1 = p->subscribe<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos(), first.sink());
  auto sub2 = p->subscribe<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos(), second.sink());
  auto w = p->writer<wire::EpisodeControl>(topics::kEpisodeControl, topics::control_qos());
  ASSERT_TRUE(eventually([&] { return w.matched() >= 2 && sub1->matched() >= 1 && sub2->matched() >= 1; },
                         kMatchTimeout));
  const wire::EpisodeControl ready{0, 7, 0, 0, 0, false, 0, 0};
  w.write(ready);
  auto one = [](const auto& s) { return !s.empty(); };
  ASSERT_TRUE(first.wait(one, kArriveTimeout));
  ASSERT_TRUE(second.wait(one, kArriveTimeout));
  EXPECT_EQ(fields_of(first.samples()[0]), fields_of(ready));
  EXPECT_EQ(fields_of(second.samples()[0]), fields_of(ready));
  // One topic name, one type.
  EXPECT_THROW(p->writer<wire::ScoutStats>(topics::kEpisodeControl, topics::stats_qos()), std::invalid_argument);
}

TEST_P(VendorTest, WriterRejectsSamplesPastTheIdlBounds) {
  auto p = gt::open_participant(GetParam(), domain(1));
  auto expect_rejected = [](auto& writer, const auto& sample, const std::string& topic, const std::string& field) {
    try {
      writer.write(sample);
      ADD_FAILURE() << topic << "." << field << ": no exception";
    } catch (const std::length_error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + topic + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'" + field + "'"), std::string::npos) << e.what();
    }
  };
  auto frames = p->writer<wire::LinkFrame>(topics::kLinkTx, topics::data_qos());
  wire::LinkFrame frame;
  frame.bits.resize(wire::kMaxFrameBytes + 1);
  expect_rejected(frames, frame, topics::kLinkTx, "bits");
  frame.bits.resize(wire::kMaxFrameBytes);
  EXPECT_NO_THROW(frames.write(frame));

  auto states = p->writer<wire::WorldState>(topics::kWorldState, topics::data_qos());
  wire::WorldState state;
  state.fields.resize(wire::kMaxFields + 1);
  expect_rejected(states, state, topics::kWorldState, "fields");

  auto channels = p->writer<wire::ChannelControl>(topics::kChannelControl, topics::channel_control_qos());
  wire::ChannelControl channel;
  channel.model = std::string(wire::kMaxModelName + 1, 'x');
  expect_rejected(channels, channel, topics::kChannelControl, "model");

  auto stats = p->writer<wire::ChannelStats>(topics::kChannelStats, topics::stats_qos());
  wire::ChannelStats stat;
  stat.model = std::string(wire::kMaxModelDescription + 1, 'x');
  expect_rejected(stats, stat, topics::kChannelStats, "model");

  EXPECT_THROW(p->writer<wire::ScoutStats>(topics::kScoutStats, gt::TopicQos{false, false, 0}), std::invalid_argument);
}

TEST_P(VendorTest, AnyDestructionOrderIsClean) {
  const int d = domain(2);
  const wire::ScoutAction action{1, 2, 3, 4};
  // The participant goes first; its writer and subscription still work, then go in
  // either order.
  for (bool subscription_first : {false, true}) {
    SCOPED_TRACE(subscription_first ? "participant, subscription, writer" : "participant, writer, subscription");
    Inbox<wire::ScoutAction> inbox;
    auto p = gt::open_participant(GetParam(), d);
    auto sub = p->subscribe<wire::ScoutAction>(topics::kScoutAction, topics::data_qos(), inbox.sink());
    std::optional<gt::Writer<wire::ScoutAction>> w(
        p->writer<wire::ScoutAction>(topics::kScoutAction, topics::data_qos()));
    p.reset();
    ASSERT_TRUE(eventually([&] { return w->matched() >= 1 && sub->matched() >= 1; }, kMatchTimeout));
    w->write(action);
    ASSERT_TRUE(inbox.wait([](const auto& s) { return !s.empty(); }, kArriveTimeout));
    if (subscription_first) {
      sub.reset();
      w.reset();
    } else {
      w.reset();
      sub.reset();
    }
  }
  // A subscription destroyed while samples stream in: no callback after its destructor.
  auto p = gt::open_participant(GetParam(), d);
  std::atomic<int> calls{0};
  auto sub = p->subscribe<wire::ScoutAction>(topics::kScoutAction, topics::data_qos(),
                                             [&](const wire::ScoutAction&) { ++calls; });
  auto w = p->writer<wire::ScoutAction>(topics::kScoutAction, topics::data_qos());
  ASSERT_TRUE(eventually([&] { return w.matched() >= 1 && sub->matched() >= 1; }, kMatchTimeout));
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    while (!stop) {
      w.write(action);
      std::this_thread::sleep_for(100us);
    }
  });
  EXPECT_TRUE(eventually([&] { return calls > 10; }, kArriveTimeout));
  sub.reset();
  const int after = calls;
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(calls, after);
  stop = true;
  writer.join();
}

INSTANTIATE_TEST_SUITE_P(Vendors, VendorTest, testing::Values("fastdds", "cyclonedds"),
                         vendor_name);

// ---- Names.

// Sets (or unsets) GS_DDS for one test and restores it after.
class ScopedGsDds {
 public:
  explicit ScopedGsDds(const char* value) {
    if (const char* old = std::getenv("GS_DDS")) old_ = old;
    if (value) setenv("GS_DDS", value, 1);
    else unsetenv("GS_DDS");
  }
  ~ScopedGsDds() {
    if (old_) setenv("GS_DDS", old_->c_str(), 1);
    else unsetenv("GS_DDS");
  }

 private:
  std::optional<std::string> old_;
};

std::string invalid_argument_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(ChooseVendor, FlagThenEnvironmentThenCyclone) {
  {
    ScopedGsDds env(nullptr);
    EXPECT_EQ(gt::choose_vendor(std::nullopt), "cyclonedds");
    EXPECT_EQ(gt::choose_vendor("fastdds"), "fastdds");
  }
  {
    ScopedGsDds env("");
    EXPECT_EQ(gt::choose_vendor(std::nullopt), "cyclonedds");
  }
  {
    ScopedGsDds env("fastdds");
    EXPECT_EQ(gt::choose_vendor(std::nullopt), "fastdds");
    EXPECT_EQ(gt::choose_vendor("cyclonedds"), "cyclonedds");
  }
}

TEST(ChooseVendor, BadNamesSayWhereTheyCameFrom) {
  {
    ScopedGsDds env("fastdds");
    EXPECT_EQ(invalid_argument_of([] { gt::choose_vendor("opendds"); }),
              "--dds=opendds: unknown DDS vendor 'opendds' (fastdds, cyclonedds)");
  }
  {
    ScopedGsDds env("foo");
    EXPECT_EQ(invalid_argument_of([] { gt::choose_vendor(std::nullopt); }),
              "GS_DDS=foo: unknown DDS vendor 'foo' (fastdds, cyclonedds)");
    EXPECT_EQ(gt::choose_vendor("fastdds"), "fastdds");  // the flag wins, the bad variable is not read
  }
}

TEST(OpenParticipant, UnknownVendorOrDomainThrows) {
  EXPECT_EQ(invalid_argument_of([] { gt::open_participant("opendds", 0); }),
            "unknown DDS vendor 'opendds' (fastdds, cyclonedds)");
  EXPECT_EQ(invalid_argument_of([] { gt::open_participant("FastDDS", 0); }),
            "unknown DDS vendor 'FastDDS' (fastdds, cyclonedds)");
  EXPECT_EQ(invalid_argument_of([] { gt::open_participant("cyclonedds", -1); }),
            "DDS domain -1 out of range (0 to 232)");
}

}  // namespace
