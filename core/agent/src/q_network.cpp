#include "gs/agent/q_network.h"

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gs {

namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

int joint_action_count(int scouts) {
  int n = 1;
  for (int i = 0; i < scouts; ++i) {
    n *= kActionCount;
    if (n > QNetwork::kMaxWidth) return 0;
  }
  return n;
}

int max_joint_scouts() {
  int scouts = 0;
  while (joint_action_count(scouts + 1) > 0) ++scouts;
  return scouts;
}

Action joint_part(int joint_action, int scout_index) {
  for (int i = 0; i < scout_index; ++i) joint_action /= kActionCount;
  return action_from_index(joint_action % kActionCount);
}

int joint_index(const std::vector<Action>& joint) {
  int index = 0;
  for (size_t i = joint.size(); i-- > 0;) index = index * kActionCount + action_index(joint[i]);
  return index;
}

QNetwork::QNetwork(std::vector<DenseLayer> layers, JointRole joint) : layers_(std::move(layers)), joint_(joint) {
  if (layers_.empty() || layers_.size() > static_cast<size_t>(kMaxLayers))
    throw std::invalid_argument("QNetwork: " + std::to_string(layers_.size()) + " layers; 1 to " +
                                std::to_string(kMaxLayers) + " are supported");
  for (size_t i = 0; i < layers_.size(); ++i) {
    const DenseLayer& l = layers_[i];
    if (l.inputs < 1 || l.outputs < 1 || l.inputs > kMaxWidth || l.outputs > kMaxWidth)
      throw std::invalid_argument("QNetwork: layer " + std::to_string(i) + " is " + std::to_string(l.inputs) + "x" +
                                  std::to_string(l.outputs) + "; widths must be in [1, " + std::to_string(kMaxWidth) +
                                  "]");
    if (l.weight.size() != static_cast<size_t>(l.inputs) * static_cast<size_t>(l.outputs) ||
        l.bias.size() != static_cast<size_t>(l.outputs))
      throw std::invalid_argument("QNetwork: layer " + std::to_string(i) + " has the wrong number of weights");
    if (i > 0 && layers_[i - 1].outputs != l.inputs)
      throw std::invalid_argument("QNetwork: layer " + std::to_string(i) + " takes " + std::to_string(l.inputs) +
                                  " inputs but layer " + std::to_string(i - 1) + " gives " +
                                  std::to_string(layers_[i - 1].outputs));
  }
  if (joint_.scouts == 0) return;
  if (joint_.scouts < 1 || joint_action_count(joint_.scouts) != outputs() || joint_.scout_index < 0 ||
      joint_.scout_index >= joint_.scouts)
    throw std::invalid_argument("QNetwork: a joint network of " + std::to_string(outputs()) + " outputs for scout " +
                                std::to_string(joint_.scout_index + 1) + " of " + std::to_string(joint_.scouts) +
                                " (it needs 5^scouts outputs and a scout among them)");
}

namespace {

int metadata_number(const TensorFile& file, const std::string& key, const std::string& where) {
  const std::string& text = file.metadata.at(key);
  try {
    size_t used = 0;
    const int n = std::stoi(text, &used);
    if (used == text.size()) return n;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(where + ": metadata " + key + " '" + text + "' is not a number");
}

JointRole joint_role_of(const TensorFile& file, const std::string& where) {
  const bool scouts = file.metadata.count("joint_scouts") > 0, scout = file.metadata.count("joint_scout") > 0;
  if (!scouts && !scout) return {};
  if (!scouts || !scout) throw std::runtime_error(where + ": metadata has one of joint_scouts and joint_scout, not both");
  return {metadata_number(file, "joint_scouts", where), metadata_number(file, "joint_scout", where) - 1};
}

}  // namespace

QNetwork QNetwork::from_tensors(const TensorFile& file, const std::string& where) {
  // nn.Sequential(Linear, ReLU, Linear, ...): Linear k is entry 2k.
  std::vector<DenseLayer> layers;
  for (int k = 0;; ++k) {
    const std::string prefix = std::to_string(2 * k);
    const auto w = file.tensors.find(prefix + ".weight");
    const auto b = file.tensors.find(prefix + ".bias");
    if (w == file.tensors.end() && b == file.tensors.end()) break;
    if (w == file.tensors.end() || b == file.tensors.end())
      throw std::runtime_error(where + ": layer " + prefix + " lacks its " +
                               (w == file.tensors.end() ? "weight" : "bias"));
    if (w->second.shape.size() != 2 || b->second.shape.size() != 1 || b->second.shape[0] != w->second.shape[0])
      throw std::runtime_error(where + ": layer " + prefix + " has shapes that are not a Linear layer's");
    DenseLayer l;
    l.outputs = static_cast<int>(w->second.shape[0]);
    l.inputs = static_cast<int>(w->second.shape[1]);
    l.weight = w->second.data;
    l.bias = b->second.data;
    layers.push_back(std::move(l));
  }
  if (layers.empty()) throw std::runtime_error(where + ": no layers named 0.weight, 0.bias, 2.weight, ...");
  const JointRole joint = joint_role_of(file, where);
  try {
    return QNetwork(std::move(layers), joint);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
}

TensorFile QNetwork::to_tensors() const {
  TensorFile file;
  for (size_t k = 0; k < layers_.size(); ++k) {
    const DenseLayer& l = layers_[k];
    const std::string prefix = std::to_string(2 * k);
    file.tensors[prefix + ".weight"] = {{l.outputs, l.inputs}, l.weight};
    file.tensors[prefix + ".bias"] = {{l.outputs}, l.bias};
  }
  if (joint_.scouts > 0) {
    file.metadata["joint_scouts"] = std::to_string(joint_.scouts);
    file.metadata["joint_scout"] = std::to_string(joint_.scout_index + 1);
  }
  return file;
}

// GCC 12 flags Eigen's AVX-512 kernels on the scratch arrays as maybe-uninitialised;
// every element read was written by the layer before.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
void mlp_forward(const LayerView* layers, int count, const float* x, float* q) {
  float a[QNetwork::kMaxWidth];
  float b[QNetwork::kMaxWidth];
  const float* in = x;
  for (int k = 0; k < count; ++k) {
    const LayerView& l = layers[k];
    const bool last = k + 1 == count;
    float* out = last ? q : (k % 2 == 0 ? a : b);
    Eigen::Map<const RowMatrix> w(l.weight, l.outputs, l.inputs);
    Eigen::Map<const Eigen::VectorXf> bias(l.bias, l.outputs);
    Eigen::Map<const Eigen::VectorXf> input(in, l.inputs);
    Eigen::Map<Eigen::VectorXf> y(out, l.outputs);
    y.noalias() = w * input + bias;
    if (!last) y = y.cwiseMax(0.0f);
    in = out;
  }
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

int argmax(const float* q, int n) {
  int best = 0;
  for (int a = 1; a < n; ++a)
    if (q[a] > q[best]) best = a;
  return best;
}

void QNetwork::evaluate(const float* x, float* q) const {
  LayerView views[kMaxLayers];
  for (size_t k = 0; k < layers_.size(); ++k) {
    const DenseLayer& l = layers_[k];
    views[k] = {l.inputs, l.outputs, l.weight.data(), l.bias.data()};
  }
  mlp_forward(views, static_cast<int>(layers_.size()), x, q);
}

int QNetwork::greedy_output(const Fields& observation, int rank) const {
  if (static_cast<int>(observation.size()) != inputs())
    throw std::invalid_argument("QNetwork: observation has " + std::to_string(observation.size()) +
                                " fields, the network takes " + std::to_string(inputs()));
  float x[kMaxFields];
  for (size_t i = 0; i < observation.size(); ++i) x[i] = observation[i];
  float q[kMaxWidth];
  evaluate(x, q);
  int best = argmax(q, outputs());
  for (int r = 0; r < std::min(rank, outputs() - 1); ++r) {  // the next best: first on ties, as argmax
    q[best] = -std::numeric_limits<float>::infinity();
    best = argmax(q, outputs());
  }
  return best;
}

bool QNetwork::same_weights(const QNetwork& other) const {
  if (layers_.size() != other.layers_.size()) return false;
  for (size_t k = 0; k < layers_.size(); ++k) {
    const DenseLayer &a = layers_[k], &b = other.layers_[k];
    if (a.inputs != b.inputs || a.outputs != b.outputs || a.weight != b.weight || a.bias != b.bias) return false;
  }
  return true;
}

Rng EscapeRule::episode_rng(int scout_index, uint64_t episode) const {
  return Rng(episode_seed(SeedStream::Policy, hash_combine(seed, static_cast<uint64_t>(scout_index)), episode));
}

uint64_t EscapeRule::key(const Fields& observation) {
  uint64_t key = observation.size();
  for (uint8_t v : observation) key = hash_combine(key, v);
  return key;
}

GreedyPolicy::GreedyPolicy(std::shared_ptr<const QNetwork> net, const EscapeRule& escape, int scout_index)
    : net_(std::move(net)), escape_(escape), scout_index_(scout_index) {}

void GreedyPolicy::begin_episode(uint64_t episode) {
  rng_ = escape_.episode_rng(scout_index_, episode);
  seen_.clear();
}

Action GreedyPolicy::act(const Fields& observation) {
  if (!escape_.enabled) return net_->greedy(observation);
  const int repeats = seen_[EscapeRule::key(observation)]++;
  if (repeats == 0) return net_->greedy(observation);
  ++escapes_;
  return EscapeRule::ranked(*net_, repeats) ? net_->greedy(observation, repeats) : EscapeRule::draw(rng_);
}

std::string scout_model_path(const std::string& model_dir, int scout_index) {
  return model_dir + "/scout" + std::to_string(scout_index + 1) + ".safetensors";
}

std::vector<std::shared_ptr<const QNetwork>> load_model(const std::string& model_dir, int scouts) {
  std::vector<std::shared_ptr<const QNetwork>> nets;
  for (int i = 0; i < scouts; ++i) {
    const std::string path = scout_model_path(model_dir, i);
    auto net = std::make_shared<const QNetwork>(QNetwork::from_tensors(read_tensor_file(path), path));
    const JointRole& joint = net->joint();
    if (joint.scouts == 0 && net->outputs() != kActionCount)
      throw std::runtime_error(path + ": the network has " + std::to_string(net->outputs()) + " outputs, not " +
                               std::to_string(kActionCount) + " actions");
    if (joint.scouts > 0 && (joint.scouts != scouts || joint.scout_index != i))
      throw std::runtime_error(path + ": a joint network for scout " + std::to_string(joint.scout_index + 1) + " of " +
                               std::to_string(joint.scouts) + ", in the folder of scout " + std::to_string(i + 1) +
                               " of " + std::to_string(scouts));
    nets.push_back(std::move(net));
  }
  return nets;
}

}  // namespace gs
