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

// Between episodes the env server sends one NEXT (END of one, START of the next); the
// next episode's first frame may overtake it and is held until it comes.
TEST(ScoutNode, ANextEndsTheEpisodeAndStartsTheNextFramesOvertakingItHeld) {
  TestScout s;
  s.start_episode(0);
  s.expect_acts_on(s.frame(0, 0));
  s.world.reset(episode_seed(SeedStream::Eval, 7, 1));
  const wire::LinkFrame early = s.frame(1, 0);
  s.cx.clear();
  s.give(ScoutNode::kFrames, early);
  EXPECT_TRUE(s.cx.writes.empty()) << "acted on episode 1 before its START";
  s.give(ScoutNode::kControl, control(ControlKind::Next, node::kRoleEnvServer, 0, s.seed), kEnv);
  s.ref->begin_episode(1);
  s.ref.receive(early);
  s.expect_acted(1, 0);
  s.expect_acts_on(s.frame(1, 1));
  s.cx.clear();
  s.give(ScoutNode::kFrames, s.frame(0, 1));  // episode 0 ended with the NEXT
  EXPECT_TRUE(s.cx.writes.empty());
  EXPECT_TRUE(s.cx.logged("episode: 0 is not running nor next"));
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

// What a training scout's learner is asked, in order (node/scout_learner.h).
struct LearnerCall {
  std::string what;  // act, learn, checkpoint, model
  Fields observation, next;
  int action = -1;
  float reward = 0;
  bool done = false;
  double epsilon = 0;
  long episodes = 0;
};

class RecordingLearner final : public node::ScoutLearner {
 public:
  explicit RecordingLearner(std::vector<LearnerCall>& calls) : calls_(calls) {}
  Action act(const Fields& observation, double epsilon) override {
    calls_.push_back({"act", observation, {}, -1, 0, false, epsilon, 0});
    return Action::Right;
  }
  void learn(const Fields& o, Action a, float reward, const Fields& next, bool done) override {
    calls_.push_back({"learn", o, next, action_index(a), reward, done, 0, 0});
  }
  void checkpoint(long episodes) override { calls_.push_back({"checkpoint", {}, {}, -1, 0, false, 0, episodes}); }
  long resumed_at() const override { return 0; }
  void save_model(long episodes) override { calls_.push_back({"model", {}, {}, -1, 0, false, 0, episodes}); }

 private:
  std::vector<LearnerCall>& calls_;
};

TEST(ScoutNode, ATrainingScoutLearnsEveryTransitionAndAnswersTheLastFrame) {
  std::vector<LearnerCall> calls;
  std::optional<uint64_t> built_with;
  node::ScoutSettings st = settings(EvalMode::Norm);
  st.nets.clear();  // a training scout has no network but its learner's
  st.learner = [&](uint64_t seed) {
    built_with = seed;
    return std::make_unique<RecordingLearner>(calls);
  };
  st.checkpoint_every = 2;
  Driven<ScoutNode> s(std::move(st));
  s.node.start(s.cx);
  ReferenceGuide guide(EvalMode::Norm);
  World w(shipped_config().world);
  const uint64_t learners = learners_seed(5);
  auto start = [&](uint32_t episode, double epsilon) {
    wire::EpisodeControl c = control(ControlKind::Start, node::kRoleEnvServer, episode, learners);
    c.epsilon = epsilon;
    s.give(ScoutNode::kControl, c, kEnv);
  };
  auto frame = [&](uint32_t episode, uint32_t step, int reward, wire::Ending ending) {
    wire::LinkFrame f = guide.frame(state_of(w, episode, step, reward));
    f.ending = static_cast<uint8_t>(ending);
    s.cx.clear();
    s.give(ScoutNode::kFrames, f);
  };
  auto observed = [&] {
    Fields f;
    w.observe(f);
    return f;
  };
  w.reset(episode_seed(SeedStream::Train, 5, 0));
  start(0, 0.5);
  EXPECT_EQ(built_with, learner_seed(learners, 0));
  frame(0, 0, 0, wire::Ending::Running);
  const Fields o0 = observed();
  EXPECT_EQ(s.cx.only<wire::ScoutAction>(ScoutNode::kAction).action, action_index(Action::Right));
  w.step({Action::Right, Action::Stay});
  frame(0, 1, -3, wire::Ending::Running);
  const Fields o1 = observed();
  w.step({Action::Right, Action::Stay});
  frame(0, 2, 7, wire::Ending::Done);
  const Fields o2 = observed();
  const auto answer = s.cx.only<wire::ScoutAction>(ScoutNode::kAction);
  EXPECT_EQ(answer.step, 2u);
  EXPECT_EQ(answer.action, action_index(Action::Stay));
  ASSERT_EQ(calls.size(), 4u) << "the last frame asks for no action";
  EXPECT_EQ(calls[0].what, "act");
  EXPECT_EQ(calls[0].observation, o0);
  EXPECT_DOUBLE_EQ(calls[0].epsilon, 0.5);
  EXPECT_EQ(calls[1].what, "learn");
  EXPECT_EQ(calls[1].observation, o0);
  EXPECT_EQ(calls[1].action, action_index(Action::Right));
  EXPECT_EQ(calls[1].reward, -3);
  EXPECT_EQ(calls[1].next, o1);
  EXPECT_FALSE(calls[1].done);
  EXPECT_EQ(calls[2].what, "act");
  EXPECT_EQ(calls[3].what, "learn");
  EXPECT_EQ(calls[3].observation, o1);
  EXPECT_EQ(calls[3].reward, 7);
  EXPECT_EQ(calls[3].next, o2);
  EXPECT_TRUE(calls[3].done);
  // Nothing is due after the last frame: no step acted on as erased before START.
  s.cx.clear();
  EXPECT_TRUE(s.fire());
  EXPECT_TRUE(s.cx.on<wire::ScoutAction>(ScoutNode::kAction).empty());
  // A NEXT: episode 0's END and episode 1's START, with episode 1's ε.
  wire::EpisodeControl next = control(ControlKind::Next, node::kRoleEnvServer, 0, learners);
  next.epsilon = 0.25;
  s.give(ScoutNode::kControl, next, kEnv);
  // A capped episode's last transition is not terminal; checkpoints every 2 episodes.
  w.reset(episode_seed(SeedStream::Train, 5, 1));
  frame(1, 0, 0, wire::Ending::Running);
  ASSERT_EQ(calls.back().what, "act");
  EXPECT_DOUBLE_EQ(calls.back().epsilon, 0.25);
  w.step({Action::Right, Action::Stay});
  frame(1, 1, -1, wire::Ending::Capped);
  s.give(ScoutNode::kControl, control(ControlKind::End, node::kRoleEnvServer, 1, learners), kEnv);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back().what, "learn");
  EXPECT_FALSE(calls.back().done) << "a capped episode's last state is not terminal";
  calls.clear();
  start(2, 0.1);
  s.node.stop(s.cx);
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0].what, "checkpoint");
  EXPECT_EQ(calls[0].episodes, 2);
  EXPECT_EQ(calls[1].what, "checkpoint");
  EXPECT_EQ(calls[2].what, "model");
  EXPECT_EQ(calls[2].episodes, 2);
}

TEST(ScoutNode, AnEvaluatingScoutDropsAFrameThatSaysTheEpisodeEnded) {
  TestScout s;
  s.start_episode(0);
  wire::LinkFrame f = s.frame(0, 0);
  f.ending = static_cast<uint8_t>(wire::Ending::Done);
  s.cx.clear();
  s.give(ScoutNode::kFrames, f);
  EXPECT_TRUE(s.cx.on<wire::ScoutAction>(ScoutNode::kAction).empty());
  EXPECT_TRUE(s.cx.logged("ending: 1, but only a training run's last frames end"));
}

}  // namespace
