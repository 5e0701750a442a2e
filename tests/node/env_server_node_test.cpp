// The env server's node driven directly: the roll call, START and the first state,
// lockstep steps against a World of its own, missing actions, the journal resume.
#include "env_server_node.h"

#include "fake_context.h"
#include "gs/base/rng.h"
#include "roles.h"

namespace {

using namespace gs;
using namespace gs::nodetest;
using node::EnvServerNode;
using wire::ControlKind;

constexpr uint64_t kSeed = 7;

node::EnvServerSettings settings(long episodes = 3, int max_steps = 50) {
  node::EnvServerSettings s;
  s.world = shipped_config().world;
  s.config_source = shipped_config().source;
  s.p = 0.1;
  s.seed = kSeed;
  s.episodes = episodes;
  s.max_steps = max_steps;
  return s;
}

World reference_world(uint32_t episode) {
  World w(shipped_config().world);
  w.reset(episode_seed(SeedStream::Eval, kSeed, episode));
  return w;
}

wire::ScoutAction action(uint32_t step, uint16_t scout, Action a, uint32_t episode = 0) {
  return {episode, step, scout, static_cast<uint8_t>(action_index(a))};
}

struct EnvServer : Driven<EnvServerNode> {
  explicit EnvServer(const node::EnvServerSettings& s, EpisodeStore& store) : Driven(s, store) { node.start(cx); }
  void say_ready(uint16_t role) { give(EnvServerNode::kControlIn, control(ControlKind::Ready, role)); }
  void all_ready() {
    for (uint16_t r : {node::kRoleGuide, node::kRoleProxy, uint16_t{1}, uint16_t{2}}) say_ready(r);
  }
  void act(uint32_t step, Action a1, Action a2) {
    give(EnvServerNode::kActions, action(step, 1, a1));
    give(EnvServerNode::kActions, action(step, 2, a2));
  }
  std::vector<wire::WorldState> states() const { return cx.on<wire::WorldState>(EnvServerNode::kState); }
  std::vector<wire::EpisodeControl> controls() const { return cx.on<wire::EpisodeControl>(EnvServerNode::kControlOut); }
  std::vector<wire::EpisodeControl> run_controls() const {
    return cx.on<wire::EpisodeControl>(EnvServerNode::kRunControlOut);
  }
};

void expect_state(const wire::WorldState& s, const World& w, uint32_t episode, uint32_t step, int reward) {
  const wire::WorldState want = state_of(w, episode, step, reward);
  EXPECT_EQ(s.episode, want.episode);
  EXPECT_EQ(s.step, want.step);
  EXPECT_EQ(s.reward, want.reward);
  EXPECT_EQ(s.items_in_play, want.items_in_play);
  EXPECT_EQ(s.fields, want.fields);
}

TEST(EnvServerNode, StartsOnlyOnceGuideProxyAndEveryScoutAreReady) {
  MemoryEpisodeStore store;
  EnvServer env(settings(), store);
  env.say_ready(node::kRoleGuide);
  env.say_ready(node::kRoleProxy);
  env.say_ready(1);
  env.say_ready(1);   // twice is once
  env.say_ready(3);   // no such scout
  env.say_ready(node::kRoleEnvServer);
  EXPECT_TRUE(env.cx.writes.empty());
  EXPECT_TRUE(env.cx.stopped.empty());
  env.say_ready(2);
  ASSERT_EQ(env.cx.writes.size(), 3u);
  const auto start = env.controls();
  ASSERT_EQ(start.size(), 1u);
  EXPECT_EQ(start[0].kind, static_cast<uint8_t>(ControlKind::Start));
  EXPECT_EQ(start[0].sender, node::kRoleEnvServer);
  EXPECT_EQ(start[0].episode, 0u);
  EXPECT_EQ(start[0].seed, policy_seed(kSeed));
  EXPECT_NE(start[0].seed, kSeed);
  // The state before START: the guide encodes it while the scouts hear the episode begin.
  EXPECT_EQ(env.cx.writes[0].port, EnvServerNode::kState);
  EXPECT_EQ(env.cx.writes[1].port, EnvServerNode::kControlOut);
  // The same START for the guide and the proxy, on their topic: the run has begun.
  const auto run_start = env.run_controls();
  ASSERT_EQ(run_start.size(), 1u);
  EXPECT_EQ(run_start[0].kind, static_cast<uint8_t>(ControlKind::Start));
  EXPECT_EQ(run_start[0].episode, 0u);
  EXPECT_EQ(run_start[0].seed, start[0].seed);
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], reference_world(0), 0, 0, 0);
  EXPECT_EQ(env.cx.stopped, std::set<int>{EnvServerNode::kControlIn});
  // Once running, a READY (or its own START coming back) changes nothing.
  env.cx.clear();
  env.say_ready(1);
  env.give(EnvServerNode::kControlIn, start[0]);
  EXPECT_TRUE(env.cx.writes.empty());
}

