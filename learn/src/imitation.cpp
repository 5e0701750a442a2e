#include "gs/learn/imitation.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gs/base/rng.h"
#include "mlp.h"

namespace gs {

LabelledStates::LabelledStates(int inputs, int scouts, bool optimal_sets)
    : inputs_(inputs), scouts_(scouts),
      set_words_(optimal_sets ? (static_cast<size_t>(joint_action_count(scouts)) + 63) / 64 : 0) {}

void LabelledStates::add(const Fields& observation, const std::vector<Action>& joint, const std::vector<int>* optimal_set) {
  if (static_cast<int>(observation.size()) != inputs_ || static_cast<int>(joint.size()) != scouts_)
    throw std::invalid_argument("labelled states: " + std::to_string(observation.size()) + " fields and " +
                                std::to_string(joint.size()) + " actions for rows of " + std::to_string(inputs_) +
                                " and " + std::to_string(scouts_));
  if ((optimal_set != nullptr) != has_optimal_sets())
    throw std::invalid_argument(has_optimal_sets() ? "labelled states: a row without its optimal set"
                                                   : "labelled states: an optimal set for rows that keep none");
  std::vector<uint64_t> set(set_words_, 0);
  if (optimal_set)
    for (int j : *optimal_set) {
      if (j < 0 || j >= joint_action_count(scouts_))
        throw std::invalid_argument("labelled states: joint action " + std::to_string(j) + " of " + std::to_string(scouts_) +
                                    " scouts (0 to " + std::to_string(joint_action_count(scouts_) - 1) + ")");
      set[static_cast<size_t>(j) / 64] |= uint64_t{1} << (j % 64);
    }
  for (double f : observation) fields_.push_back(static_cast<float>(f));
  for (Action a : joint) labels_.push_back(action_index(a));
  optimal_.insert(optimal_.end(), set.begin(), set.end());
}

struct ImitationLearner::Impl {
  Impl(int inputs, int actions, const std::vector<int>& hidden, double scale, const ImitationParams& p, uint64_t seed)
      : params(p), input_scale(scale), widths(mlp::layer_widths(inputs, hidden, actions)), rng(seed), net(widths),
        grad(widths), adam(mlp::parameter_count(widths)) {
    mlp::init_like_torch_linear(net, widths, rng);
  }

  // The set's fields, scaled, and one scout's labels, as tensors.
  // (scaled in double and rounded once, as act() scales an observation)
  at::Tensor inputs_of(const LabelledStates& states) const {
    at::Tensor x = mlp::zeros({states.rows(), states.inputs()});
    float* scaled = x.data_ptr<float>();
    const std::vector<float>& raw = states.fields();
    for (size_t i = 0; i < raw.size(); ++i) scaled[i] = static_cast<float>(raw[i] * input_scale);
    return x;
  }
  static at::Tensor labels_of(const LabelledStates& states, int scout) {
    const at::Tensor all = at::from_blob(const_cast<int64_t*>(states.labels().data()), {states.rows(), states.scouts()},
                                         at::kLong);
    if (scout != kJoint) return all.select(1, scout).contiguous();
    at::Tensor joint = mlp::zeros({states.rows()}, at::kLong);
    for (int i = states.scouts(); i-- > 0;) joint.mul_(kActionCount).add_(all.select(1, i));
    return joint;
  }
  // Row rows[i]'s optimal set as row i of `mask` (true: in the set).
  static void sets_of(const LabelledStates& states, const int64_t* rows, at::Tensor& mask) {
    bool* out = mask.data_ptr<bool>();
    const int64_t n = mask.size(0), actions = mask.size(1);
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < actions; ++j) out[i * actions + j] = states.in_optimal_set(rows[i], static_cast<int>(j));
  }
  bool set_valued(const LabelledStates& states, int scout) const { return scout == kJoint && states.has_optimal_sets(); }
  void shuffle(std::vector<int64_t>& order) {
    for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.uniform(static_cast<uint32_t>(i))]);
  }
  void step(const at::Tensor& x, const at::Tensor& y, std::vector<at::Tensor>& out, mlp::BackwardScratch& scratch,
            at::Tensor& d_logits, const at::Tensor& minus_one);
  void set_step(const at::Tensor& x, const at::Tensor& in_set, std::vector<at::Tensor>& out, mlp::BackwardScratch& scratch,
                at::Tensor& d_logits);

  ImitationParams params;
  double input_scale;
  std::vector<int64_t> widths;
  Rng rng;
  mlp::FlatNet net, grad;
  mlp::Adam adam;
};

// One Adam step on the mean softmax cross-entropy of a minibatch: d loss / d logits
// is (softmax - one_hot(label)) / batch.
void ImitationLearner::Impl::step(const at::Tensor& x, const at::Tensor& y, std::vector<at::Tensor>& out,
                                  mlp::BackwardScratch& scratch, at::Tensor& d_logits, const at::Tensor& minus_one) {
  mlp::forward(net, x, out);
  at::softmax_out(d_logits, out.back(), 1);
  d_logits.scatter_add_(1, y.unsqueeze(1), minus_one);
  d_logits.div_(static_cast<double>(x.size(0)));
  mlp::backward(net, x, out, d_logits, grad, scratch);
  adam.step(net.flat, grad.flat, params.lr);
}

