#include "gs/config/config.h"

#include <gtest/gtest.h>

#include <string>

namespace {

const std::string kConfigs = GS_TEST_DATA "/../../configs";
const std::string kTestConfigs = GS_TEST_DATA "/configs";

// The what() of the ConfigError that parsing yaml as "cfg.yaml" throws.
std::string error_of(const std::string& yaml) {
  try {
    gs::parse_config(yaml, "cfg.yaml");
  } catch (const gs::ConfigError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << yaml;
  return {};
}

void expect_world(const gs::WorldSpec& world, gs::Scenario scenario, int grid, int scouts, int items) {
  EXPECT_EQ(world.scenario, scenario);
  EXPECT_EQ(world.grid, grid);
  EXPECT_EQ(world.scouts, scouts);
  EXPECT_EQ(world.items, items);
}

void expect_default_rewards(const gs::Rewards& rewards) {
  EXPECT_EQ(rewards.step, -1);
  EXPECT_EQ(rewards.treat, 10);
  EXPECT_EQ(rewards.remaining, -2);
  EXPECT_EQ(rewards.collision, -2);
  EXPECT_EQ(rewards.distance, -10.0);
  EXPECT_EQ(rewards.done, 100);
}

void expect_default_link(const gs::LinkSpec& link) {
  EXPECT_EQ(link.check, gs::Check::Crc8);
  EXPECT_TRUE(link.adaptive);
  EXPECT_EQ(link.adaptive_params.start, 5);
  EXPECT_EQ(link.adaptive_params.step, 2);
  EXPECT_EQ(link.adaptive_params.cap, 10);
  EXPECT_EQ(link.adaptive_params.min_frames, 3);
  EXPECT_EQ(link.adaptive_params.threshold, 0.3);
  EXPECT_TRUE(link.recoverer.enabled);
  EXPECT_EQ(link.recoverer.history, 20);
  EXPECT_EQ(link.recoverer.valid_weight, 3);
}

void expect_seeds(const gs::SeedSpec& seeds, uint64_t train, uint64_t eval, uint64_t noise) {
  EXPECT_EQ(seeds.train, train);
  EXPECT_EQ(seeds.eval, eval);
  EXPECT_EQ(seeds.noise, noise);
}

// --- The shipped instances and files on disk ---

TEST(ConfigLoad, ShippedFindingTreatHasTheReportValues) {
  const gs::Config config = gs::load_config(kConfigs + "/finding_treat.yaml");
  EXPECT_EQ(config.source, kConfigs + "/finding_treat.yaml");
  expect_world(config.world, gs::Scenario::FindingTreat, 5, 2, 2);
  expect_default_rewards(config.world.rewards);
  expect_default_link(config.link);
  EXPECT_EQ(config.channel.model, "bsc");
  EXPECT_EQ(config.channel.p, 0.1);
  expect_seeds(config.seeds, 1, 1, 1);
}

TEST(ConfigLoad, ShippedSpreadHasTheReportValues) {
  const gs::Config config = gs::load_config(kConfigs + "/spread.yaml");
  expect_world(config.world, gs::Scenario::Spread, 3, 2, 2);
  expect_default_rewards(config.world.rewards);
  expect_default_link(config.link);
  EXPECT_EQ(config.channel.model, "bsc");
  EXPECT_EQ(config.channel.p, 0.1);
  expect_seeds(config.seeds, 1, 1, 1);
}

TEST(ConfigLoad, ReadsEverySectionOfAFile) {
  const gs::Config config = gs::load_config(kTestConfigs + "/custom.yaml");
  expect_world(config.world, gs::Scenario::Spread, 4, 3, 3);
  EXPECT_EQ(config.world.rewards.done, 50);
  EXPECT_EQ(config.world.rewards.distance, -2.5);
  EXPECT_EQ(config.world.rewards.step, -1);
  EXPECT_EQ(config.link.check, gs::Check::SumComplement);
  EXPECT_FALSE(config.link.adaptive);
  EXPECT_EQ(config.link.fixed_copies, 7);
  EXPECT_FALSE(config.link.recoverer.enabled);
  EXPECT_EQ(config.link.recoverer.history, 20);
  EXPECT_EQ(config.channel.p, 0.25);
  expect_seeds(config.seeds, 18446744073709551615ULL, 2, 3);
}

TEST(ConfigLoad, RejectsBadValueInFileNamingFileLineAndKey) {
  const std::string path = kTestConfigs + "/bad_channel_p.yaml";
  EXPECT_THROW(gs::load_config(path), gs::ConfigError);
  try {
    gs::load_config(path);
  } catch (const gs::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), path + ":5:6: channel.p: must be in [0, 0.5], got 0.75");
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 5);
    EXPECT_EQ(error.column(), 6);
    EXPECT_EQ(error.key(), "channel.p");
    EXPECT_EQ(error.message(), "must be in [0, 0.5], got 0.75");
  }
}