TEST(EnvServerNode, AStepWithEveryActionStepsTheWorld) {
  MemoryEpisodeStore store;
  EnvServer env(settings(), store);
  env.all_ready();
  World w = reference_world(0);
  const std::vector<std::vector<Action>> plays = {{Action::Right, Action::Down}, {Action::Up, Action::Left}};
  for (uint32_t t = 0; t < plays.size(); ++t) {
    env.cx.clear();
    env.give(EnvServerNode::kActions, action(t, 1, plays[t][0]));
    EXPECT_TRUE(env.cx.writes.empty()) << "stepped before scout 2 acted";
    env.give(EnvServerNode::kActions, action(t, 2, plays[t][1]));
    const StepOutcome out = w.step(plays[t]);
    ASSERT_FALSE(out.done);
    ASSERT_EQ(env.states().size(), 1u);
    expect_state(env.states()[0], w, 0, t + 1, out.reward);
  }
}

TEST(EnvServerNode, AMissingActionIsStayCountedAndItsScoutIsNotWaitedFor) {
  MemoryEpisodeStore store;
  EnvServer env(settings(1, 3), store);
  env.all_ready();
  World w = reference_world(0);
  env.cx.clear();
  env.give(EnvServerNode::kActions, action(0, 1, Action::Right));
  ASSERT_EQ(env.node.next_timer(), Time(2s));  // the step timeout from the state's publication
  env.cx.set_now(1999ms);
  env.node.on_timer(env.cx);
  EXPECT_TRUE(env.cx.writes.empty());
  env.fire();
  EXPECT_TRUE(env.cx.logged("scout 2 missing at episode 0 step 0 (no action in 2000 ms): it stays until it acts again"));
  int reward = w.step({Action::Right, Action::Stay}).reward;
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], w, 0, 1, reward);
  // Step 1: scout 2 is absent, scout 1's action alone steps the world.
  env.cx.clear();
  env.give(EnvServerNode::kActions, action(1, 1, Action::Down));
  reward = w.step({Action::Down, Action::Stay}).reward;
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], w, 0, 2, reward);
  // Step 2: scout 2 is back; both are waited for again.
  env.cx.clear();
  env.give(EnvServerNode::kActions, action(2, 2, Action::Up));
  EXPECT_TRUE(env.cx.logged("scout 2 back at episode 0 step 2"));
  EXPECT_TRUE(env.states().empty());
  env.give(EnvServerNode::kActions, action(2, 1, Action::Left));
  const StepOutcome last = w.step({Action::Left, Action::Up});
  ASSERT_FALSE(last.done);
  // The cap (3 steps) ends the only episode: END counts the two STAYs of scout 2.
  const auto end = env.controls();
  ASSERT_EQ(end.size(), 1u);
  EXPECT_EQ(end[0].kind, static_cast<uint8_t>(ControlKind::End));
  EXPECT_EQ(end[0].seed, policy_seed(kSeed));
  EXPECT_EQ(end[0].steps, 3u);
  EXPECT_TRUE(end[0].capped);
  EXPECT_EQ(end[0].missed_actions, 2u);
  ASSERT_EQ(store.records().size(), 1u);
  EXPECT_EQ(store.records()[0].missed, 2);
  EXPECT_EQ(store.records()[0].play_digest, w.play_digest());
  EXPECT_EQ(store.records()[0].team_return, env.node.runs()[0].team_return);
  EXPECT_EQ(env.cx.exit_code(), 0);
}

