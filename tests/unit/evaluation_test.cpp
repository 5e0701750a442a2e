#include "gs/sim/evaluation.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "seeded_network.h"

namespace gs {
namespace {

const std::string kModels = std::string(GS_SOURCE_DIR) + "/models/";

struct Shipped {
  Config config;
  std::vector<std::shared_ptr<const QNetwork>> nets;
  explicit Shipped(const std::string& scenario)
      : config(load_config(kModels + scenario + "/config.yaml")),
        nets(load_model(config.model_dir, config.world.scouts)) {}
};

EvalSpec spec_for(std::vector<EvalMode> modes, std::vector<double> ps, int episodes, int threads) {
  EvalSpec s;
  s.modes = std::move(modes);
  s.ps = std::move(ps);
  s.episodes = episodes;
  s.threads = threads;
  return s;
}

TEST(Evaluation, GivesTheSameEpisodesWhateverTheThreadCount) {
  const Shipped m("finding_treat");
  const auto spec1 = spec_for({EvalMode::Noised, EvalMode::Crc, EvalMode::Coded, EvalMode::Belief}, {0.1, 0.4}, 60, 1);
  auto spec3 = spec1;
  spec3.threads = 3;
  const auto a = evaluate(m.config.world, m.config.link, m.nets, spec1, [](const EvalProgress&) {});
  const auto b = evaluate(m.config.world, m.config.link, m.nets, spec3, [](const EvalProgress&) {});
  ASSERT_EQ(a.size(), 8U);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].episode_steps, b[i].episode_steps) << mode_name(a[i].mode) << " p " << a[i].p;
    EXPECT_EQ(a[i].episode_digests, b[i].episode_digests) << mode_name(a[i].mode) << " p " << a[i].p;
    EXPECT_EQ(a[i].episode_returns, b[i].episode_returns) << mode_name(a[i].mode) << " p " << a[i].p;
    EXPECT_EQ(a[i].check_failure_rate, b[i].check_failure_rate);
  }
}

TEST(Evaluation, DependsOnTheSeedAndOnNothingElse) {
  const Shipped m("finding_treat");
  auto spec = spec_for({EvalMode::Crc}, {0.2}, 60, 2);
  const auto a = evaluate(m.config.world, m.config.link, m.nets, spec, [](const EvalProgress&) {});
  const auto again = evaluate(m.config.world, m.config.link, m.nets, spec, [](const EvalProgress&) {});
  spec.seed = 2;
  const auto other = evaluate(m.config.world, m.config.link, m.nets, spec, [](const EvalProgress&) {});
  EXPECT_EQ(a[0].episode_steps, again[0].episode_steps);
  EXPECT_NE(a[0].episode_steps, other[0].episode_steps);
}

// The shipped models meet their Norm bounds (issue: FindingTreat <= 3.70, Spread <= 2.30
// over 1,000 episodes at p = 0), with no episode at the cap.
TEST(ShippedModel, FindingTreatMeetsItsNormBound) {
  const Shipped m("finding_treat");
  const auto rows = evaluate(m.config.world, m.config.link, m.nets, spec_for({EvalMode::Norm}, {0}, 1000, 2),
                             [](const EvalProgress&) {});
  EXPECT_LE(rows[0].mean_steps, 3.70);
  EXPECT_EQ(rows[0].capped, 0);
}

TEST(ShippedModel, SpreadMeetsItsNormBound) {
  const Shipped m("spread");
  const auto rows = evaluate(m.config.world, m.config.link, m.nets, spec_for({EvalMode::Norm}, {0}, 1000, 2),
                             [](const EvalProgress&) {});
  EXPECT_LE(rows[0].mean_steps, 2.30);
  EXPECT_EQ(rows[0].capped, 0);
}

// Issue 10's bigger worlds: the shipped joint networks' Norm (1,000 episodes, p = 0)
// against the floor gs-floor computed for that world, with no episode at the cap.
// The issue's bar is 1.15x: Spread 5x5/3 meets it (3.937 against 3.428); FindingTreat
// 7x7/3 does not yet (5.75 against 4.435), and its bound holds what was trained.
void expect_norm_within_floor(const std::string& name, double times_floor) {
  const Shipped m(name);
  std::ifstream in(kModels + name + "/floor.json");
  const double floor = nlohmann::json::parse(in).at("mean").get<double>();
  const auto rows = evaluate(m.config.world, m.config.link, m.nets, spec_for({EvalMode::Norm}, {0}, 1000, 2),
                             [](const EvalProgress&) {});
  EXPECT_LE(rows[0].mean_steps, times_floor * floor) << name << ": " << rows[0].mean_steps / floor << "x the floor";
  EXPECT_EQ(rows[0].capped, 0);
}

TEST(ShippedModel, FindingTreat7x7With3ScoutsWithinIssue10sBar) { expect_norm_within_floor("finding_treat_7x7_3", 1.15); }
TEST(ShippedModel, Spread5x5With3ScoutsWithinIssue10sBar) { expect_norm_within_floor("spread_5x5_3", 1.15); }

