// Training in the processes' nodes (no DDS: the four wired by topic, zero latency)
// gives gs-train's networks bit for bit: noise-free, and through the channel with
// either handling. Each scout node learns with the DqnScoutLearner gs-scout runs;
// its model file is compared byte for byte with the one gs-train's Trainer writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "dqn_scout_learner.h"
#include "gs/base/rng.h"
#include "gs/learn/trainer.h"
#include "model_folder/model_folder.h"
#include "wired_nodes.h"

namespace {

using namespace gs;
using namespace gs::nodetest;
namespace fs = std::filesystem;

Config training_config(bool channel, ChannelHandling handling) {
  Config c = load_config(std::string(GS_SOURCE_DIR) + "/configs/finding_treat.yaml");
  c.train.episodes = 120;
  c.train.epsilon_decay = 40;  // from exploring to acting greedily within the run
  c.train.max_steps = 60;      // some episodes end capped
  c.train.dqn.replay = 2000;
  c.train.channel.enabled = channel;
  c.train.channel.channel.p = 0.1;
  c.train.channel.handling = handling;
  return c;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The nodes as the processes build them with --train (node/process.cpp's training options).
std::unique_ptr<WiredNodes> training_nodes(const Config& c, const std::string& dir) {
  node::EnvServerSettings es;
  es.world = c.world;
  es.config_source = c.source;
  es.mode = train_mode(c.train);
  const ChannelSpec channel = c.train.channel.enabled ? c.train.channel.channel : c.channel;
  es.p = mode_p(es.mode, channel.p);
  es.seed = c.seeds.train;
  es.episodes = c.train.episodes;
  es.max_steps = c.train.max_steps;
  es.train = c.train;
  return std::make_unique<WiredNodes>(c, es, channel, train_noise_seed(c.seeds.noise), [&](node::ScoutSettings& s) {
    s.learner = node::dqn_scout_learner(
        c, s.id, {dir + "/scout" + std::to_string(s.id) + ".checkpoint", model_folder::scout_path(dir, s.id), false});
    s.checkpoint_every = 50;
  });
}

// (train.channel enabled, its handling)
class TrainWired : public ::testing::TestWithParam<std::tuple<bool, ChannelHandling>> {};

TEST_P(TrainWired, TheScoutsLearnGsTrainsNetworksBitForBit) {
  const auto [channel, handling] = GetParam();
  const Config c = training_config(channel, handling);
  const fs::path dir = fs::path(::testing::TempDir()) / ("train_wired_" + std::to_string(::getpid()) + "_" +
                                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir / "nodes");
  fs::create_directories(dir / "gs-train");
  const auto nodes = training_nodes(c, (dir / "nodes").string());
  nodes->run();

  Trainer trainer(c.world, c.train, c.seeds, c.link);
  std::atomic<bool> stop{false};
  trainer.run(stop, [](const TrainProgress&) {});
  model_folder::write_models((dir / "gs-train").string(), c, trainer.networks(), trainer.episodes_done());

  const auto& runs = nodes->env->runs();
  ASSERT_EQ(runs.size(), static_cast<size_t>(c.train.episodes));
  int capped = 0;
  for (size_t e = 0; e < runs.size(); ++e) {
    EXPECT_EQ(runs[e].steps, trainer.episode_steps()[e]) << "episode " << e;
    EXPECT_EQ(runs[e].missed, 0) << "episode " << e;
    capped += runs[e].capped;
  }
  EXPECT_GT(capped, 0) << "no episode was cut at the step cap: that ending is not tested";
  for (int id = 1; id <= c.world.scouts; ++id) {
    const std::string name = "scout" + std::to_string(id) + ".safetensors";
    const std::string ours = bytes_of((dir / "nodes" / name).string());
    ASSERT_FALSE(ours.empty()) << "scout " << id << " wrote no network";
    EXPECT_TRUE(ours == bytes_of((dir / "gs-train" / name).string())) << name << " differs from gs-train's";
    EXPECT_TRUE(fs::exists(dir / "nodes" / ("scout" + std::to_string(id) + ".checkpoint"))) << "no checkpoint";
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(NoiseFreeAndThroughTheChannel, TrainWired,
                         ::testing::Values(std::make_tuple(false, ChannelHandling::Crc),
                                           std::make_tuple(true, ChannelHandling::Crc),
                                           std::make_tuple(true, ChannelHandling::None)),
                         [](const auto& i) {
                           if (!std::get<0>(i.param)) return std::string("noise_free");
                           return std::string("channel_") + channel_handling_name(std::get<1>(i.param));
                         });

}  // namespace
