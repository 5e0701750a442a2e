#pragma once
// A Q-network as deployed: an MLP with ReLU between layers, evaluated with Eigen
// (about a microsecond per decision; no LibTorch needed to act). Its weights use
// PyTorch's nn.Sequential naming ("0.weight", "0.bias", "2.weight", ...), so the
// same file loads into torch.nn.Sequential(Linear, ReLU, ..., Linear).
#include <memory>
#include <string>
#include <unordered_set>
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

class QNetwork {
 public:
  explicit QNetwork(std::vector<DenseLayer> layers);  // throws if the shapes do not chain
  static QNetwork from_tensors(const TensorFile& file, const std::string& where);
  TensorFile to_tensors() const;

  int inputs() const { return layers_.front().inputs; }
  int outputs() const { return layers_.back().outputs; }
  const std::vector<DenseLayer>& layers() const { return layers_; }

  static constexpr int kMaxWidth = 1024;  // widest layer: activations live on the stack
  static constexpr int kMaxLayers = 16;

  // q[0..outputs) for one input x[0..inputs). Thread-safe.
  void evaluate(const float* x, float* q) const;
  // The greedy action for an observation (raw coordinates); first on ties.
  Action greedy(const Fields& observation) const;

 private:
  std::vector<DenseLayer> layers_;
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
};

// Acts greedily with a Q-network: the deployed scout's policy.
//
// With loop escape on, a scout that receives an observation it already acted on
// this episode takes a random action instead. The world and every scout's policy
// are deterministic, so a repeated state means the team would repeat the same
// steps for ever (until the 5000-step cap); it never fires otherwise. Off, the
// policy is the report's pure greedy one.
class GreedyPolicy final : public Policy {
 public:
  GreedyPolicy(std::shared_ptr<const QNetwork> net, const EscapeRule& escape, int scout_index);
  void begin_episode(uint64_t episode) override;
  Action act(const Fields& observation) override;
  long escapes() const { return escapes_; }  // random actions taken so far

 private:
  std::shared_ptr<const QNetwork> net_;
  EscapeRule escape_;
  int scout_index_;
  Rng rng_{0};
  std::unordered_set<uint64_t> seen_;  // hashes of the observations acted on this episode
  long escapes_ = 0;
};

// A trained model: one Q-network per scout, files scout1.safetensors ... in a folder.
std::string scout_model_path(const std::string& model_dir, int scout_index);
std::vector<std::shared_ptr<const QNetwork>> load_model(const std::string& model_dir, int scouts);

}  // namespace gs
