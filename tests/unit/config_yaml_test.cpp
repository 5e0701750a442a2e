// to_yaml(config) parses back to the same config, field for field.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "gs/config/config.h"

namespace {

using gs::Config;

// Every field parse_config sets, but source and model_dir (which come from the file's name).
void expect_same(const Config& a, const Config& b) {
  EXPECT_EQ(a.world.scenario, b.world.scenario);
  EXPECT_EQ(a.world.grid, b.world.grid);
  EXPECT_EQ(a.world.scouts, b.world.scouts);
  EXPECT_EQ(a.world.items, b.world.items);
  EXPECT_EQ(a.world.rewards.step, b.world.rewards.step);
  EXPECT_EQ(a.world.rewards.treat, b.world.rewards.treat);
  EXPECT_EQ(a.world.rewards.remaining, b.world.rewards.remaining);
  EXPECT_EQ(a.world.rewards.collision, b.world.rewards.collision);
  EXPECT_EQ(a.world.rewards.distance, b.world.rewards.distance);
  EXPECT_EQ(a.world.rewards.done, b.world.rewards.done);

  EXPECT_EQ(a.link.check, b.link.check);
  EXPECT_EQ(a.link.adaptive, b.link.adaptive);
  if (!a.link.adaptive) {  // `copies:` holds either "adaptive" or the fixed count
    EXPECT_EQ(a.link.fixed_copies, b.link.fixed_copies);
  }
  EXPECT_EQ(a.link.adaptive_params.start, b.link.adaptive_params.start);
  EXPECT_EQ(a.link.adaptive_params.step, b.link.adaptive_params.step);
  EXPECT_EQ(a.link.adaptive_params.cap, b.link.adaptive_params.cap);
  EXPECT_EQ(a.link.adaptive_params.min_frames, b.link.adaptive_params.min_frames);
  EXPECT_EQ(a.link.adaptive_params.threshold, b.link.adaptive_params.threshold);
  EXPECT_EQ(a.link.adaptive_params.lower_at, b.link.adaptive_params.lower_at);
  EXPECT_EQ(a.link.adaptive_params.window, b.link.adaptive_params.window);
  EXPECT_EQ(a.link.adaptive_params.floor, b.link.adaptive_params.floor);
  EXPECT_EQ(a.link.recoverer.enabled, b.link.recoverer.enabled);
  EXPECT_EQ(a.link.recoverer.history, b.link.recoverer.history);
  EXPECT_EQ(a.link.recoverer.valid_weight, b.link.recoverer.valid_weight);

  EXPECT_EQ(a.channel.model, b.channel.model);
  EXPECT_EQ(a.channel.p, b.channel.p);

  EXPECT_EQ(a.seeds.train, b.seeds.train);
  EXPECT_EQ(a.seeds.eval, b.seeds.eval);
  EXPECT_EQ(a.seeds.noise, b.seeds.noise);

  const gs::TrainSpec &t = a.train, &u = b.train;
  EXPECT_EQ(t.method, u.method);
  EXPECT_EQ(t.imitation.rounds, u.imitation.rounds);
  EXPECT_EQ(t.imitation.episodes_per_round, u.imitation.episodes_per_round);
  EXPECT_EQ(t.imitation.epochs, u.imitation.epochs);
  EXPECT_EQ(t.imitation.batch, u.imitation.batch);
  EXPECT_EQ(t.imitation.lr, u.imitation.lr);
  EXPECT_EQ(t.imitation.expert_mix, u.imitation.expert_mix);
  EXPECT_EQ(t.imitation.expert, u.imitation.expert);
  EXPECT_EQ(t.imitation.joint, u.imitation.joint);
  EXPECT_EQ(t.imitation.optimal_sets, u.imitation.optimal_sets);
  EXPECT_EQ(t.imitation.symmetries, u.imitation.symmetries);
  EXPECT_EQ(t.episodes, u.episodes);
  EXPECT_EQ(t.max_steps, u.max_steps);
  EXPECT_EQ(t.threads, u.threads);
  EXPECT_EQ(t.epsilon_start, u.epsilon_start);
  EXPECT_EQ(t.epsilon_end, u.epsilon_end);
  EXPECT_EQ(t.epsilon_decay, u.epsilon_decay);
  EXPECT_EQ(t.dqn.hidden, u.dqn.hidden);
  EXPECT_EQ(t.dqn.lr, u.dqn.lr);
  EXPECT_EQ(t.dqn.batch, u.dqn.batch);
  EXPECT_EQ(t.dqn.gamma, u.dqn.gamma);
  EXPECT_EQ(t.dqn.tau, u.dqn.tau);
  EXPECT_EQ(t.dqn.replay, u.dqn.replay);
  EXPECT_EQ(t.dqn.grad_clip, u.dqn.grad_clip);
  EXPECT_EQ(t.dqn.input_scale, u.dqn.input_scale);
  EXPECT_EQ(t.dqn.reward_scale, u.dqn.reward_scale);
  EXPECT_EQ(t.channel.enabled, u.channel.enabled);
  if (t.channel.enabled) {  // a channel not trained through is not written
    EXPECT_EQ(t.channel.channel.model, u.channel.channel.model);
    EXPECT_EQ(t.channel.channel.p, u.channel.channel.p);
    EXPECT_EQ(t.channel.channel.burst, u.channel.channel.burst);
    EXPECT_EQ(t.channel.channel.depth, u.channel.channel.depth);
    EXPECT_EQ(t.channel.channel.period, u.channel.channel.period);
    EXPECT_EQ(t.channel.handling, u.channel.handling);
  }
}

Config round_trip(const Config& config) {
  const std::string yaml = to_yaml(config);
  SCOPED_TRACE(yaml);
  return gs::parse_config(yaml, "some/folder/config.yaml");
}

TEST(ConfigYaml, ShippedConfigsRoundTrip) {
  for (const char* file : {"/configs/finding_treat.yaml", "/configs/spread.yaml", "/models/finding_treat/config.yaml",
                           "/models/spread/config.yaml"}) {
    SCOPED_TRACE(file);
    const Config original = gs::load_config(GS_SOURCE_DIR + std::string(file));
    expect_same(original, round_trip(original));
  }
}

// Every field away from its default; doubles that need all 17 digits.
Config everything_changed() {
  Config c;
  c.world = gs::WorldSpec::spread();
  c.world.grid = 6;
  c.world.scouts = 3;
  c.world.items = 4;
  c.world.rewards = {-3, 7, -5, -4, -2.5, 250};
  c.link.check = gs::Check::SumComplement;
  c.link.adaptive = false;
  c.link.fixed_copies = 7;
  c.link.adaptive_params = {3, 4, 21, 9, 2.0 / 3.0, 0.1, 40, 2};
  c.link.recoverer = {false, 11, 5};
  c.channel.p = 0.1 + 0.2;  // 0.30000000000000004
  c.seeds = {std::numeric_limits<uint64_t>::max(), 9007199254740993ULL, 42};
  c.train.episodes = 1000000000L;  // the loader's maximum
  c.train.max_steps = 777;
  c.train.threads = 3;
  c.train.epsilon_start = 1.0;
  c.train.epsilon_end = 1e-7;
  c.train.epsilon_decay = 12345.678;
  c.train.dqn.hidden = {256, 64, 32, 7};
  c.train.dqn.lr = 1.0 / 3e4;
  c.train.dqn.batch = 256;
  c.train.dqn.gamma = 0.999;
  c.train.dqn.tau = 5e-4;
  c.train.dqn.replay = 123457;
  c.train.dqn.grad_clip = 0.1;
  c.train.dqn.input_scale = 1.0 / 7.0;
  c.train.dqn.reward_scale = 0.01;
  c.train.method = gs::TrainMethod::Imitation;
  c.train.imitation = {17, 12345, 3, 48, 1.0 / 3e3, 0.1 + 0.2, gs::ImitationExpert::Plan, true};
  return c;
}

// A DQN run through the channel (train.channel is the DQN's only).
Config through_the_channel() {
  Config c = everything_changed();
  c.train.method = gs::TrainMethod::Dqn;
  c.train.channel.enabled = true;
  c.train.channel.channel.p = 0.1 + 0.05;
  c.train.channel.handling = gs::ChannelHandling::None;
  return c;
}

TEST(ConfigYaml, TrainingThroughTheChannelRoundTrips) {
  for (const char* model : {"bsc", "gilbert_elliott", "fading", "erasure"}) {
    SCOPED_TRACE(model);
    Config c = through_the_channel();
    c.train.channel.channel.model = model;
    c.train.channel.channel.p = 0.2;
    if (std::string(model) == "gilbert_elliott") c.train.channel.channel.burst = 1.0 / 0.03;
    if (std::string(model) == "fading") {
      c.train.channel.channel.depth = 0.15;
      c.train.channel.channel.period = 77;
    }
    const Config back = round_trip(c);
    expect_same(c, back);
    EXPECT_TRUE(gs::says_the_same(c, back));
  }
  // Absent, it is not written: a noise-free run's config.yaml says what it said before.
  EXPECT_EQ(to_yaml(everything_changed()).find("  channel:"), std::string::npos);
}

TEST(ConfigYaml, EveryFieldChangedRoundTrips) {
  const Config c = everything_changed();
  expect_same(c, round_trip(c));
  Config sets = c;  // optimal sets go with the exact expert alone
  sets.train.imitation.expert = gs::ImitationExpert::Exact;
  sets.train.imitation.optimal_sets = true;
  sets.train.imitation.symmetries = true;
  expect_same(sets, round_trip(sets));
}

// Each channel model's own keys round trip too (expect_same compares p and the model;
// the shape of each model is here).
TEST(ConfigYaml, EveryChannelModelsShapeRoundTrips) {
  for (const char* model : {"gilbert_elliott", "fading", "erasure"}) {
    Config c = everything_changed();
    c.channel.model = model;
    c.channel.p = 0.2;
    c.channel.burst = 1.0 / 0.03;  // 33.333333333333336: all 17 digits
    c.channel.depth = 0.15;
    c.channel.period = 77;
    const Config back = round_trip(c);
    expect_same(c, back);
    if (c.channel.model == "gilbert_elliott") {
      EXPECT_EQ(back.channel.burst, c.channel.burst);
    }
    if (c.channel.model == "fading") {
      EXPECT_EQ(back.channel.depth, c.channel.depth);
      EXPECT_EQ(back.channel.period, c.channel.period);
    }
  }
}

// says_the_same, which the config fuzzer judges a round trip by, sees each field.
TEST(ConfigYaml, SaysTheSameSeesEveryFieldItIsGiven) {
  const Config c = everything_changed();
  EXPECT_TRUE(gs::says_the_same(c, round_trip(c)));
  std::vector<void (*)(Config&)> changes = {
      [](Config& x) { x.world.rewards.done += 1; },      [](Config& x) { x.link.adaptive_params.floor += 1; },
      [](Config& x) { x.link.coded.beam += 1; },         [](Config& x) { x.link.recoverer.history += 1; },
      [](Config& x) { x.channel.depth += 0.01; },        [](Config& x) { x.channel.period += 1; },
      [](Config& x) { x.seeds.noise += 1; },             [](Config& x) { x.train.dqn.hidden.push_back(3); },
      [](Config& x) {
        x.train.imitation.expert = x.train.imitation.expert == gs::ImitationExpert::Plan ? gs::ImitationExpert::Exact
                                                                                           : gs::ImitationExpert::Plan;
      },
      [](Config& x) { x.train.epsilon_decay += 1; },     [](Config& x) { x.link.fixed_copies += 1; },
      [](Config& x) { x.train.imitation.joint = !x.train.imitation.joint; },
      [](Config& x) { x.train.imitation.optimal_sets = !x.train.imitation.optimal_sets; },
      [](Config& x) { x.train.imitation.symmetries = !x.train.imitation.symmetries; }};
  for (size_t i = 0; i < changes.size(); ++i) {
    Config d = c;
    changes[i](d);
    EXPECT_FALSE(gs::says_the_same(c, d)) << "change " << i;
  }
  const Config t = through_the_channel();
  std::vector<void (*)(Config&)> channel_changes = {
      [](Config& x) { x.train.channel.enabled = false; }, [](Config& x) { x.train.channel.channel.p += 0.01; },
      [](Config& x) { x.train.channel.channel.model = "erasure"; },
      [](Config& x) { x.train.channel.handling = gs::ChannelHandling::Crc; }};
  for (size_t i = 0; i < channel_changes.size(); ++i) {
    Config d = t;
    channel_changes[i](d);
    EXPECT_FALSE(gs::says_the_same(t, d)) << "channel change " << i;
  }
}

TEST(ConfigYaml, AdaptiveCopiesRoundTrip) {
  Config c = everything_changed();
  c.link.adaptive = true;
  const Config back = round_trip(c);
  EXPECT_TRUE(back.link.adaptive);
  expect_same(c, back);
}

TEST(ConfigYaml, HasNoModelKeySoTheFilesFolderIsTheModel) {
  const Config c = gs::load_config(GS_SOURCE_DIR "/models/finding_treat/config.yaml");
  const std::string yaml = to_yaml(c);
  EXPECT_EQ(yaml.find("\nmodel:"), std::string::npos) << yaml;  // channel's "  model: bsc" is indented
  EXPECT_EQ(gs::parse_config(yaml, "/tmp/run7/config.yaml").model_dir, "/tmp/run7");
}

// The keys the loader knows in one section, read from its "unknown key" message, are
// all in to_yaml's text: a key added to config.cpp but not to to_yaml fails here.
TEST(ConfigYaml, WritesEveryKeyTheLoaderReads) {
  gs::Config shipped = gs::load_config(GS_SOURCE_DIR "/models/finding_treat/config.yaml");
  shipped.train.channel.enabled = true;  // written only when trained through
  const std::string yaml = to_yaml(shipped);
  const struct {
    const char* header;  // the section's line in to_yaml's text; "" for the top level
    const char* indent;  // of its keys
  } sections[] = {{"", ""},           {"rewards:\n", "  "},       {"link:\n", "  "},  {"  adaptive:\n", "    "},
                  {"  recoverer:\n", "    "}, {"channel:\n", "  "}, {"seeds:\n", "  "}, {"train:\n", "  "},
                  {"  imitation:\n", "    "}, {"  epsilon:\n", "    "},
                  {"  channel:  # the scouts learn through it: each from what its receiver decoded\n", "    "}};
  for (const auto& section : sections) {
    SCOPED_TRACE(section.header);
    std::string with_unknown = yaml;
    const std::string unknown = section.indent + std::string("zz_unknown: 1\n");
    if (*section.header == 0) {
      with_unknown += unknown;
    } else {
      const size_t at = with_unknown.find(std::string("\n") + section.header);
      ASSERT_NE(at, std::string::npos);
      with_unknown.insert(at + 1 + std::string(section.header).size(), unknown);
    }
    std::string message;
    try {
      gs::parse_config(with_unknown, "cfg.yaml");
    } catch (const gs::ConfigError& error) {
      message = error.message();
    }
    const std::string expected = "(expected one of: ";
    const size_t list = message.find(expected);
    ASSERT_NE(list, std::string::npos) << message;
    std::stringstream keys(message.substr(list + expected.size(), message.size() - list - expected.size() - 1));
    for (std::string key; std::getline(keys, key, ',');) {
      key.erase(0, key.find_first_not_of(' '));
      if (*section.header == 0 && key == "model") continue;  // left out on purpose
      EXPECT_NE(yaml.find("\n" + std::string(section.indent) + key + ":"), std::string::npos) << key;
    }
  }
}

}  // namespace
