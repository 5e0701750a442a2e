#include "gs/learn/dqn.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <deque>

#include "gs/base/rng.h"
#include "gs/learn/trainer.h"
#include "gs/sim/evaluation.h"
#include "gs/world/world.h"

namespace gs {
namespace {

Fields random_fields(Rng& rng, int n, int grid) {
  Fields f(static_cast<size_t>(n));
  for (auto& v : f) v = static_cast<uint8_t>(rng.uniform(static_cast<uint32_t>(grid)));
  return f;
}

DqnLearner trained_a_little(const std::vector<int>& hidden, double input_scale) {
  DqnParams p;
  p.hidden = hidden;
  p.input_scale = input_scale;
  DqnLearner learner(10, kActionCount, p, 7);
  Rng rng(8);
  for (int i = 0; i < 300; ++i) {
    learner.remember(random_fields(rng, 10, 5), action_from_index(static_cast<int>(rng.uniform(5))),
                     static_cast<float>(rng.uniform(20)) - 10, random_fields(rng, 10, 5), rng.uniform(4) == 0);
    learner.optimize();
  }
  return learner;
}

TEST(DqnLearner, EigenForwardAgreesWithLibTorch) {
  for (const auto& hidden : {std::vector<int>{128, 128}, std::vector<int>{256, 128, 128}}) {
    const DqnLearner learner = trained_a_little(hidden, 0.25);
    const QNetwork net = learner.network();  // Eigen, input scale folded into layer 0
    Rng rng(9);
    std::vector<Fields> inputs;
    for (int i = 0; i < 1000; ++i) inputs.push_back(random_fields(rng, 10, 5));
    const std::vector<float> torch_q = learner.q_values(inputs);
    for (size_t i = 0; i < inputs.size(); ++i) {
      float x[10], q[kActionCount];
      for (int k = 0; k < 10; ++k) x[k] = inputs[i][static_cast<size_t>(k)];
      net.evaluate(x, q);
      const float* t = &torch_q[i * kActionCount];
      for (int a = 0; a < kActionCount; ++a)
        ASSERT_NEAR(q[a], t[a], 1e-5 * std::max(1.0f, std::fabs(t[a]))) << "input " << i << " action " << a;
      ASSERT_EQ(argmax(q, kActionCount), argmax(t, kActionCount)) << "input " << i;
    }
  }
}

TEST(DqnLearner, OptimisingChangesTheNetworkTowardsTheTarget) {
  // One transition, repeated: Q(s, a) must approach the terminal reward.
  DqnParams p;
  p.batch = 4;
  p.replay = 4;
  DqnLearner learner(10, kActionCount, p, 1);
  const Fields s = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4};
  for (int i = 0; i < 4; ++i) learner.remember(s, Action::Down, 9.0f, s, true);
  for (int i = 0; i < 400; ++i) learner.optimize();
  EXPECT_NEAR(learner.q_values({s})[action_index(Action::Down)], 9.0f, 0.1f);
  EXPECT_EQ(learner.optimize_steps(), 400);
}

TEST(Epsilon, DecaysPerEpisodeAsTheReportSays) {
  EXPECT_DOUBLE_EQ(epsilon_for(0, 0.9, 0.05, 16000), 0.9);
  EXPECT_NEAR(epsilon_for(16000, 0.9, 0.05, 16000), 0.05 + 0.85 / std::exp(1.0), 1e-12);
  EXPECT_NEAR(epsilon_for(1000000, 0.9, 0.05, 16000), 0.05, 1e-12);
}

// Shortest number of steps for one scout to reach the treat around the guide.
int shortest(Cell from, Cell to, Cell guide, int grid) {
  std::vector<int> dist(static_cast<size_t>(grid * grid), -1);
  std::deque<Cell> q{from};
  dist[static_cast<size_t>(from.row * grid + from.col)] = 0;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    if (c == to) return dist[static_cast<size_t>(c.row * grid + c.col)];
    for (int a = 0; a < 4; ++a) {
      const auto n = moved(c, action_from_index(a), grid);
      if (!n || *n == guide || dist[static_cast<size_t>(n->row * grid + n->col)] >= 0) continue;
      dist[static_cast<size_t>(n->row * grid + n->col)] = dist[static_cast<size_t>(c.row * grid + c.col)] + 1;
      q.push_back(*n);
    }
  }
  return -1;
}