TEST(ConfigLoad, RejectsMissingFileNamingIt) {
  const std::string path = kTestConfigs + "/no_such_config.yaml";
  EXPECT_THROW(gs::load_config(path), gs::ConfigError);
  try {
    gs::load_config(path);
  } catch (const gs::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), path + ": cannot open: No such file or directory");
    EXPECT_EQ(error.line(), 0);
  }
}

TEST(ConfigLoad, RejectsDirectoryNamingIt) {
  EXPECT_THROW(gs::load_config(kTestConfigs), gs::ConfigError);
  try {
    gs::load_config(kTestConfigs);
  } catch (const gs::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), kTestConfigs + ": cannot read: Is a directory");
  }
}

TEST(ConfigLoad, RejectsEmptyFileAsEmptyConfiguration) {
  const std::string path = kTestConfigs + "/empty.yaml";
  EXPECT_THROW(gs::load_config(path), gs::ConfigError);
  try {
    gs::load_config(path);
  } catch (const gs::ConfigError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":1:1: empty configuration (expected a map with at least 'scenario')");
  }
}

// --- Defaults ---

TEST(ConfigDefaults, ScenarioAloneGivesFindingTreatDefaults) {
  const gs::Config config = gs::parse_config("scenario: finding_treat\n", "cfg.yaml");
  EXPECT_EQ(config.source, "cfg.yaml");
  expect_world(config.world, gs::Scenario::FindingTreat, 5, 2, 2);
  expect_default_rewards(config.world.rewards);
  expect_default_link(config.link);
  EXPECT_EQ(config.channel.model, "bsc");
  EXPECT_EQ(config.channel.p, 0.0);
  expect_seeds(config.seeds, 1, 1, 1);
}

TEST(ConfigDefaults, SpreadTakesItsOwnGrid) {
  const gs::Config config = gs::parse_config("scenario: spread\nscouts: 3\n", "cfg.yaml");
  expect_world(config.world, gs::Scenario::Spread, 3, 3, 2);
}

TEST(ConfigDefaults, EmptySectionKeepsDefaults) {
  const gs::Config config = gs::parse_config("scenario: spread\nlink:\n  adaptive:\nseeds:\n", "cfg.yaml");
  expect_default_link(config.link);
  expect_seeds(config.seeds, 1, 1, 1);
}

TEST(ConfigDefaults, PartialSectionKeepsOtherKeys) {
  const gs::Config config =
      gs::parse_config("scenario: spread\nlink: {adaptive: {cap: 20}}\nrewards: {step: 0}\n", "cfg.yaml");
  EXPECT_EQ(config.link.adaptive_params.cap, 20);
  EXPECT_EQ(config.link.adaptive_params.start, 5);
  EXPECT_EQ(config.world.rewards.step, 0);
  EXPECT_EQ(config.world.rewards.done, 100);
}

