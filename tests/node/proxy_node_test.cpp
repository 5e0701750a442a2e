// The channel proxy's node driven directly: each frame to every scout with the
// library's counter-based noise, channel commands, their memory, the statistics.
#include "proxy_node.h"

#include <unistd.h>

#include <fstream>

#include "channel_state_file.h"
#include "fake_context.h"
#include "gs/base/rng.h"
#include "gs/link/vote.h"
#include "link_wire.h"
#include "roles.h"

namespace {

using namespace gs;
using namespace gs::nodetest;
using node::ProxyNode;

constexpr uint64_t kNoiseSeed = 3;
constexpr int kCopies = 5;

node::ProxySettings settings(double p) {
  const Config& c = shipped_config();
  node::ProxySettings s{c.world, c.link, c.channel, kNoiseSeed, EvalMode::Crc, 500ms};
  s.channel.p = p;
  return s;
}

int frame_bits() { return link_for_mode(EvalMode::Crc, shipped_config().world, shipped_config().link, 0.1).frame_bits(); }

std::vector<BitFrame> some_copies(uint64_t seed) {
  Rng rng(seed);
  std::vector<BitFrame> copies(kCopies);
  for (BitFrame& c : copies)
    for (int i = 0; i < frame_bits(); ++i) c.append(rng.uniform(2), 1);
  return copies;
}

wire::LinkFrame tx_frame(uint32_t episode, uint32_t step) {
  wire::LinkFrame f;
  pack_copies(some_copies(episode * 1000 + step).data(), kCopies, f);
  f.episode = episode;
  f.step = step;
  return f;
}

// What the channel (spec, noise seed) makes of tx_frame(e, t) for scout `id`: gs-eval's noise.
wire::LinkFrame expected_rx(const ChannelSpec& spec, uint64_t noise_seed, uint32_t e, uint32_t t, uint16_t id) {
  std::vector<BitFrame> copies = some_copies(e * 1000 + t);
  const auto channel = make_channel(spec);
  for (int c = 0; c < kCopies; ++c)
    channel->apply({noise_seed, e, t, id, static_cast<uint32_t>(c)}, copies[static_cast<size_t>(c)]);
  wire::LinkFrame f;
  pack_copies(copies.data(), kCopies, f);
  return f;
}

int flips(const wire::LinkFrame& a, const wire::LinkFrame& b) {
  int n = 0;
  for (size_t i = 0; i < a.bits.size(); ++i) n += __builtin_popcount(a.bits[i] ^ b.bits[i]);
  return n;
}

ChannelSpec bsc(double p) {
  ChannelSpec s;
  s.p = p;
  return s;
}

wire::ChannelControl command(uint32_t sequence, const std::string& model, double p, uint64_t seed) {
  wire::ChannelControl c;
  c.sequence = sequence;
  c.model = model;
  c.p = p;
  c.seed = seed;
  return c;
}

struct Proxy : Driven<ProxyNode> {
  explicit Proxy(double p, node::ChannelMemory* memory = nullptr) : Driven(settings(p), memory) {
    node.start(cx);
    cx.clear();
  }
  // The frame's copy for each scout (rx/1, rx/2).
  std::vector<wire::LinkFrame> forward(uint32_t e, uint32_t t) {
    cx.clear();
    give(ProxyNode::kTx, tx_frame(e, t));
    return {cx.only<wire::LinkFrame>(0), cx.only<wire::LinkFrame>(1)};
  }
};

void expect_frames(const std::vector<wire::LinkFrame>& got, const ChannelSpec& spec, uint64_t seed, uint32_t e,
                   uint32_t t) {
  for (uint16_t id = 1; id <= 2; ++id) {
    const wire::LinkFrame& f = got[id - 1u];
    EXPECT_EQ(f.episode, e);
    EXPECT_EQ(f.step, t);
    EXPECT_EQ(f.receiver, id);
    EXPECT_EQ(f.copies, kCopies);
    EXPECT_EQ(f.bit_length, frame_bits());
    EXPECT_EQ(f.bits, expected_rx(spec, seed, e, t, id).bits) << "scout " << id;
  }
}

TEST(ProxyNode, SaysReadyAndListsEachScoutsRxTopic) {
  Driven<ProxyNode> proxy(settings(0), nullptr);
  proxy.node.start(proxy.cx);
  const auto c = proxy.cx.only<wire::EpisodeControl>(proxy.node.control_port());
  EXPECT_EQ(c.kind, static_cast<uint8_t>(wire::ControlKind::Ready));
  EXPECT_EQ(c.sender, node::kRoleProxy);
  EXPECT_EQ(proxy.node.ports().out[0].topic, "gs/link/rx/1");
  EXPECT_EQ(proxy.node.ports().out[1].topic, "gs/link/rx/2");
}

TEST(ProxyNode, AtPZeroEveryScoutGetsTheFrameAsSent) {
  Proxy proxy(0);
  const auto got = proxy.forward(4, 17);
  ASSERT_EQ(proxy.cx.writes.size(), 2u);
  for (const auto& f : got) EXPECT_EQ(f.bits, tx_frame(4, 17).bits);
  expect_frames(got, bsc(0), kNoiseSeed, 4, 17);
}

TEST(ProxyNode, TheFlipsAreTheChannelsAndTheSameSeedGivesTheSameFlips) {
  Proxy proxy(0.5), again(0.5);
  const auto got = proxy.forward(0, 2);
  expect_frames(got, bsc(0.5), kNoiseSeed, 0, 2);
  EXPECT_GT(flips(got[0], tx_frame(0, 2)), 0);
  EXPECT_NE(got[0].bits, got[1].bits);  // each scout's own noise
  const auto twice = again.forward(0, 2);
  EXPECT_EQ(twice[0].bits, got[0].bits);
  EXPECT_EQ(twice[1].bits, got[1].bits);
}

TEST(ProxyNode, AChannelCommandTakesEffectFromTheNextFrame) {
  Proxy proxy(0);
  proxy.give(ProxyNode::kChannelControl, command(1, "bsc", 0.5, 9));
  EXPECT_TRUE(proxy.cx.logged("channel control 1: bsc(p=0.5), noise seed 9"));
  expect_frames(proxy.forward(0, 0), bsc(0.5), 9, 0, 0);
  EXPECT_TRUE(proxy.cx.logged("in force from episode 0 step 0"));
  // The same sequence again (a late joiner's copy) is not a new command.
  proxy.give(ProxyNode::kChannelControl, command(1, "bsc", 0, 9));
  expect_frames(proxy.forward(0, 1), bsc(0.5), 9, 0, 1);
  // Bad commands are dropped, naming the field; the channel stays.
  proxy.cx.clear();
  proxy.give(ProxyNode::kChannelControl, command(2, "bsc", -0.1, 9));
  proxy.give(ProxyNode::kChannelControl, command(3, "nope", 0.1, 9));
  ASSERT_EQ(proxy.cx.logs.size(), 2u);
  EXPECT_NE(proxy.cx.logs[0].find("dropped a sample on gs/channel/control: p"), std::string::npos) << proxy.cx.logs[0];
  EXPECT_NE(proxy.cx.logs[1].find("dropped a sample on gs/channel/control"), std::string::npos) << proxy.cx.logs[1];
  EXPECT_NE(proxy.cx.logs[1].find("nope"), std::string::npos) << proxy.cx.logs[1];
  expect_frames(proxy.forward(0, 2), bsc(0.5), 9, 0, 2);
}

class Memory : public node::ChannelMemory {
 public:
  std::optional<wire::ChannelControl> read() override { return kept; }
  void keep(const wire::ChannelControl& c) override { kept = c; }
  std::optional<wire::ChannelControl> kept;
};

TEST(ProxyNode, TheLastCommandIsKeptAndARestartedProxyStartsWithIt) {
  Memory memory;
  {
    Proxy proxy(0, &memory);
    proxy.give(ProxyNode::kChannelControl, command(2, "bsc", 0.3, 12));
    proxy.give(ProxyNode::kChannelControl, command(3, "bsc", -1, 12));  // dropped, not kept
  }
  ASSERT_TRUE(memory.kept);
  EXPECT_EQ(memory.kept->sequence, 2u);
  EXPECT_EQ(memory.kept->p, 0.3);
  Driven<ProxyNode> restarted(settings(0), &memory);
  restarted.node.start(restarted.cx);
  EXPECT_TRUE(restarted.cx.logged("channel bsc(p=0.3), noise seed 12, from the last command kept"));
  restarted.cx.clear();
  restarted.give(ProxyNode::kTx, tx_frame(1, 1));
  EXPECT_EQ(restarted.cx.only<wire::LinkFrame>(0).bits, expected_rx(bsc(0.3), 12, 1, 1, 1).bits);
  // The kept command's sequence is known: its repeat is ignored.
  restarted.give(ProxyNode::kChannelControl, command(2, "bsc", 0, 12));
  EXPECT_FALSE(restarted.cx.logged("channel control 2"));
}

std::string channel_state_path() { return testing::TempDir() + "channel_state" + std::to_string(::getpid()); }

TEST(ChannelStateFile, KeepsEveryFieldAndReadsItBackButNotAStrangeLine) {
  const std::string path = channel_state_path();
  std::remove(path.c_str());
  EXPECT_FALSE(node::ChannelStateFile(path).read()) << "absent: nothing kept";
  wire::ChannelControl c = command(4, "gilbert_elliott", 0.1 + 0.2, 77);
  c.burst = 0.05;
  c.depth = 3.5;
  c.period = 40;
  node::ChannelStateFile(path).keep(c);
  const auto back = node::ChannelStateFile(path).read();
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sequence, 4u);
  EXPECT_EQ(back->model, "gilbert_elliott");
  EXPECT_EQ(back->p, 0.1 + 0.2) << "all 17 digits";
  EXPECT_EQ(back->burst, 0.05);
  EXPECT_EQ(back->depth, 3.5);
  EXPECT_EQ(back->period, 40u);
  EXPECT_EQ(back->seed, 77u);
  for (const std::string strange : {"4 bsc 0.3", "4 bsc 0.3 0 0 0 77 extra", "four bsc 0.3 0 0 0 77", ""}) {
    std::ofstream(path) << strange << "\n";
    try {
      node::ChannelStateFile(path).read();
      ADD_FAILURE() << "'" << strange << "' was read";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()),
                path + ":1: '" + strange + "' is not a channel command (sequence model p burst depth period seed)");
    }
  }
  std::remove(path.c_str());
}