TEST(Trainer, LearnsANearOptimalPolicyOnATinyWorld) {
  const WorldSpec tiny{Scenario::FindingTreat, 3, 1, 1, {}};
  TrainSpec spec;
  spec.episodes = 3000;
  spec.epsilon_decay = 500;
  spec.dqn.input_scale = 0.5;
  Trainer trainer(tiny, spec, SeedSpec{3});
  std::atomic<bool> stop{false};
  trainer.run(stop, [](const TrainProgress&) {});
  const auto net = std::make_shared<const QNetwork>(trainer.networks()[0]);
  GreedyPolicy policy(net, EscapeRule{false, 1}, 0);
  World world(tiny);
  Fields obs;
  long steps = 0, optimum = 0;
  const int episodes = 300;
  for (int e = 0; e < episodes; ++e) {
    world.reset(episode_seed(SeedStream::Eval, 1, static_cast<uint64_t>(e)));
    optimum += shortest(world.scouts()[0], world.items()[0], world.guide(), 3);
    policy.begin_episode(static_cast<uint64_t>(e));
    int t = 0;
    for (; t < 50 && !world.done(); ++t) {
      world.observe(obs);
      world.step({policy.act(obs)});
    }
    ASSERT_TRUE(world.done()) << "episode " << e << " did not finish in 50 steps";
    steps += t;
  }
  EXPECT_LE(static_cast<double>(steps), 1.05 * static_cast<double>(optimum));
}

TEST(Trainer, IsDeterministicBySeedAndResumesBitForBit) {
  const WorldSpec world = WorldSpec::finding_treat();
  TrainSpec spec;
  spec.episodes = 60;
  spec.dqn.batch = 16;
  std::atomic<bool> stop{false};
  auto quiet = [](const TrainProgress&) {};
  Trainer straight(world, spec, SeedSpec{5});
  straight.run(stop, quiet);

  TrainSpec first_half = spec;
  first_half.episodes = 25;
  Trainer a(world, first_half, SeedSpec{5});
  a.run(stop, quiet);
  const std::string path = ::testing::TempDir() + "/trainer_checkpoint.safetensors";
  a.save_checkpoint(path);
  Trainer b(world, spec, SeedSpec{5});
  b.load_checkpoint(path);
  EXPECT_EQ(b.episodes_done(), 25);
  b.run(stop, quiet);

  EXPECT_EQ(b.episode_steps(), straight.episode_steps());
  const auto n1 = straight.networks(), n2 = b.networks();
  for (size_t i = 0; i < n1.size(); ++i)
    for (size_t k = 0; k < n1[i].layers().size(); ++k)
      ASSERT_EQ(n1[i].layers()[k].weight, n2[i].layers()[k].weight) << "scout " << i << " layer " << k;

  Trainer other_seed(world, spec, SeedSpec{6});
  EXPECT_THROW(other_seed.load_checkpoint(path), std::runtime_error);
}

// Training through the channel (train.channel).
TrainSpec short_run(int episodes) {
  TrainSpec spec;
  spec.episodes = episodes;
  spec.max_steps = 120;
  spec.dqn.batch = 16;
  spec.dqn.input_scale = 0.25;
  return spec;
}

TrainSpec through(TrainSpec spec, double p, ChannelHandling handling, const char* model = "bsc") {
  spec.channel.enabled = true;
  spec.channel.channel.model = model;
  spec.channel.channel.p = p;
  spec.channel.handling = handling;
  return spec;
}

std::unique_ptr<Trainer> trained(const TrainSpec& spec, uint64_t seed = 5, uint64_t noise = 3) {
  auto t = std::make_unique<Trainer>(WorldSpec::finding_treat(), spec, SeedSpec{seed, 1, noise});
  std::atomic<bool> stop{false};
  t->run(stop, [](const TrainProgress&) {});
  return t;
}

bool same_weights(const Trainer& a, const Trainer& b) {
  const auto n1 = a.networks(), n2 = b.networks();
  if (n1.size() != n2.size()) return false;
  for (size_t i = 0; i < n1.size(); ++i)
    for (size_t k = 0; k < n1[i].layers().size(); ++k)
      if (n1[i].layers()[k].weight != n2[i].layers()[k].weight || n1[i].layers()[k].bias != n2[i].layers()[k].bias)
        return false;
  return true;
}