TEST(ConfigCopyPolicy, AdaptiveStartsAtStart) {
  const gs::Config config = gs::parse_config("scenario: spread\nlink: {adaptive: {start: 3}}\n", "cfg.yaml");
  const auto policy = gs::make_copy_policy(config.link);
  EXPECT_NE(dynamic_cast<const gs::AdaptiveCopies*>(policy.get()), nullptr);
  EXPECT_EQ(policy->copies(), 3);
}

TEST(ConfigCopyPolicy, IntegerCopiesAreFixed) {
  const gs::Config config = gs::parse_config("scenario: spread\nlink: {copies: 9}\n", "cfg.yaml");
  const auto policy = gs::make_copy_policy(config.link);
  EXPECT_NE(dynamic_cast<const gs::FixedCopies*>(policy.get()), nullptr);
  EXPECT_EQ(policy->copies(), 9);
}

// --- The document as a whole ---

TEST(ConfigErrors, RejectsEmptyText) {
  EXPECT_EQ(error_of(""), "cfg.yaml:1:1: empty configuration (expected a map with at least 'scenario')");
}

TEST(ConfigErrors, RejectsCommentOnlyText) {
  EXPECT_EQ(error_of("# nothing yet\n"), "cfg.yaml:1:1: empty configuration (expected a map with at least 'scenario')");
}

TEST(ConfigErrors, RejectsSequenceAtTopLevel) {
  EXPECT_EQ(error_of("- scenario: spread\n"), "cfg.yaml:1:1: expected a map of keys, found a sequence");
}

TEST(ConfigErrors, RejectsScalarAtTopLevel) {
  EXPECT_EQ(error_of("spread\n"), "cfg.yaml:1:1: expected a map of keys, found string 'spread'");
}

TEST(ConfigErrors, RejectsYamlSyntaxErrorAtItsLine) {
  EXPECT_EQ(error_of("scenario: spread\ngrid: 3\n  scouts: 2\n"), "cfg.yaml:3:9: illegal map value");
}

TEST(ConfigErrors, RejectsSecondDocument) {
  EXPECT_EQ(error_of("scenario: spread\n---\nscenario: spread\n"),
            "cfg.yaml:2:1: a second YAML document (a configuration is one document)");
}

TEST(ConfigErrors, RejectsStrayCommaWithoutHanging) {
  EXPECT_EQ(error_of("# a config\n,\n"), "cfg.yaml:2:1: expected a YAML node here");
}

TEST(ConfigErrors, RejectsDeepNestingWithoutOverflowingTheStack) {
  EXPECT_EQ(error_of(std::string(1000, '[')), "cfg.yaml:1:1: nested more than 500 levels deep");
}

TEST(ConfigErrors, RejectsMissingScenario) {
  EXPECT_EQ(error_of("grid: 3\n"),
            "cfg.yaml:1:1: scenario: missing; every config names its scenario (expected one of: finding_treat, "
            "spread)");
}

// --- Keys ---

TEST(ConfigErrors, RejectsUnknownKeyNamingFileLineAndKey) {
  EXPECT_EQ(error_of("scenario: spread\ngrdi: 4\n"),
            "cfg.yaml:2:1: grdi: unknown key 'grdi' (expected one of: scenario, grid, scouts, items, rewards, link, "
            "channel, seeds, train, model)");
}

TEST(ConfigErrors, RejectsUnknownNestedKeyWithDottedPath) {
  EXPECT_EQ(error_of("scenario: spread\nlink:\n  adaptive:\n    cpa: 3\n"),
            "cfg.yaml:4:5: link.adaptive.cpa: unknown key 'cpa' (expected one of: start, step, cap, min_frames, "
            "threshold, lower_at, window, floor)");
}

TEST(ConfigErrors, RejectsUnknownRewardKey) {
  EXPECT_EQ(error_of("scenario: spread\nrewards: {goal: 5}\n"),
            "cfg.yaml:2:11: rewards.goal: unknown key 'goal' (expected one of: step, treat, remaining, collision, "
            "distance, done)");
}