TEST(EnvServerNode, WithAbortOnMissingTheEpisodeEndsAborted) {
  MemoryEpisodeStore store;
  node::EnvServerSettings s = settings();
  s.abort_on_missing = true;
  EnvServer env(s, store);
  env.all_ready();
  env.cx.clear();
  env.give(EnvServerNode::kActions, action(0, 2, Action::Down));
  env.fire();
  ASSERT_EQ(store.records().size(), 1u);
  EXPECT_TRUE(store.records()[0].aborted);
  EXPECT_FALSE(store.records()[0].capped);
  EXPECT_EQ(store.records()[0].steps, 0);
  EXPECT_EQ(store.records()[0].missed, 1);
  const auto c = env.controls();  // one NEXT: END of episode 0, START of episode 1
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, static_cast<uint8_t>(ControlKind::Next));
  EXPECT_EQ(c[0].episode, 0u);
  EXPECT_EQ(c[0].missed_actions, 1u);
  EXPECT_EQ(c[0].seed, policy_seed(kSeed));
  EXPECT_TRUE(env.run_controls().empty()) << "a NEXT went to the guide and the proxy, which take no part in episodes";
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], reference_world(1), 1, 0, 0);  // the world was never stepped with STAY
}

TEST(EnvServerNode, ResumesFromTheStoreAtTheEpisodeAfterItsLast) {
  MemoryEpisodeStore store;
  store.open(node::journal_header(settings()));
  store.append(EpisodeRecord{0, 12, false, 3, 0, 111, false});
  store.append(EpisodeRecord{1, 9, false, 5, 0, 222, false});
  EnvServer env(settings(), store);
  EXPECT_EQ(env.node.resumed_from(), 2);
  EXPECT_TRUE(env.cx.logged("journal: 2 episodes done; going on from episode 2"));
  env.all_ready();
  const auto c = env.controls();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].episode, 2u);
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], reference_world(2), 2, 0, 0);
  ASSERT_EQ(env.node.runs().size(), 2u);
  EXPECT_EQ(env.node.runs()[1].play_digest, 222u);
}

TEST(EnvServerNode, AStoreHoldingTheWholeRunFinishesAtOnce) {
  MemoryEpisodeStore store;
  store.open(node::journal_header(settings(2)));
  store.append(EpisodeRecord{0, 12, false, 3, 0, 111, false});
  store.append(EpisodeRecord{1, 9, false, 5, 0, 222, false});
  EnvServer env(settings(2), store);
  env.all_ready();
  EXPECT_EQ(env.cx.exit_code(), 0);
  EXPECT_TRUE(env.controls().empty());
  EXPECT_TRUE(env.states().empty());
}

TEST(EnvServerNode, TheStoreRefusesAnotherRunsHeader) {
  MemoryEpisodeStore store;
  { EnvServer first(settings(), store); }
  node::EnvServerSettings other = settings();
  other.seed = kSeed + 1;
  EXPECT_THROW((EnvServer{other, store}), std::runtime_error);
  EXPECT_NO_THROW((EnvServer{settings(), store}));
}

TEST(EnvServerNode, GivesUpWithThreeWhenNotEveryoneIsReadyInTime) {
  MemoryEpisodeStore store;
  EnvServer env(settings(), store);
  env.say_ready(node::kRoleGuide);
  env.say_ready(1);
  ASSERT_EQ(env.node.next_timer(), Time(1s));
  env.fire();
  EXPECT_EQ(env.cx.logs.back(), "waiting for ready: not yet scout 2, proxy");
  EXPECT_FALSE(env.cx.exit_code());
  env.cx.set_now(60s);
  env.node.on_timer(env.cx);
  EXPECT_EQ(env.cx.logs.back(), "gave up: not every process became ready in 60 s (not yet scout 2, proxy)");
  EXPECT_EQ(env.cx.exit_code(), 3);
  EXPECT_TRUE(env.cx.writes.empty());
}

