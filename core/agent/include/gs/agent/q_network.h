#pragma once
// A Q-network as deployed: an MLP with ReLU between layers, evaluated with Eigen
// (about a microsecond per decision; no LibTorch needed to act). Its weights use
// PyTorch's nn.Sequential naming ("0.weight", "0.bias", "2.weight", ...), so the
// same file loads into torch.nn.Sequential(Linear, ReLU, ..., Linear).
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "gs/agent/tensor_file.h"
#include "gs/base/geometry.h"
#include "gs/base/spec.h"
#include "gs/scout/policy.h"

namespace gs {

struct DenseLayer {
  int inputs = 0;
  int outputs = 0;
  std::vector<float> weight;  // outputs x inputs, row-major (PyTorch's Linear.weight)
  std::vector<float> bias;    // outputs
};

// One Linear layer seen in place: weight is outputs x inputs, row-major.
struct LayerView {
  int inputs;
  int outputs;
  const float* weight;
  const float* bias;
};

// q = MLP(x): Linear layers with ReLU between them, activations on the stack
// (no layer wider than QNetwork::kMaxWidth). Used by the deployed network and by
// the learner's action selection alike.
void mlp_forward(const LayerView* layers, int count, const float* x, float* q);

// The index of the largest of q[0..n), the first on ties.
int argmax(const float* q, int n);

// A team's joint network as one scout deploys it: its outputs are the logits of every
// joint action (kActionCount^scouts of them, scout 1's action the lowest base-5 digit);
// greedy() takes their argmax and returns this scout's digit. Every scout runs the same
// network on the same observation, so the team acts on one decision: separate networks
// each err on their own, and two scouts making for one goal, each sure the other goes
// elsewhere, is how a greedy team falls into loops. scouts == 0: the scout's own network.
struct JointRole {
  int scouts = 0;
  int scout_index = 0;  // 0-based
};

// kActionCount^scouts, the outputs of a joint network; 0 past what a layer may hold.
int joint_action_count(int scouts);
// The most scouts one joint network can serve (its outputs fit a layer).
int max_joint_scouts();
// Scout scout_index's action in a joint action index (its base-5 digit).
Action joint_part(int joint_action, int scout_index);
// The joint action index of every scout's action (scout 1's the lowest digit).
int joint_index(const std::vector<Action>& joint);

class QNetwork {
 public:
  // Throws if the shapes do not chain, or a joint role does not fit the last layer.
  explicit QNetwork(std::vector<DenseLayer> layers, JointRole joint = {});
  // A joint network's file says so in its metadata: joint_scouts M, joint_scout i (1-based).
  static QNetwork from_tensors(const TensorFile& file, const std::string& where);
  TensorFile to_tensors() const;

  int inputs() const { return layers_.front().inputs; }
  int outputs() const { return layers_.back().outputs; }
  const JointRole& joint() const { return joint_; }
  const std::vector<DenseLayer>& layers() const { return layers_; }

  static constexpr int kMaxWidth = 1024;  // widest layer: activations live on the stack
  static constexpr int kMaxLayers = 16;

  // q[0..outputs) for one input x[0..inputs). Thread-safe.
  void evaluate(const float* x, float* q) const;
  // The greedy action for an observation (raw coordinates); first on ties (a joint
  // network's: this scout's part of the first best joint action). rank > 0: the
  // output ranked there instead (1 the second best), as a joint team escapes a loop.
  Action greedy(const Fields& observation, int rank = 0) const { return action_of_output(greedy_output(observation, rank)); }
  // The output greedy() acts on (a joint network's: the whole joint action index).
  int greedy_output(const Fields& observation, int rank = 0) const;
  // This scout's action in an output: the output itself, or its digit of a joint one.
  Action action_of_output(int output) const {
    return joint_.scouts > 0 ? joint_part(output, joint_.scout_index) : action_from_index(output);
  }
  // The same layers, weight for weight (the roles may differ).
  bool same_weights(const QNetwork& other) const;

 private:
  std::vector<DenseLayer> layers_;
  JointRole joint_;
};

// The loop escape of GreedyPolicy, as a teammate needs it to predict a scout: on or
// off, and the seed its random actions come from (with the scout's index and the
// episode). A belief scout runs the same rule for its peers.
struct EscapeRule {
  bool enabled = true;
  uint64_t seed = 1;
  // The generator scout `scout_index` draws its escape actions from in `episode`.
  Rng episode_rng(int scout_index, uint64_t episode) const;
  // The key under which an observation counts as seen.
  static uint64_t key(const Fields& observation);
  // An escape action: uniform over the actions, one draw of rng.
  static Action draw(Rng& rng) { return action_from_index(static_cast<int>(rng.uniform(kActionCount))); }
  // A joint team escapes by rank: met again for the k-th time (k = 1, 2, ...), an
  // observation gets the k-th best joint action instead of the best, a decision every
  // scout makes alike where independent draws would scatter the team; past
  // kRankedEscapes repeats, the random draw. A scout's own network always draws.
  static constexpr int kRankedEscapes = 4;
  static bool ranked(const QNetwork& net, int repeats) { return net.joint().scouts > 0 && repeats <= kRankedEscapes; }
};

// Acts greedily with a Q-network: the deployed scout's policy.
//
// With loop escape on, a scout that receives an observation it already acted on
// this episode takes a random action instead (a joint network's scout: the rank
// EscapeRule::ranked gives). The world and every scout's policy
// are deterministic, so a repeated state means the team would repeat the same
// steps for ever (until the 5000-step cap); it never fires otherwise. Off, the
// policy is the report's pure greedy one.
class GreedyPolicy final : public Policy {
 public:
  GreedyPolicy(std::shared_ptr<const QNetwork> net, const EscapeRule& escape, int scout_index);
  void begin_episode(uint64_t episode) override;
  Action act(const Fields& observation) override;
  long escapes() const { return escapes_; }  // escape actions taken so far

 private:
  std::shared_ptr<const QNetwork> net_;
  EscapeRule escape_;
  int scout_index_;
  Rng rng_{0};
  std::unordered_map<uint64_t, int> seen_;  // the observations acted on this episode (hashes), how often
  long escapes_ = 0;
};

// A trained model: one Q-network per scout, files scout1.safetensors ... in a folder.
std::string scout_model_path(const std::string& model_dir, int scout_index);
std::vector<std::shared_ptr<const QNetwork>> load_model(const std::string& model_dir, int scouts);

}  // namespace gs