TEST(ConfigErrors, RejectsKeyTheChannelModelDoesNotHave) {
  EXPECT_EQ(error_of("scenario: spread\nchannel: {sigma: 1}\n"),
            "cfg.yaml:2:11: channel.sigma: unknown key 'sigma' (expected one of: model, p)");
}

TEST(ConfigErrors, RejectsDuplicateKey) {
  EXPECT_EQ(error_of("scenario: spread\ngrid: 3\ngrid: 4\n"),
            "cfg.yaml:3:1: grid: duplicate key 'grid' (first given at line 2)");
}

TEST(ConfigErrors, RejectsKeyThatIsNotAName) {
  EXPECT_EQ(error_of("scenario: spread\n? [a, b]\n: 1\n"), "cfg.yaml:2:3: expected a key name, found a sequence");
}

// --- Types ---

// Found by the config fuzzer: a count near INT_MAX overflowed field_count() (UBSan).
TEST(ConfigErrors, RejectsAHugeScoutCountWithoutOverflow) {
  const std::string error = error_of("scenario: spread\ngrid: 4\nscouts: 1925408088\n");
  EXPECT_NE(error.find("cfg.yaml:3:9: scouts: scouts + items must be at most 31"), std::string::npos) << error;
}

TEST(ConfigErrors, RejectsStringWhereIntegerExpected) {
  EXPECT_EQ(error_of("scenario: spread\nscouts: two\n"),
            "cfg.yaml:2:9: scouts: expected an integer, found string 'two'");
}

TEST(ConfigErrors, RejectsFloatWhereIntegerExpected) {
  EXPECT_EQ(error_of("scenario: spread\ngrid: 3.0\n"), "cfg.yaml:2:7: grid: expected an integer, found float 3.0");
}

TEST(ConfigErrors, RejectsQuotedNumber) {
  EXPECT_EQ(error_of("scenario: spread\ngrid: \"3\"\n"), "cfg.yaml:2:7: grid: expected an integer, found string '3'");
}

TEST(ConfigErrors, RejectsEmptyValueAtItsKey) {
  EXPECT_EQ(error_of("scenario: spread\ngrid:\nscouts: 2\n"),
            "cfg.yaml:2:1: grid: expected an integer, found an empty value");
}

TEST(ConfigErrors, RejectsMapWhereNumberExpected) {
  EXPECT_EQ(error_of("scenario: spread\nchannel:\n  p: {value: 0.1}\n"),
            "cfg.yaml:3:6: channel.p: expected a number, found a map");
}

TEST(ConfigErrors, RejectsSequenceWhereSeedExpected) {
  EXPECT_EQ(error_of("scenario: spread\nseeds: {train: [1, 2]}\n"),
            "cfg.yaml:2:16: seeds.train: expected an unsigned integer, found a sequence");
}

TEST(ConfigErrors, RejectsScalarWhereSectionExpected) {
  EXPECT_EQ(error_of("scenario: spread\nlink: crc8\n"), "cfg.yaml:2:7: link: expected a map of keys, found string 'crc8'");
}

TEST(ConfigErrors, RejectsMapWhereNameExpected) {
  EXPECT_EQ(error_of("scenario: {name: spread}\n"), "cfg.yaml:1:11: scenario: expected a string, found a map");
}

TEST(ConfigErrors, RejectsNegativeSeed) {
  EXPECT_EQ(error_of("scenario: spread\nseeds:\n  noise: -1\n"),
            "cfg.yaml:3:10: seeds.noise: expected an unsigned integer, found integer -1");
}

TEST(ConfigErrors, RejectsSeedBeyond64Bits) {
  EXPECT_EQ(error_of("scenario: spread\nseeds: {train: 18446744073709551616}\n"),
            "cfg.yaml:2:16: seeds.train: must be at most 18446744073709551615, got 18446744073709551616");
}

