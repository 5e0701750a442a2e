#pragma once
// N worlds of one mode stepped together (EnvPool-style): actions in, observations
// and rewards out, as flat arrays a binding hands to numpy without copying. Each
// world is its own Session and plays its own episodes (world i: episodes i, i + N,
// i + 2N, ...), so what a world does never depends on the others or on how many
// threads step them. The Python module is a thin shell over this class.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gs/sim/evaluation.h"
#include "gs/sim/worker_pool.h"

namespace gs {

enum class ObservationKind : uint8_t {
  Decoded,  // what each scout's receiver made of its copies: the network's input (field_count bytes)
  Bits,     // the noisy copies themselves, one bit per byte, copy after copy (observation_size bytes)
};

struct VectorSpec {
  int envs = 1;
  int threads = 1;
  EvalMode mode = EvalMode::Crc;
  double p = 0;
  ChannelSpec channel;  // its p is replaced by `p`
  uint64_t seed = 1;        // worlds, and loop escape by policy_seed(seed) (as gs-eval's --seed)
  SeedStream stream = SeedStream::Eval;  // Train: the worlds gs-train learns on, apart from evaluation's
  uint64_t noise_seed = 1;  // the channel's noise (NoiseKey::seed)
  bool escape_loops = true;
  int max_steps = 5000;     // an episode reaching it is truncated
  ObservationKind observation = ObservationKind::Decoded;
  bool autoreset = true;    // a finished world starts its next episode in the same step
  bool own_messages = false;  // the caller sends its own bits (transmit_messages) instead of the guide's frames
};

class VectorSession {
 public:
  // Throws std::invalid_argument naming what is wrong.
  VectorSession(const WorldSpec& world, const LinkSpec& link, std::vector<std::shared_ptr<const QNetwork>> nets,
                const VectorSpec& spec);
  ~VectorSession();

  int envs() const { return spec_.envs; }
  int scouts() const { return world_.scouts; }
  int fields() const { return world_.field_count(); }
  int observation_size() const;  // bytes per scout's observation
  int max_copies() const { return max_copies_; }
  int frame_bits() const { return frame_bits_; }
  int message_bits() const;  // the most bits a caller's own message may have (the paper's budget)
  const VectorSpec& spec() const { return spec_; }

  // Every world starts again from its first episode, with fresh copy counts.
  void reset(uint64_t seed);
  // World i starts episode `episode` (its copy counts carry on).
  void begin(int env, uint64_t episode);
  // Every world acts (actions: envs x scouts action indices) and steps; a world
  // that has finished must be begun again first unless autoreset. Then, unless the
  // caller sends its own messages, each world's next frame crosses the link.
  void step(const uint8_t* actions);
  // The caller's messages (envs x message_bits() bits, one per byte; world i's
  // first lengths[i] are sent) cross the channel as the worlds' next frames.
  void transmit_messages(const uint8_t* bits, const int32_t* lengths);

  // What the last reset/begin/step/transmit left, row-major:
  const uint8_t* observations() const { return observations_.data(); }  // envs x scouts x observation_size
  const uint8_t* held() const { return held_.data(); }            // envs x scouts: will hold still (STAY)
  const uint8_t* check_failed() const { return check_failed_.data(); }  // envs x scouts
  const int32_t* bits_flipped() const { return bits_flipped_.data(); }  // envs x scouts
  const int32_t* copies() const { return copies_.data(); }        // envs: V of the frame
  const int32_t* channel_bits() const { return channel_bits_.data(); }  // envs: bits each scout received
  const float* rewards() const { return rewards_.data(); }        // envs: the team reward of the step
  const uint8_t* terminated() const { return terminated_.data(); }
  const uint8_t* truncated() const { return truncated_.data(); }
  const int64_t* episodes() const { return episodes_.data(); }    // envs: the episode the observation belongs to
  const uint8_t* states() const { return states_.data(); }        // envs x fields: the guide's view (not the scouts')
  const int32_t* steps() const { return steps_.data(); }          // envs: steps into the episode
  const int32_t* guide_rewards() const { return guide_rewards_.data(); }  // envs: the reward the guide sends with the state
  // Of the episode a world finished in the last step (where terminated or truncated):
  const int32_t* final_steps() const { return final_steps_.data(); }
  const int64_t* final_returns() const { return final_returns_.data(); }
  const uint64_t* final_digests() const { return final_digests_.data(); }

  const World& world(int env) const;  // world i, for drawing it (not for a scout)

 private:
  struct Env;
  void step_env(int i, const uint8_t* actions);
  void begin_env(int i, uint64_t episode);
  void transmit_env(int i, const BitFrame* message);
  void publish_observations(int i);

  WorldSpec world_;
  LinkSpec link_;
  std::vector<std::shared_ptr<const QNetwork>> nets_;
  VectorSpec spec_;
  int max_copies_ = 1;
  int frame_bits_ = 0;
  std::vector<std::unique_ptr<Env>> worlds_;
  WorkerPool pool_;

  std::vector<uint8_t> observations_, held_, check_failed_, terminated_, truncated_, states_;
  std::vector<int32_t> bits_flipped_, copies_, channel_bits_, steps_, guide_rewards_, final_steps_;
  std::vector<float> rewards_;
  std::vector<int64_t> episodes_, final_returns_;
  std::vector<uint64_t> final_digests_;
};

// The most copies a mode's guide sends of one frame.
int mode_max_copies(EvalMode mode, const LinkSpec& link);

}  // namespace gs