TEST(ProxyNode, SaysAKeptCommandItCannotReadAndKeepsTheConfigsChannel) {
  const std::string path = channel_state_path();
  std::ofstream(path) << "2 bsc\n";
  node::ChannelStateFile memory(path);
  Driven<ProxyNode> proxy(settings(0), &memory);
  proxy.node.start(proxy.cx);
  EXPECT_TRUE(proxy.cx.logged("the kept channel command: " + path + ":1: '2 bsc' is not a channel command"));
  EXPECT_TRUE(proxy.cx.logged("; the config's channel stays"));
  proxy.cx.clear();
  proxy.give(ProxyNode::kTx, tx_frame(1, 1));
  EXPECT_EQ(proxy.cx.only<wire::LinkFrame>(0).bits, expected_rx(bsc(0), 0, 1, 1, 1).bits) << "the config's p = 0";
  std::remove(path.c_str());
}

TEST(ProxyNode, WritesEachScoutsStatisticsEveryPeriod) {
  Proxy proxy(0.5);
  EXPECT_EQ(proxy.node.next_timer(), Time(500ms));
  const auto got = proxy.forward(0, 0);
  proxy.cx.clear();
  proxy.fire();
  const auto stats = proxy.cx.on<wire::ChannelStats>(proxy.node.stats_port());
  ASSERT_EQ(stats.size(), 2u);
  for (uint16_t id = 1; id <= 2; ++id) {
    const wire::ChannelStats& s = stats[id - 1u];
    EXPECT_EQ(s.scout, id);
    EXPECT_EQ(s.frames, 1u);
    EXPECT_EQ(s.bits, static_cast<uint64_t>(kCopies * frame_bits()));
    EXPECT_EQ(s.flipped, static_cast<uint64_t>(flips(got[id - 1u], tx_frame(0, 0))));
    EXPECT_EQ(s.model, "bsc(p=0.5)");
  }
  EXPECT_EQ(proxy.node.next_timer(), Time(1000ms));
}