TEST(ConfigErrors, RejectsIntegerBeyondInt) {
  EXPECT_EQ(error_of("scenario: spread\ngrid: 99999999999\n"),
            "cfg.yaml:2:7: grid: must be in [-2147483648, 2147483647], got 99999999999");
}

TEST(ConfigErrors, RejectsBoolOtherThanTrueOrFalse) {
  EXPECT_EQ(error_of("scenario: spread\nlink:\n  recoverer:\n    enabled: yes\n"),
            "cfg.yaml:4:14: link.recoverer.enabled: expected true or false, found string 'yes'");
}

TEST(ConfigErrors, RejectsNonFiniteNumber) {
  EXPECT_EQ(error_of("scenario: spread\nchannel: {p: nan}\n"), "cfg.yaml:2:14: channel.p: must be a finite number, got nan");
}

// --- Values ---

TEST(ConfigErrors, RejectsChannelPAboveOneHalf) {
  EXPECT_EQ(error_of("scenario: spread\nchannel: {p: 0.6}\n"), "cfg.yaml:2:14: channel.p: must be in [0, 0.5], got 0.6");
}

TEST(ConfigErrors, RejectsNegativeChannelP) {
  EXPECT_EQ(error_of("scenario: spread\nchannel: {p: -0.1}\n"),
            "cfg.yaml:2:14: channel.p: must be in [0, 0.5], got -0.1");
}

TEST(ConfigErrors, RejectsGridOutsideSpecRange) {
  EXPECT_EQ(error_of("scenario: spread\ngrid: 0\n"), "cfg.yaml:2:7: grid: must be in [1, 255], got 0");
}

TEST(ConfigErrors, RejectsZeroScouts) {
  EXPECT_EQ(error_of("scenario: spread\nscouts: 0\n"), "cfg.yaml:2:9: scouts: must be at least 1, got 0");
}

TEST(ConfigErrors, RejectsGridTooSmallAtGridKey) {
  EXPECT_EQ(error_of("scenario: finding_treat\ngrid: 2\n"),
            "cfg.yaml:2:7: grid: a 2x2 grid has 4 cells but the guide, 2 scouts and 2 items need 5");
}

TEST(ConfigErrors, RejectsDefaultedGridTooSmallAtScenario) {
  EXPECT_EQ(error_of("scenario: spread\nscouts: 4\nitems: 5\n"),
            "cfg.yaml:1:11: grid: a 3x3 grid has 9 cells but the guide, 4 scouts and 5 items need 10");
}

TEST(ConfigErrors, RejectsMoreFieldsThanAFrameCarries) {
  EXPECT_EQ(error_of("scenario: finding_treat\ngrid: 20\nscouts: 20\nitems: 20\n"),
            "cfg.yaml:3:9: scouts: scouts + items must be at most 31 (one frame carries 64 coordinates)");
}

TEST(ConfigErrors, RejectsZeroCopies) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {copies: 0}\n"), "cfg.yaml:2:16: link.copies: must be in [1, 63], got 0");
}

TEST(ConfigErrors, RejectsMoreCopiesThanTheVoteTakes) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {copies: 64}\n"), "cfg.yaml:2:16: link.copies: must be in [1, 63], got 64");
}

TEST(ConfigErrors, RejectsCopiesThatAreNeitherAdaptiveNorInteger) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {copies: many}\n"),
            "cfg.yaml:2:16: link.copies: expected 'adaptive' or an integer in [1, 63], found string 'many'");
}

TEST(ConfigErrors, RejectsAdaptiveStartAboveCapAtCap) {
  EXPECT_EQ(error_of("scenario: spread\nlink:\n  adaptive: {start: 8, cap: 6}\n"),
            "cfg.yaml:3:29: link.adaptive.cap: start (8) must not exceed cap (6)");
}

