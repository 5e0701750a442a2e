// The four nodes wired together by topic (no DDS, zero latency): every mode's
// episodes equal gs-eval's evaluate() for the same seeds, length, return and digest.
#include <gtest/gtest.h>

#include "wired_nodes.h"

namespace {

using namespace gs;
using namespace gs::nodetest;

constexpr uint64_t kSeed = 3;
constexpr int kEpisodes = 20, kMaxSteps = 200;

// (mode, the channel's p)
class NodesWired : public ::testing::TestWithParam<std::tuple<EvalMode, double>> {};

TEST_P(NodesWired, EpisodesEqualGsEvals) {
  const Config& c = shipped_config();
  const auto [mode, channel_p] = GetParam();
  const double p = mode_p(mode, channel_p);

  node::EnvServerSettings es;
  es.world = c.world;
  es.config_source = c.source;
  es.mode = mode;
  es.p = p;
  es.seed = kSeed;
  es.episodes = kEpisodes;
  es.max_steps = kMaxSteps;
  WiredNodes nodes(c, es, c.channel, c.seeds.noise, [&](node::ScoutSettings& s) {
    if (mode_needs_model(mode)) s.nets = shipped_nets();
  });
  nodes.run();

  EvalSpec spec;
  spec.modes = {mode};
  spec.ps = {channel_p};
  spec.episodes = kEpisodes;
  spec.max_steps = kMaxSteps;
  spec.seed = kSeed;
  spec.noise_seed = c.seeds.noise;
  spec.threads = 1;
  spec.channel = c.channel;
  const std::vector<EvalRow> rows =
      evaluate(c.world, c.link, mode_needs_model(mode) ? shipped_nets() : std::vector<std::shared_ptr<const QNetwork>>{},
               spec, [](const EvalProgress&) {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].p, p);
  const auto& runs = nodes.env->runs();
  ASSERT_EQ(runs.size(), static_cast<size_t>(kEpisodes));
  for (int e = 0; e < kEpisodes; ++e) {
    const EpisodeRecord& r = runs[static_cast<size_t>(e)];
    EXPECT_EQ(r.episode, static_cast<uint32_t>(e));
    EXPECT_EQ(r.steps, rows[0].episode_steps[static_cast<size_t>(e)]) << "episode " << e;
    EXPECT_EQ(r.team_return, rows[0].episode_returns[static_cast<size_t>(e)]) << "episode " << e;
    EXPECT_EQ(r.play_digest, rows[0].episode_digests[static_cast<size_t>(e)]) << "episode " << e;
    EXPECT_EQ(r.missed, 0);
    EXPECT_FALSE(r.aborted);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMode, NodesWired,
                         ::testing::Combine(::testing::ValuesIn(all_modes()), ::testing::Values(0.1, 0.3)),
                         [](const auto& i) {
                           return std::string(mode_name(std::get<0>(i.param))) + "_p" +
                                  std::to_string(static_cast<int>(std::get<1>(i.param) * 10));
                         });

}  // namespace
