// The guide's node driven directly: one frame per state, the wait for every scout's
// copy-adjust signal, a silent scout, states out of order, whose SHUTDOWN it obeys,
// the team's V kept for a restarted guide (and its file).
#include "guide_node.h"

#include <unistd.h>

#include <fstream>

#include "copies_state_file.h"
#include "fake_context.h"
#include "roles.h"

namespace {

using namespace gs;
using namespace gs::nodetest;
using node::GuideNode;
using wire::ControlKind;

node::GuideSettings settings() {
  const Config& c = shipped_config();
  return {c.world, c.link, EvalMode::Crc, 0.1, 1s};
}

struct TestGuide : Driven<GuideNode> {
  TestGuide() : Driven(settings()), world(shipped_config().world) {
    node.start(cx);
    world.reset(5);
  }
  wire::WorldState state(uint32_t episode, uint32_t step) { return state_of(world, episode, step, -1); }
  void send_state(uint32_t episode, uint32_t step) { give(GuideNode::kStates, state(episode, step)); }
  void adjust(uint32_t episode, uint32_t step, uint16_t scout, uint8_t copies = 0) {
    give(GuideNode::kAdjusts, wire::CopyAdjust{episode, step, scout, true, copies, true});
  }
  std::vector<wire::LinkFrame> frames() const { return cx.on<wire::LinkFrame>(GuideNode::kTx); }
  World world;
};

TEST(GuideNode, SaysReadyAtStart) {
  TestGuide g;
  const auto c = g.cx.only<wire::EpisodeControl>(GuideNode::kControlOut);
  EXPECT_EQ(c.kind, static_cast<uint8_t>(ControlKind::Ready));
  EXPECT_EQ(c.sender, node::kRoleGuide);
}

TEST(GuideNode, AStateIsOneFrameOfTheGuidesCopies) {
  TestGuide g;
  ReferenceGuide ref;
  g.cx.clear();
  g.send_state(0, 0);
  const auto f = g.cx.only<wire::LinkFrame>(GuideNode::kTx);
  const wire::LinkFrame want = ref.frame(g.state(0, 0));
  EXPECT_EQ(f.episode, 0u);
  EXPECT_EQ(f.step, 0u);
  EXPECT_EQ(f.copies, 5);  // the config's adaptive start
  EXPECT_EQ(f.copies, ref.guide.copies());
  EXPECT_EQ(f.bit_length, ref.link.frame_bits());
  EXPECT_EQ(f.bits, want.bits);
  EXPECT_TRUE(f.erased.empty());
}

TEST(GuideNode, TheNextFrameWaitsForEveryScoutsSignal) {
  TestGuide g;
  ReferenceGuide ref;
  g.send_state(0, 0);
  ref.frame(g.state(0, 0));
  g.cx.clear();
  g.send_state(0, 1);
  EXPECT_TRUE(g.frames().empty());
  g.adjust(0, 1, 1);  // not the frame awaiting signals
  g.adjust(0, 0, 1, 7);
  EXPECT_TRUE(g.frames().empty());
  g.adjust(0, 0, 1, 9);  // scout 1 again
  EXPECT_TRUE(g.cx.logged("scout: 1 signalled this frame already"));
  EXPECT_TRUE(g.cx.logged("episode/step: 0/1 is not the frame awaiting signals"));
  g.adjust(0, 0, 2);
  ref.guide.on_feedback(0, {7, true});
  ref.guide.on_feedback(1, {0, true});
  const auto f = g.cx.only<wire::LinkFrame>(GuideNode::kTx);
  EXPECT_EQ(f.step, 1u);
  EXPECT_EQ(f.copies, 7);  // scout 1's new V, from this frame
  EXPECT_EQ(f.bits, ref.frame(g.state(0, 1)).bits);
}

TEST(GuideNode, ASilentScoutIsWaitedForOnceThenNotUntilItSignals) {
  TestGuide g;
  g.send_state(0, 0);
  g.cx.clear();
  g.cx.set_now(10s);
  g.send_state(0, 1);
  g.adjust(0, 0, 1);
  EXPECT_EQ(g.node.next_timer(), Time(11s));
  g.cx.set_now(10999ms);
  g.node.on_timer(g.cx);
  EXPECT_TRUE(g.frames().empty());
  g.fire();
  ASSERT_EQ(g.frames().size(), 1u);
  EXPECT_EQ(g.frames()[0].step, 1u);
  EXPECT_TRUE(g.cx.logged("episode 0 step 1: no copy-adjust signal from scout 2 in 1000 ms"));
  // Frame 2 waits for scout 1 only.
  g.cx.clear();
  g.send_state(0, 2);
  EXPECT_TRUE(g.frames().empty());
  g.adjust(0, 1, 1);
  ASSERT_EQ(g.frames().size(), 1u);
  EXPECT_EQ(g.frames()[0].step, 2u);
  // Scout 2 speaks again: frame 3 waits for both.
  g.cx.clear();
  g.adjust(0, 2, 2);
  g.send_state(0, 3);
  EXPECT_TRUE(g.frames().empty());
  g.adjust(0, 2, 1);
  ASSERT_EQ(g.frames().size(), 1u);
  EXPECT_EQ(g.frames()[0].step, 3u);
}

TEST(GuideNode, StatesThatDoNotFollowAreDropped) {
  TestGuide g;
  g.send_state(0, 3);  // with nothing sent yet any state will do
  g.cx.clear();
  g.send_state(0, 3);  // again
  g.send_state(0, 2);  // back
  g.send_state(2, 0);  // an episode skipped
  g.send_state(1, 4);  // the next episode not from its start
  wire::WorldState off = g.state(0, 4);
  off.fields[3] = 5;  // off the 5 x 5 grid
  g.give(GuideNode::kStates, off);
  EXPECT_TRUE(g.frames().empty());
  EXPECT_TRUE(g.cx.logged("episode/step: 0/3 does not follow 0/3"));
  EXPECT_TRUE(g.cx.logged("episode/step: 2/0 does not follow 0/3"));
  EXPECT_TRUE(g.cx.logged("fields: [3] = 5, off the grid"));
  EXPECT_FALSE(g.node.next_timer());
  // A later step (the env server went on without this frame's signals) goes at once.
  g.send_state(0, 6);
  ASSERT_EQ(g.frames().size(), 1u);
  EXPECT_EQ(g.frames()[0].step, 6u);
  // As does the next episode's start once its step 0 follows, after the signals.
  g.cx.clear();
  g.send_state(1, 0);
  EXPECT_TRUE(g.frames().empty());
  g.adjust(0, 6, 1);
  g.adjust(0, 6, 2);
  ASSERT_EQ(g.frames().size(), 1u);
  EXPECT_EQ(g.frames()[0].episode, 1u);
}

// The guide takes no part in episodes: it hears the run's START and SHUTDOWN, not
// every episode's NEXT (one datagram fewer per episode boundary).
TEST(GuideNode, ReadsTheRunsControlNotTheEpisodes) {
  TestGuide g;
  const auto& in = g.node.ports().in;
  EXPECT_EQ(in.at(GuideNode::kControl).topic, topics::kRunControl);
  for (const auto& port : in) EXPECT_NE(port.topic, topics::kEpisodeControl);
}

TEST(GuideNode, ObeysShutdownOnlyFromTheWriterOfStart) {
  TestGuide g;
  const transport::SampleOrigin env{11}, outsider{22};
  g.give(GuideNode::kControl, control(ControlKind::Start, node::kRoleEnvServer, 0, 1), env);
  g.give(GuideNode::kControl, control(ControlKind::Shutdown, node::kRoleEnvServer), outsider);
  EXPECT_FALSE(g.cx.exit_code());
  EXPECT_TRUE(g.cx.logged("dropped a sample on gs/run/control: writer: a SHUTDOWN not from the env server's writer"));
  g.give(GuideNode::kControl, control(ControlKind::Shutdown, node::kRoleEnvServer), env);
  EXPECT_EQ(g.cx.exit_code(), 0);
}

}  // namespace