TEST(ConfigErrors, RejectsAdaptiveStartAboveDefaultCapAtStart) {
  EXPECT_EQ(error_of("scenario: spread\nlink:\n  adaptive: {start: 12}\n"),
            "cfg.yaml:3:21: link.adaptive.start: start (12) must not exceed cap (10)");
}

TEST(ConfigErrors, RejectsAdaptiveCapAboveMaxCopies) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {adaptive: {cap: 64}}\n"),
            "cfg.yaml:2:24: link.adaptive.cap: must be in [1, 63], got 64");
}

TEST(ConfigErrors, RejectsAdaptiveStepBelowOne) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {adaptive: {step: 0}}\n"),
            "cfg.yaml:2:25: link.adaptive.step: must be at least 1, got 0");
}

TEST(ConfigErrors, RejectsAdaptiveMinFramesBelowOne) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {adaptive: {min_frames: 0}}\n"),
            "cfg.yaml:2:31: link.adaptive.min_frames: must be at least 1, got 0");
}

TEST(ConfigErrors, RejectsAdaptiveThresholdOfZero) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {adaptive: {threshold: 0}}\n"),
            "cfg.yaml:2:30: link.adaptive.threshold: must be in (0, 1], got 0");
}

TEST(ConfigErrors, RejectsAdaptiveThresholdAboveOne) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {adaptive: {threshold: 1.5}}\n"),
            "cfg.yaml:2:30: link.adaptive.threshold: must be in (0, 1], got 1.5");
}

TEST(ConfigErrors, RejectsRecovererHistoryBelowOne) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {recoverer: {history: 0}}\n"),
            "cfg.yaml:2:29: link.recoverer.history: must be at least 1, got 0");
}

TEST(ConfigErrors, RejectsRecovererValidWeightBelowOne) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {recoverer: {valid_weight: 0}}\n"),
            "cfg.yaml:2:34: link.recoverer.valid_weight: must be at least 1, got 0");
}

// --- Names ---

TEST(ConfigErrors, RejectsUnknownScenarioListingNames) {
  EXPECT_EQ(error_of("scenario: spreed\n"),
            "cfg.yaml:1:11: scenario: unknown scenario 'spreed' (expected one of: finding_treat, spread)");
}

TEST(ConfigErrors, RejectsUnknownCheckListingNames) {
  EXPECT_EQ(error_of("scenario: spread\nlink: {check: crc16}\n"),
            "cfg.yaml:2:15: link.check: unknown check 'crc16' (expected one of: crc8, checksum, none)");
}

TEST(ConfigErrors, RejectsUnknownChannelModelListingNames) {
  EXPECT_EQ(error_of("scenario: spread\nchannel: {model: awgn, p: 0.1}\n"),
            "cfg.yaml:2:18: channel.model: unknown channel model 'awgn' (expected one of: bsc, gilbert_elliott, "
            "fading, erasure)");
}

TEST(Config, ReadsEachChannelModelsOwnKeys) {
  const gs::Config ge = gs::parse_config("scenario: spread\nchannel: {model: gilbert_elliott, p: 0.2, burst: 8}\n", "cfg.yaml");
  EXPECT_EQ(ge.channel.model, "gilbert_elliott");
  EXPECT_EQ(ge.channel.burst, 8);
  const gs::Config fading = gs::parse_config("scenario: spread\nchannel: {model: fading, p: 0.2, depth: 0.05, period: 10}\n", "cfg.yaml");
  EXPECT_EQ(fading.channel.depth, 0.05);
  EXPECT_EQ(fading.channel.period, 10);
  EXPECT_EQ(gs::parse_config(gs::to_yaml(fading), "again").channel.period, 10);
}

TEST(ConfigErrors, RejectsABurstTooShortForItsFlipRate) {
  // Bad 80% of the time needs bad spells 4x as long as good ones, which last >= 1 bit.
  EXPECT_EQ(error_of("scenario: spread\nchannel: {model: gilbert_elliott, p: 0.4, burst: 2}\n"),
            "cfg.yaml:2:50: channel.burst: a mean flip rate of 0.4 needs bad spells of at least 4 bits, burst is 2");
}