// At p = 0 the pipeline delivers what the noise-free link does: with no handling
// (one copy, no check: mode noised's link) the same decoded frame; with the paper's
// (V = 5 identical copies voted, the CRC passes, the recoverer passes a message that
// passed unchanged) the same again. So the learners see the same (o, a, r, o', done)
// and the weights are the noise-free trainer's, bit for bit.
TEST(TrainerThroughTheChannel, AtPZeroIsTheNoiseFreeTrainer) {
  const TrainSpec spec = short_run(40);
  const auto noise_free = trained(spec);
  for (ChannelHandling handling : {ChannelHandling::None, ChannelHandling::Crc}) {
    SCOPED_TRACE(channel_handling_name(handling));
    const auto channel = trained(through(spec, 0.0, handling));
    EXPECT_EQ(channel->episode_steps(), noise_free->episode_steps());
    EXPECT_TRUE(same_weights(*channel, *noise_free));
  }
}

TEST(TrainerThroughTheChannel, IsDeterministicBySeedAndTheNoiseMatters) {
  const TrainSpec spec = through(short_run(40), 0.1, ChannelHandling::Crc);
  const auto a = trained(spec), b = trained(spec);
  EXPECT_EQ(a->episode_steps(), b->episode_steps());
  EXPECT_TRUE(same_weights(*a, *b));
  EXPECT_FALSE(same_weights(*a, *trained(spec, 5, 4)));  // another noise seed
  EXPECT_FALSE(same_weights(*a, *trained(short_run(40))));
  EXPECT_THROW(a->save_checkpoint(::testing::TempDir() + "/no.safetensors"), std::logic_error);
}

// What a learner stores is its own receiver's decoding: with no handling over a BSC,
// each coordinate byte and the reward byte arrive wrong with probability 1 - (1 - p)^8,
// independently per scout; with the paper's handling far less often.
TEST(TrainerThroughTheChannel, LearnersStoreWhatTheirReceiversDecoded) {
  const double p = 0.05, expected = 1 - std::pow(1 - p, 8);
  for (ChannelHandling handling : {ChannelHandling::None, ChannelHandling::Crc}) {
    SCOPED_TRACE(channel_handling_name(handling));
    Trainer t(WorldSpec::finding_treat(), through(short_run(20), p, handling), SeedSpec{5, 1, 3});
    long fields = 0, wrong_fields = 0, rewards = 0, wrong_rewards = 0, scouts_disagree = 0;
    std::vector<Fields> seen(2);
    t.observe_transitions([&](int scout, const Fields& state, const Message& now, Action, const Message& next,
                              const StepOutcome& out) {
      ASSERT_EQ(next.fields.size(), state.size());
      for (size_t k = 0; k < state.size(); ++k) wrong_fields += next.fields[k] != state[k] ? 1 : 0;
      fields += static_cast<long>(state.size());
      wrong_rewards += next.reward != out.reward ? 1 : 0;
      ++rewards;
      EXPECT_EQ(now.fields.size(), state.size());
      seen[static_cast<size_t>(scout)] = next.fields;
      if (scout == 1) scouts_disagree += seen[0] != seen[1] ? 1 : 0;
    });
    std::atomic<bool> stop{false};
    t.run(stop, [](const TrainProgress&) {});
    const double field_rate = static_cast<double>(wrong_fields) / static_cast<double>(fields);
    const double reward_rate = static_cast<double>(wrong_rewards) / static_cast<double>(rewards);
    ASSERT_GT(rewards, 1000);
    if (handling == ChannelHandling::None) {
      const double sd = std::sqrt(expected * (1 - expected) / static_cast<double>(fields));
      EXPECT_NEAR(field_rate, expected, 5 * sd) << wrong_fields << " of " << fields;
      EXPECT_NEAR(reward_rate, expected, 5 * std::sqrt(expected * (1 - expected) / static_cast<double>(rewards)));
      EXPECT_GT(scouts_disagree, rewards / 4);  // each scout's own noise
    } else {
      EXPECT_GT(field_rate, 0.0);
      EXPECT_LT(field_rate, expected / 10);
    }
  }
}

TEST(QNetwork, SurvivesTheModelFileRoundTrip) {
  const QNetwork net = trained_a_little({128, 128}, 0.25).network();
  const std::string path = ::testing::TempDir() + "/scout1.safetensors";
  write_tensor_file(path, net.to_tensors());
  const QNetwork back = QNetwork::from_tensors(read_tensor_file(path), path);
  for (size_t k = 0; k < net.layers().size(); ++k) {
    EXPECT_EQ(back.layers()[k].weight, net.layers()[k].weight);
    EXPECT_EQ(back.layers()[k].bias, net.layers()[k].bias);
  }
}

}  // namespace
}  // namespace gs