TEST(ProxyNode, ObeysShutdownOnlyFromTheWriterOfStart) {
  Proxy proxy(0);
  proxy.give(ProxyNode::kControl, control(wire::ControlKind::Start, node::kRoleEnvServer), {11});
  proxy.give(ProxyNode::kControl, control(wire::ControlKind::Shutdown, node::kRoleEnvServer), {22});
  EXPECT_FALSE(proxy.cx.exit_code());
  EXPECT_TRUE(
      proxy.cx.logged("dropped a sample on gs/run/control: writer: a SHUTDOWN not from the env server's writer"));
  proxy.give(ProxyNode::kControl, control(wire::ControlKind::Shutdown, node::kRoleEnvServer), {11});
  EXPECT_EQ(proxy.cx.exit_code(), 0);
}

// The proxy takes no part in episodes: it hears the run's START and SHUTDOWN, not
// every episode's NEXT (one datagram fewer per episode boundary).
TEST(ProxyNode, ReadsTheRunsControlNotTheEpisodes) {
  Proxy proxy(0);
  const auto& in = proxy.node.ports().in;
  EXPECT_EQ(in.at(ProxyNode::kControl).topic, topics::kRunControl);
  for (const auto& port : in) EXPECT_NE(port.topic, topics::kEpisodeControl);
}

}  // namespace