TEST(ConfigErrors, RejectsAKeyOfAnotherChannelModel) {
  EXPECT_EQ(error_of("scenario: spread\nchannel: {model: bsc, burst: 8}\n"),
            "cfg.yaml:2:23: channel.burst: unknown key 'burst' (expected one of: model, p)");
}

}  // namespace

namespace gs {
namespace {

TEST(ConfigErrors, RejectsLowerAtNotBelowThreshold) {
  try {
    parse_config("scenario: spread\nlink:\n  adaptive: {threshold: 0.3, lower_at: 0.4}\n", "cfg.yaml");
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "cfg.yaml:3:40: link.adaptive.lower_at: must be in [0, threshold), got 0.4");
  }
}

}  // namespace
}  // namespace gs

TEST(ConfigTrainMethod, DefaultsToDqnAndReadsImitation) {
  EXPECT_EQ(gs::parse_config("scenario: spread\n", "cfg.yaml").train.method, gs::TrainMethod::Dqn);
  EXPECT_EQ(gs::parse_config("scenario: spread\n", "cfg.yaml").train.imitation.expert, gs::ImitationExpert::Exact);
  const gs::Config c = gs::parse_config(
      "scenario: spread\ntrain:\n  method: imitation\n  imitation: {rounds: 3, episodes_per_round: 50, epochs: 2,"
      " batch: 64, lr: 0.01, expert_mix: 0.5, expert: plan}\n",
      "cfg.yaml");
  EXPECT_EQ(c.train.method, gs::TrainMethod::Imitation);
  EXPECT_EQ(c.train.imitation.rounds, 3);
  EXPECT_EQ(c.train.imitation.episodes_per_round, 50);
  EXPECT_EQ(c.train.imitation.epochs, 2);
  EXPECT_EQ(c.train.imitation.batch, 64);
  EXPECT_EQ(c.train.imitation.lr, 0.01);
  EXPECT_EQ(c.train.imitation.expert_mix, 0.5);
  EXPECT_EQ(c.train.imitation.expert, gs::ImitationExpert::Plan);
  EXPECT_FALSE(c.train.imitation.joint);
  EXPECT_TRUE(gs::parse_config("scenario: spread\ntrain:\n  imitation:\n    joint: true\n", "cfg.yaml").train.imitation.joint);
  EXPECT_FALSE(c.train.imitation.optimal_sets);
  EXPECT_FALSE(c.train.imitation.symmetries);
  EXPECT_TRUE(gs::parse_config("scenario: spread\ntrain:\n  imitation:\n    joint: true\n    optimal_sets: true\n", "cfg.yaml")
                  .train.imitation.optimal_sets);
}

TEST(ConfigTrainMethod, ErrorsNameTheKeyAndItsLine) {
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  method: ppo\n"),
            "cfg.yaml:3:11: train.method: unknown training method 'ppo' (expected one of: dqn, imitation)");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    expert_mix: 1.5\n"),
            "cfg.yaml:4:17: train.imitation.expert_mix: must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    expert: mcts\n"),
            "cfg.yaml:4:13: train.imitation.expert: unknown expert 'mcts' (expected one of: exact, plan)");
  EXPECT_EQ(error_of("scenario: spread\nscouts: 5\nitems: 5\ngrid: 5\ntrain:\n  imitation:\n    joint: true\n"),
            "cfg.yaml:7:12: train.imitation.joint: a joint network has 5^scouts outputs, at most 4 scouts (this world "
            "has 5)");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    joint: true\n    symmetries: true\n"),
            "cfg.yaml:5:17: train.imitation.symmetries: a state's images are labelled by its optimal set's images "
            "(optimal_sets: true)");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    optimal_sets: true\n"),
            "cfg.yaml:4:19: train.imitation.optimal_sets: sets of optimal joint actions are for a joint network (joint: true)");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    joint: true\n    expert: plan\n    optimal_sets: true\n"),
            "cfg.yaml:6:19: train.imitation.optimal_sets: the sets are the exact expert's (expert: exact), not the plan expert's");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    lr: 0\n"),
            "cfg.yaml:4:9: train.imitation.lr: must be positive, got 0");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  imitation:\n    rounds: 0\n"),
            "cfg.yaml:4:13: train.imitation.rounds: must be in [1, 1000], got 0");
  EXPECT_NE(error_of("scenario: spread\ntrain:\n  imitation:\n    epoch: 3\n").find("cfg.yaml:4:5: train.imitation.epoch: unknown key"),
            std::string::npos);
}

