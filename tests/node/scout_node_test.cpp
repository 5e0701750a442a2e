// The scout's node driven directly: READY, a frame before START, acting, stale and
// missing frames, belief's wait for its peers, the policy seed from START, and no
// world state among its topics.
#include "scout_node.h"

#include "fake_context.h"
#include "gs/base/rng.h"
#include "roles.h"

namespace {

using namespace gs;
using namespace gs::nodetest;
using node::ScoutNode;
using wire::ControlKind;

const uint64_t kPolicySeed = policy_seed(7);
const transport::SampleOrigin kEnv{11};

node::ScoutSettings settings(EvalMode mode, int id = 1) {
  node::ScoutSettings s;
  s.shape = shipped_config().world;
  s.link = shipped_config().link;
  s.mode = mode;
  s.p = 0.1;
  s.id = id;
  s.nets = shipped_nets();
  s.stats_every = 1h;  // out of the way of the step timers
  return s;
}

// Scout `id` as gs-eval builds it (make_mode_session): what the node must do.
class ReferenceScout {
 public:
  ReferenceScout(EvalMode mode, int id, uint64_t seed)
      : link_(link_for_mode(mode, shipped_config().world, shipped_config().link, 0.1)) {
    const int i = id - 1;
    const EscapeRule escape{true, seed};
    std::unique_ptr<Policy> policy;
    if (mode == EvalMode::Random) policy = std::make_unique<RandomPolicy>(seed, i);
    else policy = std::make_unique<GreedyPolicy>(shipped_nets()[static_cast<size_t>(i)], escape, i);
    scout_ = std::make_unique<Scout>(i, make_receiver(mode, link_, shipped_config().world, shipped_config().link, i,
                                                      shipped_nets(), escape),
                                     link_.copies->clone(), std::move(policy));
  }
  ReferenceScout(const ReferenceScout&) = delete;
  Scout* operator->() { return scout_.get(); }
  void receive(const wire::LinkFrame& f) {
    ASSERT_EQ(unpack_copies(f, link_.frame_bits(), copies_, &erased_), "");
    if (f.copies != scout_->copies()) scout_->on_adjust(f.copies);
    scout_->receive(copies_.data(), f.copies, erased_.empty() ? nullptr : erased_.data());
  }
  uint8_t decide() { return static_cast<uint8_t>(action_index(scout_->decide())); }
  wire::CopyAdjust signal(uint32_t episode, uint32_t step, uint16_t id) const {
    return {episode, step, id, scout_->last_passed(), static_cast<uint8_t>(scout_->feedback().copies),
            scout_->feedback().locked};
  }

