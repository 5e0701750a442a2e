#include "gs/config/config.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include "gs/agent/q_network.h"
#include "gs/base/rng.h"
#include <vector>

#include "gs/link/vote.h"
#include "map_reader.h"

namespace gs {

namespace {

using config_detail::MapReader;

std::string with_position(const std::string& file, int line, int column) {
  return line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) : file;
}

std::string error_text(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  return with_position(file, line, column) + ": " + (key.empty() ? "" : key + ": ") + message;
}

template <typename Enum, size_t N>
std::string names_of(const Enum (&values)[N], const char* (*name)(Enum)) {
  std::string out;
  for (Enum value : values) out += (out.empty() ? "" : ", ") + std::string(name(value));
  return out;
}

constexpr Scenario kScenarios[] = {Scenario::FindingTreat, Scenario::Spread};
constexpr Check kChecks[] = {Check::Crc8, Check::SumComplement, Check::None};

Scenario read_scenario(MapReader& top) {
  const std::string expected = "(expected one of: " + names_of(kScenarios, scenario_name) + ")";
  std::string name;
  if (!top.get("scenario", name)) top.fail("scenario", "missing; every config names its scenario " + expected);
  Scenario scenario = Scenario::FindingTreat;
  if (!parse_scenario(name, scenario)) top.fail("scenario", "unknown scenario '" + name + "' " + expected);
  return scenario;
}

void read_rewards(MapReader rewards, Rewards& out) {
  rewards.get("step", out.step);
  rewards.get("treat", out.treat);
  rewards.get("remaining", out.remaining);
  rewards.get("collision", out.collision);
  rewards.get("distance", out.distance);
  rewards.get("done", out.done);
  rewards.finish();
}

// The world's keys live at the top level; the scenario picks their defaults.
WorldSpec read_world(MapReader& top, Scenario scenario) {
  WorldSpec world = WorldSpec::defaults(scenario);
  top.get("grid", world.grid);
  top.get("scouts", world.scouts);
  top.get("items", world.items);
  read_rewards(top.section("rewards"), world.rewards);
  // A defaulted key that breaks a rule is the scenario's doing, so point there.
  for (const SpecError& error : validate(world))
    top.fail_at_key(top.has(error.key) ? error.key : "scenario", error.key, error.message);
  return world;
}

void read_adaptive(MapReader adaptive, AdaptiveCopiesParams& out) {
  adaptive.get("start", out.start, 1, kMaxCopies);
  adaptive.get("step", out.step, 1);
  adaptive.get("cap", out.cap, 1, kMaxCopies);
  adaptive.get("min_frames", out.min_frames, 1);
  if (adaptive.get("threshold", out.threshold) && !(out.threshold > 0.0 && out.threshold <= 1.0))
    adaptive.fail("threshold", "must be in (0, 1], got " + adaptive.value("threshold")->Scalar());
  if (adaptive.get("lower_at", out.lower_at) && !(out.lower_at >= 0.0 && out.lower_at < out.threshold))
    adaptive.fail("lower_at", "must be in [0, threshold), got " + adaptive.value("lower_at")->Scalar());
  adaptive.get("window", out.window, 1);
  adaptive.get("floor", out.floor, 1, kMaxCopies);
  adaptive.finish();
  if (out.floor > out.start)
    adaptive.fail("floor", "floor (" + std::to_string(out.floor) + ") must not exceed start (" +
                               std::to_string(out.start) + ")");
  if (out.start > out.cap)
    adaptive.fail(adaptive.has("cap") ? "cap" : "start",
                  "start (" + std::to_string(out.start) + ") must not exceed cap (" + std::to_string(out.cap) + ")");
}

void read_recoverer(MapReader recoverer, RecovererSpec& out) {
  recoverer.get("enabled", out.enabled);
  recoverer.get("history", out.history, 1);
  recoverer.get("valid_weight", out.valid_weight, 1);
  recoverer.finish();
}

void read_coded(MapReader coded, CodedSpec& out) {
  coded.get("cap", out.cap, 1, kPaperCopyCap);
  coded.get("adapt", out.adapt);
  coded.get("floor", out.floor, 1, kPaperCopyCap);
  coded.get("window", out.window, 1);
  if (out.floor > out.cap) coded.fail(coded.has("floor") ? "floor" : "cap", "floor (" + std::to_string(out.floor) + ") must not exceed cap (" + std::to_string(out.cap) + ")");
  coded.get("interleave", out.interleave);
  coded.get("tracking_frames", out.tracking_frames);
  coded.get("beam", out.beam, 1, 4096);
  if (coded.get("deviation", out.deviation) && !(out.deviation > 0.0 && out.deviation < 1.0))
    coded.fail("deviation", "must be in (0, 1), got " + coded.value("deviation")->Scalar());
  coded.finish();
}

LinkSpec read_link(MapReader link) {
  LinkSpec spec;
  std::string check;
  if (link.get("check", check) && !parse_check(check, spec.check))
    link.fail("check", "unknown check '" + check + "' (expected one of: " + names_of(kChecks, check_name) + ")");
  const std::string copies_expected = "'adaptive' or an integer in [1, " + std::to_string(kMaxCopies) + "]";
  if (const YAML::Node* copies = link.value("copies")) {
    if (copies->IsScalar() && copies->Scalar() == "adaptive") {
      spec.adaptive = true;
    } else if (config_detail::is_integer(*copies)) {
      link.get("copies", spec.fixed_copies, 1, kMaxCopies);
      spec.adaptive = false;
    } else {
      link.fail("copies", "expected " + copies_expected + ", found " + config_detail::describe(*copies));
    }
  }
  read_adaptive(link.section("adaptive"), spec.adaptive_params);
  read_recoverer(link.section("recoverer"), spec.recoverer);
  read_coded(link.section("coded"), spec.coded);
  link.finish();
  return spec;
}

// Each channel model reads its own keys; a new model is one function and one row.
void read_bsc(MapReader& channel, ChannelSpec& spec) { channel.get("p", spec.p, 0.0, 0.5); }

void read_gilbert_elliott(MapReader& channel, ChannelSpec& spec) {
  read_bsc(channel, spec);
  channel.get("burst", spec.burst, 1.0, 1e9);
  const double bad = 2 * spec.p;
  if (bad < 1.0 && bad / (1.0 - bad) > spec.burst * (1 + 1e-12)) {
    std::ostringstream m;
    m << "a mean flip rate of " << spec.p << " needs bad spells of at least " << bad / (1.0 - bad)
      << " bits, burst is " << spec.burst;
    channel.fail(channel.has("burst") ? "burst" : "p", m.str());
  }
}

void read_fading(MapReader& channel, ChannelSpec& spec) {
  read_bsc(channel, spec);
  channel.get("depth", spec.depth, 0.0, 0.5);
  channel.get("period", spec.period, 1);
}

struct ChannelModelReader {
  const char* name;
  void (*read)(MapReader& channel, ChannelSpec& spec);
};
constexpr ChannelModelReader kChannelModels[] = {
    {"bsc", read_bsc}, {"gilbert_elliott", read_gilbert_elliott}, {"fading", read_fading}, {"erasure", read_bsc}};

// channel: and train.channel: name a model and its keys alike.
void read_channel_model(MapReader& channel, ChannelSpec& spec) {
  channel.get("model", spec.model);
  const ChannelModelReader* model = nullptr;
  std::string names;
  for (const ChannelModelReader& candidate : kChannelModels) {
    if (spec.model == candidate.name) model = &candidate;
    names += (names.empty() ? "" : ", ") + std::string(candidate.name);
  }
  if (!model) channel.fail("model", "unknown channel model '" + spec.model + "' (expected one of: " + names + ")");
  model->read(channel, spec);
}

ChannelSpec read_channel(MapReader channel) {
  ChannelSpec spec;
  read_channel_model(channel, spec);
  channel.finish();
  return spec;
}

// train.channel: the channel the scouts learn through and how their receivers handle it.
void read_train_channel(MapReader channel, TrainChannel& out) {
  read_channel_model(channel, out.channel);
  std::string handling = channel_handling_name(out.handling);
  channel.get("handling", handling);
  bool known = false;
  for (ChannelHandling h : {ChannelHandling::Crc, ChannelHandling::None})
    if (handling == channel_handling_name(h)) {
      out.handling = h;
      known = true;
    }
  if (!known)
    channel.fail("handling", "unknown handling '" + handling +
                                 "' (expected one of: crc (adaptive copies, CRC-8, the Message Recoverer), none (one "
                                 "copy, no check))");
  channel.finish();
}

SeedSpec read_seeds(MapReader seeds) {
  SeedSpec spec;
  seeds.get("train", spec.train);
  seeds.get("eval", spec.eval);
  seeds.get("noise", spec.noise);
  std::string learners = learner_seeds_name(spec.learners);
  seeds.get("learners", learners);
  if (learners == learner_seeds_name(LearnerSeeds::Invertible)) spec.learners = LearnerSeeds::Invertible;
  else if (learners != learner_seeds_name(LearnerSeeds::OneWay))
    seeds.fail("learners", "unknown derivation '" + learners +
                               "' (expected one of: one_way (the default), invertible (the shipped DQN models'; not "
                               "over DDS))");
  seeds.finish();
  return spec;
}

void read_epsilon(MapReader epsilon, TrainSpec& spec) {
  epsilon.get("start", spec.epsilon_start, 0.0, 1.0);
  epsilon.get("end", spec.epsilon_end, 0.0, 1.0);
  if (epsilon.get("decay", spec.epsilon_decay) && !(spec.epsilon_decay > 0))
    epsilon.fail("decay", "must be positive (episodes), got " + epsilon.value("decay")->Scalar());
  epsilon.finish();
}

TrainMethod read_method(MapReader& train) {
  std::string name = train_method_name(TrainMethod::Dqn);
  train.get("method", name);
  for (TrainMethod m : {TrainMethod::Dqn, TrainMethod::Imitation})
    if (name == train_method_name(m)) return m;
  train.fail("method", "unknown training method '" + name + "' (expected one of: dqn, imitation)");
}

ImitationExpert read_imitation_expert(MapReader& imitation) {
  std::string name = imitation_expert_name(ImitationExpert::Exact);
  imitation.get("expert", name);
  for (ImitationExpert e : {ImitationExpert::Exact, ImitationExpert::Plan})
    if (name == imitation_expert_name(e)) return e;
  imitation.fail("expert", "unknown expert '" + name + "' (expected one of: exact, plan)");
}

void read_imitation(MapReader imitation, ImitationParams& spec, int scouts) {
  imitation.get("rounds", spec.rounds, 1, 1000);
  imitation.get("episodes_per_round", spec.episodes_per_round, 1, 100000000L);
  imitation.get("epochs", spec.epochs, 1, 100000);
  imitation.get("batch", spec.batch, 1, 65536);
  if (imitation.get("lr", spec.lr) && !(spec.lr > 0))
    imitation.fail("lr", "must be positive, got " + imitation.value("lr")->Scalar());
  imitation.get("expert_mix", spec.expert_mix, 0.0, 1.0);
  spec.expert = read_imitation_expert(imitation);
  imitation.get("joint", spec.joint);
  if (spec.joint && scouts > max_joint_scouts())
    imitation.fail("joint", "a joint network has 5^scouts outputs, at most " + std::to_string(max_joint_scouts()) +
                                " scouts (this world has " + std::to_string(scouts) + ")");
  imitation.get("optimal_sets", spec.optimal_sets);
  if (spec.optimal_sets && !spec.joint)
    imitation.fail("optimal_sets", "sets of optimal joint actions are for a joint network (joint: true)");
  if (spec.optimal_sets && spec.expert == ImitationExpert::Plan)
    imitation.fail("optimal_sets", "the sets are the exact expert's (expert: exact), not the plan expert's");
  imitation.get("symmetries", spec.symmetries);
  if (spec.symmetries && !spec.optimal_sets)
    imitation.fail("symmetries", "a state's images are labelled by its optimal set's images (optimal_sets: true)");
  imitation.finish();
}

TrainSpec read_train(MapReader train, int scouts) {
  TrainSpec spec;
  DqnParams& dqn = spec.dqn;
  spec.method = read_method(train);
  read_imitation(train.section("imitation"), spec.imitation, scouts);
  train.get("episodes", spec.episodes, 1, 1000000000L);
  train.get("max_steps", spec.max_steps, 1, 1000000);
  train.get("threads", spec.threads, 1, 64);
  train.get("hidden", dqn.hidden, 1, 1024);
  if (dqn.hidden.size() > 14) train.fail("hidden", "at most 14 hidden layers");
  auto positive = [&](const char* key, double& out) {
    if (train.get(key, out) && !(out > 0)) train.fail(key, "must be positive, got " + train.value(key)->Scalar());
  };
  positive("lr", dqn.lr);
  positive("grad_clip", dqn.grad_clip);
  positive("input_scale", dqn.input_scale);
  positive("reward_scale", dqn.reward_scale);
  train.get("batch", dqn.batch, 1, 65536);
  train.get("gamma", dqn.gamma, 0.0, 1.0);
  if (train.get("tau", dqn.tau) && !(dqn.tau > 0 && dqn.tau <= 1))
    train.fail("tau", "must be in (0, 1], got " + train.value("tau")->Scalar());
  train.get("replay", dqn.replay, 1, 100000000);
  read_epsilon(train.section("epsilon"), spec);
  MapReader channel = train.section("channel");  // asked for either way, so errors list it
  if (train.has("channel")) {
    spec.channel.enabled = true;
    read_train_channel(channel, spec.channel);
    if (spec.method != TrainMethod::Dqn)
      train.fail("channel", std::string("training through the channel is the DQN's only (train.method is ") +
                                train_method_name(spec.method) + ")");
  }
  train.finish();
  if (dqn.replay < dqn.batch)
    train.fail(train.has("replay") ? "replay" : "batch",
               "replay (" + std::to_string(dqn.replay) + ") must hold at least one batch (" +
                   std::to_string(dqn.batch) + ")");
  return spec;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// `model:` is relative to the config file's folder; absent, it is that folder.
std::string read_model_dir(MapReader& top, const std::string& source) {
  std::string model;
  if (!top.get("model", model)) return folder_of(source);
  if (model.empty()) top.fail("model", "must name a folder");
  return model[0] == '/' ? model : folder_of(source) + "/" + model;
}

// Where each document of a YAML stream starts, reading at most two: LoadAll() is
// not safe to call, as yaml-cpp 0.7 loops forever, allocating, on a stray ','
// (jbeder/yaml-cpp#1040, fixed by #1319 in 0.8.1): its parser returns the same
// empty document again and again without moving on.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The text's one document; syntax errors become ConfigErrors at their position.
YAML::Node load_document(const std::string& yaml_text, const std::string& source_name) {
  try {
    std::istringstream stream(yaml_text);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    if (starts.marks.size() == 2) {
      const YAML::Mark &first = starts.marks[0], &second = starts.marks[1];
      if (second.pos == first.pos)  // the stuck parser: nothing it can read is there
        config_detail::fail_at(source_name, second, "", "expected a YAML node here");
      config_detail::fail_at(source_name, second, "", "a second YAML document (a configuration is one document)");
    }
    const YAML::Node root = YAML::Load(yaml_text);
    if (root.IsNull())
      config_detail::fail_at(source_name, YAML::Mark(), "", "empty configuration (expected a map with at least 'scenario')");
    return root;
  } catch (const YAML::DeepRecursion& error) {  // its own message is "bad file"
    config_detail::fail_at(source_name, error.mark, "",
                           "nested more than " + std::to_string(error.depth()) + " levels deep");
  } catch (const YAML::Exception& error) {
    config_detail::fail_at(source_name, error.mark, "", error.msg);
  }
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(error_text(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(std::move(message)) {}

Config parse_config(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = load_document(yaml_text, source_name);
  MapReader top(root, "", source_name, root.Mark());
  Config config;
  config.source = source_name;
  config.world = read_world(top, read_scenario(top));
  config.link = read_link(top.section("link"));
  config.channel = read_channel(top.section("channel"));
  config.seeds = read_seeds(top.section("seeds"));
  config.train = read_train(top.section("train"), config.world.scouts);
  config.model_dir = read_model_dir(top, source_name);
  top.finish();
  return config;
}

Config load_config(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError(path, 0, 0, "", std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure&) {  // libstdc++'s underflow throws when read() fails
    throw ConfigError(path, 0, 0, "", std::string("cannot read: ") + std::strerror(errno));
  }
  return parse_config(text, path);
}

int paper_frame_bits(const WorldSpec& world) { return FrameLayout{world.field_count(), Check::Crc8}.frame_bits(); }

std::unique_ptr<CopyPolicy> make_copy_policy(const LinkSpec& link) {
  if (link.adaptive) return std::make_unique<AdaptiveCopies>(link.adaptive_params);
  return std::make_unique<FixedCopies>(link.fixed_copies);
}

const char* learner_seeds_name(LearnerSeeds s) { return s == LearnerSeeds::Invertible ? "invertible" : "one_way"; }

uint64_t dqn_learner_seed(const SeedSpec& seeds, int index) {
  if (seeds.learners == LearnerSeeds::Invertible) return hash_combine(seeds.train, static_cast<uint64_t>(index + 1));
  return learner_seed(learners_seed(seeds.train), index);
}

}  // namespace gs