namespace {

// The guide's --copies-state, in memory.
struct KeptCopies : node::CopiesMemory {
  std::optional<int> read() override { return kept; }
  void keep(int copies) override { kept = copies; }
  std::optional<int> kept;
};

TEST(GuideNode, KeepsTheTeamsVAndARestartedGuideGoesOnWithIt) {
  KeptCopies memory;
  {
    Driven<GuideNode> g(settings(), &memory);
    World w(shipped_config().world);
    w.reset(5);
    g.node.start(g.cx);
    g.give(GuideNode::kStates, state_of(w, 0, 0, -1));
    EXPECT_FALSE(memory.kept) << "no adjust yet";
    g.give(GuideNode::kAdjusts, wire::CopyAdjust{0, 0, 1, false, 7, true});  // scout 1 grew V to 7
    g.give(GuideNode::kAdjusts, wire::CopyAdjust{0, 0, 2, true, 0, true});
    EXPECT_EQ(memory.kept, 7);
  }
  // Killed and started again: its first frame carries the team's V, not the start's 5.
  Driven<GuideNode> again(settings(), &memory);
  World w(shipped_config().world);
  w.reset(5);
  again.node.start(again.cx);
  EXPECT_TRUE(again.cx.logged("the team's V taken back from the kept state: 7"));
  again.cx.clear();
  again.give(GuideNode::kStates, state_of(w, 3, 0, -1));
  EXPECT_EQ(again.cx.only<wire::LinkFrame>(GuideNode::kTx).copies, 7);
}

}  // namespace

namespace {

std::string copies_state_path() { return testing::TempDir() + "copies_state" + std::to_string(::getpid()); }

TEST(CopiesStateFile, KeepsOneLineAndReadsItBackButNotAStrangeOne) {
  const std::string path = copies_state_path();
  std::remove(path.c_str());
  EXPECT_FALSE(node::CopiesStateFile(path).read()) << "absent: nothing kept";
  node::CopiesStateFile(path).keep(9);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "9");
  EXPECT_EQ(node::CopiesStateFile(path).read(), 9);
  for (const std::string strange : {"64", "0", "V=9", "9 copies", "", "99999999999"}) {
    std::ofstream(path) << strange << "\n";
    try {
      node::CopiesStateFile(path).read();
      ADD_FAILURE() << "'" << strange << "' was read";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path + ":1: '" + strange + "' is not a V (1 to 63)");
    }
  }
  std::remove(path.c_str());
}

TEST(GuideNode, SaysAKeptVItCannotReadAndStartsAtTheModesV) {
  const std::string path = copies_state_path();
  std::ofstream(path) << "70\n";
  node::CopiesStateFile memory(path);
  Driven<GuideNode> g(settings(), &memory);
  g.node.start(g.cx);
  EXPECT_TRUE(
      g.cx.logged("the kept state: " + path + ":1: '70' is not a V (1 to 63); the team's V starts as the mode's"));
  g.cx.clear();
  World w(shipped_config().world);
  w.reset(5);
  g.give(GuideNode::kStates, state_of(w, 0, 0, -1));
  EXPECT_EQ(g.cx.only<wire::LinkFrame>(GuideNode::kTx).copies, 5);
  std::remove(path.c_str());
}

}  // namespace