// Issue 6's bar, at the paper's budget (10 copies of its 96-bit frame) or less: within
// 5% of Norm up to p = 0.2, 1.25x Norm at p = 0.3, 2x at p = 0.4.
void expect_belief_meets_targets(const std::string& scenario) {
  const Shipped m(scenario);
  const auto rows = evaluate(m.config.world, m.config.link, m.nets,
                             spec_for({EvalMode::Norm, EvalMode::Belief}, {0.1, 0.2, 0.3, 0.4}, 300, 2),
                             [](const EvalProgress&) {});
  ASSERT_EQ(rows.size(), 5U);
  const double norm = rows[0].mean_steps;
  const double bound[] = {1.05, 1.05, 1.25, 2.0};
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_LE(rows[i].mean_steps, bound[i - 1] * norm) << scenario << " p " << rows[i].p;
    EXPECT_LE(rows[i].max_bits_per_step, paper_budget_bits(m.config.world)) << scenario << " p " << rows[i].p;
    EXPECT_EQ(rows[i].capped, 0);
  }
}

TEST(Belief, FindingTreatNearNormUpToP04WithinThePapersBudget) { expect_belief_meets_targets("finding_treat"); }
TEST(Belief, SpreadNearNormUpToP04WithinThePapersBudget) { expect_belief_meets_targets("spread"); }
// Issue 10: the same bar on bigger worlds, 3 scouts each (the budget: 10 copies of a 128-bit frame).
TEST(Belief, FindingTreat7x7With3ScoutsNearNormUpToP04) { expect_belief_meets_targets("finding_treat_7x7_3"); }
TEST(Belief, Spread5x5With3ScoutsNearNormUpToP04) { expect_belief_meets_targets("spread_5x5_3"); }

TEST(Coded, TheCodeAloneBeatsThePapersVotingWithinItsBudget) {
  // Compact frames and the convolutional code, decoded frame by frame (no belief):
  // at p = 0.3 the paper's voting collapses, the code stays near Norm.
  const Shipped m("finding_treat");
  const auto rows = evaluate(m.config.world, m.config.link, m.nets,
                             spec_for({EvalMode::Norm, EvalMode::Crc, EvalMode::Coded}, {0.3}, 200, 2),
                             [](const EvalProgress&) {});
  EXPECT_LE(rows[2].mean_steps, 1.25 * rows[0].mean_steps);
  EXPECT_LE(5 * rows[2].mean_steps, rows[1].mean_steps);
  EXPECT_LE(rows[2].max_bits_per_step, paper_budget_bits(m.config.world));
}

// The paper's method, reimplemented, where EVALUATION.md says it stands (1,000
// episodes; measured: FindingTreat 1.01x and 1.30x Norm at p = 0.1 and 0.2, Spread
// 1.05x and 1.89x): near Norm at p = 0.1, not within 10% at 0.2, and no worse than that.
void expect_papers_method_where_documented(const std::string& scenario, double at_01, double at_02) {
  const Shipped m(scenario);
  const auto rows = evaluate(m.config.world, m.config.link, m.nets,
                             spec_for({EvalMode::Norm, EvalMode::Crc}, {0.1, 0.2}, 1000, 2), [](const EvalProgress&) {});
  ASSERT_EQ(rows.size(), 3U);
  const double norm = rows[0].mean_steps;
  EXPECT_LE(rows[1].mean_steps, at_01 * norm) << scenario << " p 0.1";
  EXPECT_LE(rows[2].mean_steps, at_02 * norm) << scenario << " p 0.2";
  EXPECT_GT(rows[2].mean_steps, 1.1 * norm) << scenario << " p 0.2: better than documented, update EVALUATION.md";
}

TEST(Crc, FindingTreatWhereTheDocsSayUpToP02) { expect_papers_method_where_documented("finding_treat", 1.05, 1.45); }
TEST(Crc, SpreadWhereTheDocsSayUpToP02) { expect_papers_method_where_documented("spread", 1.12, 2.1); }

TEST(Evaluation, ThePapersMethodNeverExceedsItsBudget) {
  const Shipped m("finding_treat");
  const auto rows = evaluate(m.config.world, m.config.link, m.nets, spec_for({EvalMode::Crc}, {0.4}, 50, 2),
                             [](const EvalProgress&) {});
  EXPECT_EQ(rows[0].max_bits_per_step, paper_budget_bits(m.config.world));  // V reaches the cap, 10 x 96
}

TEST(Evaluation, RandomActionsAreFarWorseThanTheModel) {
  const Shipped m("finding_treat");
  const auto rows = evaluate(m.config.world, m.config.link, m.nets,
                             spec_for({EvalMode::Norm, EvalMode::Random}, {0}, 200, 2), [](const EvalProgress&) {});
  EXPECT_GT(rows[1].mean_steps, 5 * rows[0].mean_steps);
}