// train.channel: absent, the noise-free link (as every config before it trains);
// present, the channel the scouts learn through and their receivers' handling.
TEST(ConfigTrainChannel, AbsentIsTheNoiseFreeLinkAndPresentIsRead) {
  const gs::Config plain = gs::parse_config("scenario: finding_treat\nchannel: {p: 0.3}\n", "cfg.yaml");
  EXPECT_FALSE(plain.train.channel.enabled);
  EXPECT_FALSE(gs::load_config(kConfigs + "/../models/finding_treat/config.yaml").train.channel.enabled);

  const gs::Config c = gs::parse_config(
      "scenario: finding_treat\ntrain:\n  channel:\n    model: gilbert_elliott\n    p: 0.05\n    burst: 20\n"
      "    handling: none\n",
      "cfg.yaml");
  EXPECT_TRUE(c.train.channel.enabled);
  EXPECT_EQ(c.train.channel.channel.model, "gilbert_elliott");
  EXPECT_EQ(c.train.channel.channel.p, 0.05);
  EXPECT_EQ(c.train.channel.channel.burst, 20);
  EXPECT_EQ(c.train.channel.handling, gs::ChannelHandling::None);
  EXPECT_EQ(c.channel.p, 0.0);  // the evaluation's channel is its own

  const gs::Config d = gs::parse_config("scenario: finding_treat\ntrain:\n  channel: {p: 0.2}\n", "cfg.yaml");
  EXPECT_TRUE(d.train.channel.enabled);
  EXPECT_EQ(d.train.channel.channel.model, "bsc");
  EXPECT_EQ(d.train.channel.channel.p, 0.2);
  EXPECT_EQ(d.train.channel.handling, gs::ChannelHandling::Crc);  // the paper's handling by default
}

TEST(ConfigTrainChannel, ErrorsNameTheKeyAndItsLine) {
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  channel:\n    p: 0.7\n"),
            "cfg.yaml:4:8: train.channel.p: must be in [0, 0.5], got 0.7");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  channel:\n    model: awgn\n"),
            "cfg.yaml:4:12: train.channel.model: unknown channel model 'awgn' (expected one of: bsc, "
            "gilbert_elliott, fading, erasure)");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  channel:\n    handling: fec\n"),
            "cfg.yaml:4:15: train.channel.handling: unknown handling 'fec' (expected one of: crc (adaptive copies, "
            "CRC-8, the Message Recoverer), none (one copy, no check))");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  channel: {p: 0.1, burst: 4}\n"),
            "cfg.yaml:3:21: train.channel.burst: unknown key 'burst' (expected one of: model, p, handling)");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  channel: bsc\n"),
            "cfg.yaml:3:12: train.channel: expected a map of keys, found string 'bsc'");
  EXPECT_EQ(error_of("scenario: spread\ntrain:\n  method: imitation\n  channel: {p: 0.1}\n"),
            "cfg.yaml:4:12: train.channel: training through the channel is the DQN's only (train.method is imitation)");
  // Every key of train is listed, channel among them, where it is absent too.
  EXPECT_NE(error_of("scenario: spread\ntrain:\n  chanel: {p: 0.1}\n").find("channel"), std::string::npos);
}
