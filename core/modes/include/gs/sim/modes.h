#pragma once
// The evaluation modes and each end of a mode's link: what every process needs to
// build its part of a run (the guide its encoder, a scout its receiver, the channel
// proxy the frame size), and nothing that needs a World. Library gs_modes links
// guide, scout, agent, belief (its rules model) and config, never gs_world: a scout
// process built on it cannot draw a world from a seed. The in-process run of a mode
// (make_mode_session, evaluate) is gs_sim's, in gs/sim/evaluation.h.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/base/spec.h"
#include "gs/config/config.h"
#include "gs/guide/guide.h"
#include "gs/link/coded_link.h"
#include "gs/link/copy_policy.h"
#include "gs/scout/scout.h"

namespace gs {

enum class EvalMode : uint8_t {
  Norm,      // p = 0, one copy, no check, no recovery: the trained policy as is
  Noised,    // the channel's p, one copy, no handling (the paper's Norm_Noised)
  Crc,       // the paper's handling: adaptive copies, CRC-8, the Message Recoverer
  Checksum,  // the same with the sum-complement checksum
  Random,    // uniform random actions: a baseline
  Belief,    // compact frames, convolutional code, interleaving, the belief-tracking scout
  Coded,     // the same coded frames decoded one at a time, the paper's recoverer on failures
};
const char* mode_name(EvalMode m);  // "norm", "noised", "crc", "checksum", "random"
bool parse_mode(const std::string& name, EvalMode& out);
// Every mode, in the order the docs list them: the one list the tools, the processes
// and the Python module name them from.
const std::vector<EvalMode>& all_modes();
std::string mode_names();  // "norm, noised, crc, checksum, random, belief, coded"
bool mode_needs_model(EvalMode m);

bool mode_locks(EvalMode m);  // scouts exchange locks before acting (belief)
// Whether the scouts tell the guide what each frame did (their V, their lock): not in
// norm and noised, whose V is fixed at 1 and which never lock.
bool mode_feedback(EvalMode m);
// The p a mode runs its channel at, given the channel's: norm's link is noise-free.
// The one place p is resolved: the tools, the processes and link_for_mode ask it.
double mode_p(EvalMode m, double channel_p);
// The mode whose link a training handling is: crc -> mode crc, none -> mode noised.
EvalMode channel_handling_mode(ChannelHandling handling);
// The link a DQN run trains over: through train.channel, its handling's mode; else
// norm (the noise-free link the report trains over).
EvalMode train_mode(const TrainSpec& train);

// The link a mode runs: its frame layout, copy policy and recovery.
struct ModeLink {
  ScoutLink scout;                     // the paper's modes
  std::unique_ptr<CodedLink> coded;    // coded modes
  std::unique_ptr<CodedLink> tracking; // belief: the scouts-only frames sent while the team is locked
  std::unique_ptr<CopyPolicy> copies;  // a prototype; clone it per party
  double p = 0;                        // the channel the mode runs over
  int frame_bits() const { return coded ? coded->block_bits() : scout.layout.frame_bits(); }  // per copy
};
ModeLink link_for_mode(EvalMode mode, const WorldSpec& world, const LinkSpec& link, double p);

// The two ends of a mode's link: what the guide sends, what scout `index` makes of it.
// escape: the loop escape every scout's policy follows (a belief scout predicts its peers by it);
// its seed is policy_seed(eval seed) (gs/base/rng.h), never the evaluation seed itself.
std::unique_ptr<FrameEncoder> make_encoder(const ModeLink& link);
std::unique_ptr<Receiver> make_receiver(EvalMode mode, const ModeLink& link, const WorldSpec& world,
                                        const LinkSpec& spec, int index,
                                        const std::vector<std::shared_ptr<const QNetwork>>& nets,
                                        const EscapeRule& escape);

}  // namespace gs