 private:
  ModeLink link_;
  std::unique_ptr<Scout> scout_;
  std::vector<BitFrame> copies_, erased_;
};

void expect_signal(const wire::CopyAdjust& got, const wire::CopyAdjust& want) {
  EXPECT_EQ(got.episode, want.episode);
  EXPECT_EQ(got.step, want.step);
  EXPECT_EQ(got.scout, want.scout);
  EXPECT_EQ(got.check_passed, want.check_passed);
  EXPECT_EQ(got.copies, want.copies);
  EXPECT_EQ(got.locked, want.locked);
}

// A scout node fed the guide's frames of one world (noise-free) beside its reference.
struct TestScout : Driven<ScoutNode> {
  explicit TestScout(EvalMode mode = EvalMode::Crc, uint64_t policy = kPolicySeed, int scout = 1)
      : Driven(settings(mode, scout)), id(static_cast<uint16_t>(scout)), guide(mode), ref(mode, scout, policy),
        world(shipped_config().world), seed(policy) {
    node.start(cx);
    cx.clear();
    world.reset(episode_seed(SeedStream::Eval, 7, 0));
  }
  void start_episode(uint32_t episode) {
    give(ScoutNode::kControl, control(ControlKind::Start, node::kRoleEnvServer, episode, seed), kEnv);
    ref->begin_episode(episode);
  }
  wire::LinkFrame frame(uint32_t episode, uint32_t step) { return guide.frame(state_of(world, episode, step, -1)); }
  // Gives the frame and checks the node signals, then acts, as its reference does.
  void expect_acts_on(const wire::LinkFrame& f) {
    cx.clear();
    give(ScoutNode::kFrames, f);
    ref.receive(f);
    expect_acted(f.episode, f.step);
  }
  void expect_acted(uint32_t episode, uint32_t step) {
    ASSERT_EQ(cx.writes.size(), 2u);
    EXPECT_EQ(cx.writes[0].port, ScoutNode::kAdjust);
    expect_signal(cx.only<wire::CopyAdjust>(ScoutNode::kAdjust), ref.signal(episode, step, id));
    const auto a = cx.only<wire::ScoutAction>(ScoutNode::kAction);
    EXPECT_EQ(a.episode, episode);
    EXPECT_EQ(a.step, step);
    EXPECT_EQ(a.scout, id);
    EXPECT_EQ(a.action, ref.decide());
    world.step({action_from_index(a.action), Action::Stay});
  }
  uint16_t id;
  ReferenceGuide guide;
  ReferenceScout ref;
  World world;
  uint64_t seed;
};

TEST(ScoutNode, SaysReadyWithItsId) {
  Driven<ScoutNode> scout(settings(EvalMode::Crc, 2));
  scout.node.start(scout.cx);
  const auto c = scout.cx.only<wire::EpisodeControl>(ScoutNode::kControlOut);
  EXPECT_EQ(c.kind, static_cast<uint8_t>(ControlKind::Ready));
  EXPECT_EQ(c.sender, 2);
}

TEST(ScoutNode, NoModeGivesAScoutTheWorldStateTopic) {
  for (EvalMode mode : all_modes())
    for (int id : {1, 2}) {
      const ScoutNode scout(settings(mode, id));
      for (const auto* dir : {&scout.ports().in, &scout.ports().out})
        for (const node::Port& p : *dir) {
          EXPECT_NE(p.topic, topics::kWorldState) << mode_name(mode);
          EXPECT_NE(p.type, transport::WireType::WorldState) << mode_name(mode) << " " << p.topic;
        }
    }
}

TEST(ScoutNode, AFrameBeforeStartIsHeldUntilStart) {
  TestScout s;
  s.cx.clear();
  const wire::LinkFrame f = s.frame(0, 0);
  s.give(ScoutNode::kFrames, f);
  EXPECT_TRUE(s.cx.writes.empty());
  s.start_episode(0);
  s.ref.receive(f);
  s.expect_acted(0, 0);
}

TEST(ScoutNode, EachFrameIsASignalThenAnActionAndAStaleOneIsDropped) {
  TestScout s;
  s.start_episode(0);
  for (uint32_t t = 0; t < 4; ++t) s.expect_acts_on(s.frame(0, t));
  s.cx.clear();
  s.give(ScoutNode::kFrames, s.frame(0, 3));
  EXPECT_TRUE(s.cx.writes.empty());
  EXPECT_TRUE(s.cx.logged("dropped a sample on gs/link/rx/1: step: 3 was acted on already"));
  s.give(ScoutNode::kFrames, s.frame(5, 0));  // neither running nor next
  EXPECT_TRUE(s.cx.writes.empty());
  EXPECT_TRUE(s.cx.logged("episode: 5 is not running nor next"));
}

TEST(ScoutNode, AMissingFrameIsActedOnAsErasuresAfterTheTimeout) {
  TestScout s;
  s.start_episode(0);
  s.expect_acts_on(s.frame(0, 0));
  EXPECT_EQ(s.node.next_timer(), Time(1500ms));
  s.cx.clear();
  s.cx.set_now(1499ms);
  s.node.on_timer(s.cx);
  EXPECT_TRUE(s.cx.writes.empty());
  s.fire();
  EXPECT_TRUE(s.cx.logged("no frame for episode 0 step 1 in 1500 ms: acting on erasures"));
  s.ref->receive_erasure();
  s.expect_acted(0, 1);
  EXPECT_EQ(s.node.next_timer(), Time(3000ms));
  // The late frame of step 1 is still acted on (the env server may be waiting for it).
  s.expect_acts_on(s.frame(0, 1));
  EXPECT_TRUE(s.cx.logged("frames again from episode 0 step 1"));
}

TEST(ScoutNode, InBeliefModeItActsOnceEveryPeersFeedbackIsIn) {
  TestScout s(EvalMode::Belief);
  s.start_episode(0);
  s.cx.clear();
  const wire::LinkFrame f = s.frame(0, 0);
  s.give(ScoutNode::kFrames, f);
  s.ref.receive(f);
  const wire::CopyAdjust mine = s.ref.signal(0, 0, 1);
  ASSERT_EQ(s.cx.writes.size(), 2u);  // to the guide and to the peers, no action yet
  expect_signal(s.cx.only<wire::CopyAdjust>(ScoutNode::kAdjust), mine);
  expect_signal(s.cx.only<wire::CopyAdjust>(ScoutNode::kFeedback), mine);
  s.cx.clear();
  const wire::CopyAdjust peer{0, 0, 2, true, 0, false};
  s.give(ScoutNode::kFirstPeer, peer);
  s.ref->on_peer_feedback(1, {0, false});
  const auto a = s.cx.only<wire::ScoutAction>(ScoutNode::kAction);
  EXPECT_EQ(a.step, 0u);
  EXPECT_EQ(a.action, s.ref.decide());
}

TEST(ScoutNode, InBeliefModeAPeersFeedbackMayComeBeforeTheFrame) {
  TestScout s(EvalMode::Belief);
  s.start_episode(0);
  s.give(ScoutNode::kFirstPeer, wire::CopyAdjust{0, 0, 2, true, 0, true});
  EXPECT_TRUE(s.cx.writes.empty());
  s.give(ScoutNode::kFrames, s.frame(0, 0));
  // Kept for its step, the peer's feedback reaches the receiver after this scout's own frame.
  s.ref.receive(s.frame(0, 0));
  s.ref->on_peer_feedback(1, {0, true});
  EXPECT_EQ(s.cx.only<wire::ScoutAction>(ScoutNode::kAction).action, s.ref.decide());
}

TEST(ScoutNode, InBeliefModeASilentPeerIsNotWaitedForPastTheTimeout) {
  TestScout s(EvalMode::Belief);
  s.start_episode(0);
  s.cx.set_now(5s);
  s.give(ScoutNode::kFrames, s.frame(0, 0));
  s.ref.receive(s.frame(0, 0));
  EXPECT_EQ(s.node.next_timer(), Time(6s));
  s.cx.clear();
  s.fire();
  EXPECT_TRUE(s.cx.logged("episode 0 step 0: no feedback from scout 2 in 1000 ms"));
  const auto a = s.cx.only<wire::ScoutAction>(ScoutNode::kAction);
  EXPECT_EQ(a.step, 0u);
  EXPECT_EQ(a.action, s.ref.decide());
  // The next step does not wait for it, until it is heard again.
  s.cx.clear();
  s.give(ScoutNode::kFrames, s.frame(0, 1));
  s.ref.receive(s.frame(0, 1));
  EXPECT_EQ(s.cx.only<wire::ScoutAction>(ScoutNode::kAction).action, s.ref.decide());
  s.give(ScoutNode::kFirstPeer, wire::CopyAdjust{0, 1, 2, true, 0, true});  // late, but heard
  s.cx.clear();
  s.give(ScoutNode::kFrames, s.frame(0, 2));
  EXPECT_TRUE(s.cx.on<wire::ScoutAction>(ScoutNode::kAction).empty());
}

TEST(ScoutNode, StartsSeedBuildsThePolicy) {
  // Mode random acts by its policy seed alone: two seeds, two reference scouts.
  std::vector<uint8_t> by_seed[2];
  const uint64_t seeds[2] = {policy_seed(7), policy_seed(8)};
  for (int k = 0; k < 2; ++k) {
    TestScout s(EvalMode::Random, seeds[k]);
    s.start_episode(0);
    for (uint32_t t = 0; t < 12; ++t) {
      s.expect_acts_on(s.frame(0, t));
      by_seed[k].push_back(s.cx.only<wire::ScoutAction>(ScoutNode::kAction).action);
    }
  }
  EXPECT_NE(by_seed[0], by_seed[1]);
  // A START with another seed (a new run) builds the scout afresh.
  TestScout s(EvalMode::Random, seeds[0]);
  s.start_episode(0);
  s.give(ScoutNode::kControl, control(ControlKind::Start, node::kRoleEnvServer, 0, seeds[1]), kEnv);
  EXPECT_TRUE(s.cx.logged("a new policy seed from the env server (a new run): the scout starts afresh"));
  std::vector<uint8_t> after;
  for (uint32_t t = 0; t < 12; ++t) {
    s.cx.clear();
    s.give(ScoutNode::kFrames, s.frame(0, t));
    after.push_back(s.cx.only<wire::ScoutAction>(ScoutNode::kAction).action);
  }
  EXPECT_EQ(after, by_seed[1]);
}

TEST(ScoutNode, ObeysShutdownOnlyFromTheWriterOfStart) {
  TestScout s;
  s.start_episode(0);
  s.give(ScoutNode::kControl, control(ControlKind::Shutdown, node::kRoleEnvServer), {22});
  EXPECT_FALSE(s.cx.exit_code());
  s.give(ScoutNode::kControl, control(ControlKind::Shutdown, node::kRoleEnvServer), kEnv);
  EXPECT_EQ(s.cx.exit_code(), 0);
}

}  // namespace