TEST(EnvServerNode, BadActionsAreDroppedNotApplied) {
  MemoryEpisodeStore store;
  EnvServer env(settings(), store);
  env.all_ready();
  env.cx.clear();
  env.give(EnvServerNode::kActions, action(0, 0, Action::Down));         // no scout 0
  env.give(EnvServerNode::kActions, action(0, 3, Action::Down));         // nor 3
  env.give(EnvServerNode::kActions, wire::ScoutAction{0, 0, 1, 9});      // no action 9
  env.give(EnvServerNode::kActions, action(1, 1, Action::Down));         // not the step in progress
  env.give(EnvServerNode::kActions, action(0, 2, Action::Down, 4));      // nor the episode
  EXPECT_TRUE(env.cx.writes.empty());
  EXPECT_TRUE(env.cx.logged("dropped a sample on gs/scout/action: scout: 0, not 1 to 2 (1 of this kind)"));
  EXPECT_TRUE(env.cx.logged("dropped a sample on gs/scout/action: scout: 3, not 1 to 2 (2 of this kind)"));
  EXPECT_TRUE(env.cx.logged("dropped a sample on gs/scout/action: action: 9, not 0 to 4 (1 of this kind)"));
  EXPECT_TRUE(env.cx.logged("episode/step: 0/1 is not the step in progress"));
  EXPECT_TRUE(env.cx.logged("episode/step: 4/0 is not the step in progress"));
  env.give(EnvServerNode::kActions, action(0, 1, Action::Left));
  env.give(EnvServerNode::kActions, action(0, 1, Action::Down));  // a second one from scout 1: the first stands
  EXPECT_TRUE(env.cx.writes.empty());
  env.give(EnvServerNode::kActions, action(0, 2, Action::Up));
  World w = reference_world(0);
  const int reward = w.step({Action::Left, Action::Up}).reward;
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], w, 0, 1, reward);
}

TEST(EnvServerNode, StopSaysShutdown) {
  MemoryEpisodeStore store;
  EnvServer env(settings(), store);
  env.node.stop(env.cx);
  // To the scouts after the last END, and to the guide and the proxy on their topic.
  for (const auto& c : {env.controls(), env.run_controls()}) {
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, static_cast<uint8_t>(ControlKind::Shutdown));
    EXPECT_EQ(c[0].sender, node::kRoleEnvServer);
  }
}

// Training: the worlds of the training stream, START with the learners' seed and the
// episode's ε, and each episode's last state sent (ending done or capped) and
// answered by every scout before END and the next START.
TEST(EnvServerNode, ATrainingRunSendsEachEpisodesLastStateAndWaitsForItsAnswers) {
  MemoryEpisodeStore store;
  node::EnvServerSettings s = settings(2, 1);  // one step an episode: each ends capped unless done
  s.train = TrainSpec{};
  s.train->epsilon_start = 0.8;
  s.train->epsilon_end = 0.1;
  s.train->epsilon_decay = 2;
  EnvServer env(s, store);
  env.all_ready();
  auto c = env.controls();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].seed, learners_seed(kSeed));
  EXPECT_DOUBLE_EQ(c[0].epsilon, 0.8);
  World w(shipped_config().world);
  w.reset(episode_seed(SeedStream::Train, kSeed, 0));
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], w, 0, 0, 0);
  EXPECT_EQ(env.states()[0].ending, static_cast<uint8_t>(wire::Ending::Running));
  env.cx.clear();
  env.act(0, Action::Right, Action::Down);
  const StepOutcome out = w.step({Action::Right, Action::Down});
  ASSERT_EQ(env.states().size(), 1u);
  expect_state(env.states()[0], w, 0, 1, out.reward);
  EXPECT_EQ(env.states()[0].ending, static_cast<uint8_t>(out.done ? wire::Ending::Done : wire::Ending::Capped));
  EXPECT_TRUE(env.controls().empty()) << "the episode ended before its last state was answered";
  env.give(EnvServerNode::kActions, action(1, 1, Action::Stay));
  EXPECT_TRUE(env.controls().empty());
  env.give(EnvServerNode::kActions, action(1, 2, Action::Stay));
  c = env.controls();
  ASSERT_EQ(c.size(), 1u);  // NEXT: episode 0's END, episode 1's START with its ε
  EXPECT_EQ(c[0].kind, static_cast<uint8_t>(ControlKind::Next));
  EXPECT_EQ(c[0].episode, 0u);
  EXPECT_EQ(c[0].steps, 1u);
  EXPECT_EQ(c[0].capped, !out.done);
  EXPECT_EQ(c[0].seed, learners_seed(kSeed));
  EXPECT_DOUBLE_EQ(c[0].epsilon, epsilon_for(1, 0.8, 0.1, 2));
  ASSERT_EQ(store.records().size(), 1u);
  EXPECT_EQ(store.records()[0].missed, 0);
}

}  // namespace