// One Adam step on the mean of -log P(set) over a minibatch: d / d logits is
// softmax - softmax restricted to the set (renormalised), computed as the softmax of
// the logits with every action outside the set at -inf, so it never divides by 0.
void ImitationLearner::Impl::set_step(const at::Tensor& x, const at::Tensor& in_set, std::vector<at::Tensor>& out,
                                      mlp::BackwardScratch& scratch, at::Tensor& d_logits) {
  mlp::forward(net, x, out);
  at::softmax_out(d_logits, out.back(), 1);
  d_logits.sub_(at::softmax(out.back().masked_fill(in_set.logical_not(), -INFINITY), 1));
  d_logits.div_(static_cast<double>(x.size(0)));
  mlp::backward(net, x, out, d_logits, grad, scratch);
  adam.step(net.flat, grad.flat, params.lr);
}

ImitationLearner::ImitationLearner(int inputs, int actions, const std::vector<int>& hidden, double input_scale,
                                   const ImitationParams& params, uint64_t seed)
    : impl_(std::make_unique<Impl>(inputs, actions, hidden, input_scale, params, seed)) {}
ImitationLearner::~ImitationLearner() = default;
ImitationLearner::ImitationLearner(ImitationLearner&&) noexcept = default;
ImitationLearner& ImitationLearner::operator=(ImitationLearner&&) noexcept = default;

void ImitationLearner::fit(const LabelledStates& states, int scout) {
  Impl& m = *impl_;
  const int64_t rows = states.rows();
  if (rows == 0) return;
  const int64_t batch = std::min<int64_t>(m.params.batch, rows);
  const at::Tensor x = m.inputs_of(states);
  const at::Tensor y = Impl::labels_of(states, scout);
  std::vector<int64_t> order(static_cast<size_t>(rows));
  for (int64_t i = 0; i < rows; ++i) order[static_cast<size_t>(i)] = i;
  at::Tensor index = mlp::zeros({batch}, at::kLong), bx = mlp::zeros({batch, states.inputs()}),
             by = mlp::zeros({batch}, at::kLong), d_logits = mlp::zeros({batch, m.widths.back()});
  const bool set_valued = m.set_valued(states, scout);
  at::Tensor in_set = set_valued ? mlp::zeros({batch, m.widths.back()}, at::kBool) : at::Tensor();
  const at::Tensor minus_one = at::full({batch, 1}, -1.0f);
  std::vector<at::Tensor> out = mlp::layer_outputs(m.widths, batch);
  mlp::BackwardScratch scratch(m.widths, batch);
  for (int epoch = 0; epoch < m.params.epochs; ++epoch) {
    m.shuffle(order);
    // Whole minibatches only: the rows a shuffle leaves over come first in another epoch.
    for (int64_t first = 0; first + batch <= rows; first += batch) {
      std::copy(order.begin() + first, order.begin() + first + batch, index.data_ptr<int64_t>());
      at::index_select_out(bx, x, 0, index);
      if (set_valued) {
        Impl::sets_of(states, index.data_ptr<int64_t>(), in_set);
        m.set_step(bx, in_set, out, scratch, d_logits);
        continue;
      }
      at::index_select_out(by, y, 0, index);
      m.step(bx, by, out, scratch, d_logits, minus_one);
    }
  }
}

double ImitationLearner::accuracy(const LabelledStates& states, int scout) const {
  const Impl& m = *impl_;
  const int64_t rows = states.rows();
  if (rows == 0) return 0;
  const at::Tensor x = m.inputs_of(states);
  const at::Tensor y = Impl::labels_of(states, scout);
  constexpr int64_t kChunk = 65536;
  int64_t right = 0;
  for (int64_t first = 0; first < rows; first += kChunk) {
    const int64_t n = std::min(kChunk, rows - first);
    std::vector<at::Tensor> out = mlp::layer_outputs(m.widths, n);
    mlp::forward(m.net, x.narrow(0, first, n), out);
    const at::Tensor best = out.back().argmax(1);
    if (!m.set_valued(states, scout)) {
      right += best.eq(y.narrow(0, first, n)).sum().item<int64_t>();
      continue;
    }
    const int64_t* b = best.data_ptr<int64_t>();
    for (int64_t i = 0; i < n; ++i) right += states.in_optimal_set(first + i, static_cast<int>(b[i]));
  }
  return static_cast<double>(right) / static_cast<double>(rows);
}

int ImitationLearner::best_output(const Fields& observation) const {
  const Impl& m = *impl_;
  if (static_cast<int64_t>(observation.size()) != m.widths.front())
    throw std::invalid_argument("imitation: an observation of " + std::to_string(observation.size()) +
                                " fields for a network of " + std::to_string(m.widths.front()) + " inputs");
  float x[kMaxFields];
  for (size_t i = 0; i < observation.size(); ++i) x[i] = static_cast<float>(observation[i] * m.input_scale);
  return mlp::argmax_output(m.net, m.widths, x);
}

QNetwork ImitationLearner::network() const { return mlp::deployed(impl_->net, impl_->widths, impl_->input_scale); }

}  // namespace gs