// The largest worlds the config accepts (a 255x255 grid, 64 coordinates) run in
// every mode: frames of 528 bits, ten of them a step, a 528-bit Viterbi message.
TEST(Evaluation, TheLargestWorldsRunAnEpisodeInEveryMode) {
  const WorldSpec worlds[] = {{Scenario::FindingTreat, 255, 15, 16, {}}, {Scenario::Spread, 255, 16, 15, {}}};
  for (const WorldSpec& world : worlds) {
    ASSERT_TRUE(validate(world).empty());
    auto spec = spec_for({EvalMode::Norm, EvalMode::Noised, EvalMode::Crc, EvalMode::Checksum, EvalMode::Random,
                          EvalMode::Coded, EvalMode::Belief},
                         {0.1}, 1, 2);
    spec.max_steps = 3;
    const auto rows = evaluate(world, LinkSpec{}, seeded_team(world), spec, [](const EvalProgress&) {});
    ASSERT_EQ(rows.size(), 7U);
    for (const EvalRow& r : rows) {
      EXPECT_EQ(r.episodes, 1) << mode_name(r.mode);
      EXPECT_EQ(r.episode_steps, std::vector<int>{3}) << mode_name(r.mode);  // nobody finishes a 255x255 world in 3 steps
      const bool checked = r.mode != EvalMode::Norm && r.mode != EvalMode::Noised;
      EXPECT_EQ(r.frame_bits, checked ? 528 : 520) << mode_name(r.mode);  // 64 bytes, the reward, the CRC
      EXPECT_LE(r.max_bits_per_step, 10 * 528) << mode_name(r.mode);
    }
  }
}

TEST(MeanCi95, MatchesAHandComputedInterval) {
  double mean = 0, half = 0;
  mean_ci95({2, 4, 4, 4, 5, 5, 7, 9}, mean, half);
  EXPECT_DOUBLE_EQ(mean, 5.0);
  // sd = sqrt(32 / 7) = 2.138; t(0.975, 7) = 2.365; half = 2.365 * 2.138 / sqrt(8) = 1.788
  EXPECT_NEAR(half, 1.788, 0.01);
}

// gs-eval's JSON carries, for every row, the fields the issue names, with the values
// the run gives them.
TEST(GsEval, WritesJsonRowsWithEveryField) {
  const std::string json = ::testing::TempDir() + "/gs_eval_rows.json";
  const std::string command = std::string(GS_BIN_DIR) + "/gs-eval --config " + kModels +
                              "finding_treat/config.yaml --mode norm,crc --p 0,0.2 --episodes 20 --json " + json +
                              " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);  // throws, failing the test, where it is not JSON
  ASSERT_TRUE(j.contains("rows") && j["rows"].is_array()) << j.dump();
  std::set<std::pair<std::string, double>> modes_and_ps;
  for (const nlohmann::json& row : j["rows"]) {
    ASSERT_TRUE(row.is_object()) << row.dump();
    for (const char* field : {"scenario", "mode", "p", "episodes", "mean_steps", "ci95", "capped", "episode_steps",
                              "episode_digests"})
      ASSERT_TRUE(row.contains(field)) << field << " missing in " << row.dump();
    EXPECT_EQ(row["scenario"], "finding_treat");
    EXPECT_EQ(row["episodes"], 20);
    ASSERT_TRUE(row["mode"].is_string() && row["p"].is_number()) << row.dump();
    modes_and_ps.insert({row["mode"].get<std::string>(), row["p"].get<double>()});
    ASSERT_TRUE(row["mean_steps"].is_number() && row["ci95"].is_number() && row["capped"].is_number_integer())
        << row.dump();
    EXPECT_GT(row["mean_steps"].get<double>(), 0);
    EXPECT_GE(row["ci95"].get<double>(), 0);
    EXPECT_GE(row["capped"].get<int>(), 0);
    EXPECT_LE(row["capped"].get<int>(), 20);
    // mean_steps is the mean of the episodes' steps, each episode has a digest.
    const std::vector<int> steps = row["episode_steps"].get<std::vector<int>>();
    ASSERT_EQ(steps.size(), 20U) << row.dump();
    double sum = 0;
    for (int n : steps) sum += n;
    EXPECT_NEAR(row["mean_steps"].get<double>(), sum / 20, 1e-9);
    ASSERT_EQ(row["episode_digests"].size(), 20U);
    for (const nlohmann::json& d : row["episode_digests"])
      EXPECT_TRUE(d.is_string() && d.get<std::string>().size() == 16) << d.dump();
  }
  // norm once (p = 0 stands for every p), crc at 0 and 0.2
  EXPECT_EQ(modes_and_ps, (std::set<std::pair<std::string, double>>{{"norm", 0.0}, {"crc", 0.0}, {"crc", 0.2}}));
  EXPECT_EQ(j["rows"].size(), 3U);
}

}  // namespace
}  // namespace gs
