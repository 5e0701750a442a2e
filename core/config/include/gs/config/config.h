#pragma once
// A run's configuration: one YAML file names the scenario and says how the world,
// the link, the channel and the seeds differ from their defaults. Every mistake in
// it is reported as FILE:LINE:COL: KEY: message, so a bad file stops before a run
// starts. configs/finding_treat.yaml and configs/spread.yaml are the report's two
// instances, written out in full.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "gs/agent/train_spec.h"
#include "gs/base/spec.h"
#include "gs/link/channel.h"
#include "gs/link/codec.h"
#include "gs/link/copy_policy.h"

namespace gs {

// The scouts' message recoverer (gs/scout/recoverer.h): repairs a message whose
// check failed before a scout acts on it.
struct RecovererSpec {
  bool enabled = true;
  int history = 20;      // H: steps remembered for recall (>= 1)
  int valid_weight = 3;  // C: anchor weight of a message whose check passed (>= 1)
};

// The coded link and the belief-tracking scout (modes `coded` and `belief`).
// The frame is V blocks of the paper's frame size (96 bits for FindingTreat): V = cap
// while a scout syncs, and, with adapt, between floor and cap while the team tracks.
struct CodedSpec {
  int cap = 10;             // blocks while syncing (the paper's bandwidth cap: its budget)
  bool adapt = true;        // shrink V while the team tracks calmly, grow it back when it does not
  int floor = 1;            // the fewest blocks while tracking
  int window = 8;           // tracking frames judged together before V shrinks by one
  bool interleave = true;   // interleave the repeated codeword over the channel frame
  bool tracking_frames = true;  // once every scout is locked, frames carry the scouts' cells only
  int beam = 32;            // belief: hypotheses kept
  double deviation = 0.05;  // belief: prior probability that a peer leaves its predicted action
};

// The paper's frame (96 bits for both shipped scenarios), the coded link's block,
// and what the paper's method spends per step and scout at most: its bandwidth cap
// (10 copies) of that frame. Our coded modes stay within it.
constexpr int kPaperCopyCap = 10;
int paper_frame_bits(const WorldSpec& world);
inline int paper_budget_bits(const WorldSpec& world) { return kPaperCopyCap * paper_frame_bits(world); }

struct LinkSpec {
  Check check = Check::Crc8;
  bool adaptive = true;   // copies follow adaptive_params; otherwise always fixed_copies
  int fixed_copies = 1;   // in [1, kMaxCopies]
  AdaptiveCopiesParams adaptive_params;
  RecovererSpec recoverer;
  CodedSpec coded;
};


// How each DQN learner's seed follows from seeds.train (seeds.learners). OneWay:
// learner_seed(learners_seed(train), i), which a scout process may be told without
// learning the training worlds (gs/base/rng.h). Invertible: hash_combine(train, i + 1),
// the derivation before training over DDS existed, from which seeds.train, and so
// every training world, can be computed; kept so that the models trained with it
// retrain from their config.yaml bit for bit, and refused by training over DDS.
enum class LearnerSeeds : uint8_t { OneWay, Invertible };

struct SeedSpec {
  uint64_t train = 1;  // training episodes (SeedStream::Train)
  uint64_t eval = 1;   // evaluation episodes (SeedStream::Eval)
  uint64_t noise = 1;  // the channel's noise (NoiseKey::seed)
  LearnerSeeds learners = LearnerSeeds::OneWay;
};

const char* learner_seeds_name(LearnerSeeds s);  // "one_way", "invertible"
// DQN learner `index`'s (0-based) seed, as seeds.learners derives it.
uint64_t dqn_learner_seed(const SeedSpec& seeds, int index);

struct Config {
  std::string source;  // the file (or source name) it was read from
  WorldSpec world;
  LinkSpec link;
  ChannelSpec channel;
  SeedSpec seeds;
  TrainSpec train;
  // The folder of the trained model (scout1.safetensors, ...): `model:` resolved
  // against the config file's folder; the config's own folder when absent, so a
  // model folder's config.yaml names its model by being there.
  std::string model_dir;
};

// A configuration that cannot be used. what() is "FILE:LINE:COL: KEY: message";
// the position is left out when there is none (a file that cannot be read), the
// key when the error is about the file as a whole (a YAML syntax error).
class ConfigError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means no position.
  ConfigError(std::string file, int line, int column, std::string key, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }  // dotted: "link.adaptive.cap"
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

// Reads and validates the file at path. Throws ConfigError.
Config load_config(const std::string& path);

// Parses YAML text; source_name stands for the file in messages. Throws ConfigError.
Config parse_config(const std::string& yaml_text, const std::string& source_name);

// Every key parse_config reads, as YAML that parses back to the same values (no
// `model:`: the file's folder is the model). fixed_copies is written only when !adaptive.
std::string to_yaml(const Config& config);
// Whether two configs set every field alike (not where they were read from: source, model_dir).
bool says_the_same(const Config& a, const Config& b);

// The copy policy the link spec describes (AdaptiveCopies or FixedCopies).
std::unique_ptr<CopyPolicy> make_copy_policy(const LinkSpec& link);

}  // namespace gs
