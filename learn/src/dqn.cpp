#include "gs/learn/dqn.h"

#include <ATen/ATen.h>

#include <cmath>
#include <stdexcept>

#include "gs/base/rng.h"
#include "mlp.h"

namespace gs {

using mlp::FlatNet;
using mlp::zeros;

namespace {

const DqnParams& checked(const DqnParams& p) {
  if (p.batch < 1 || p.replay < p.batch) throw std::invalid_argument("dqn: need 1 <= batch <= replay");
  return p;
}

}  // namespace

struct DqnLearner::Impl {
  Impl(int inputs, int actions, const DqnParams& p, uint64_t seed);

  void copy_to_tensor(const Fields& obs, float* row) const;

  DqnParams params;
  std::vector<int64_t> widths;  // inputs, hidden..., actions
  Rng rng;
  FlatNet online, target, grad;
  mlp::Adam adam;

  // Replay: a ring of `capacity` transitions.
  long capacity, size = 0, next = 0;
  at::Tensor r_obs, r_next, r_action, r_reward, r_done;

  // Preallocated batch buffers and activations.
  at::Tensor index, b_obs, b_next, b_action, b_reward, b_done, target_q, dq;
  std::vector<at::Tensor> act, target_act;
  mlp::BackwardScratch scratch;
};

DqnLearner::Impl::Impl(int inputs, int actions, const DqnParams& p, uint64_t seed)
    : params(checked(p)),
      widths(mlp::layer_widths(inputs, p.hidden, actions)),
      rng(seed),
      online(widths),
      target(widths),
      grad(widths),
      adam(mlp::parameter_count(widths)),
      capacity(p.replay),
      act(mlp::layer_outputs(widths, p.batch)),
      target_act(mlp::layer_outputs(widths, p.batch)),
      scratch(widths, p.batch) {
  mlp::init_like_torch_linear(online, widths, rng);
  target.flat.copy_(online.flat);
  const int64_t in = inputs, b = p.batch;
  r_obs = zeros({capacity, in});
  r_next = zeros({capacity, in});
  r_action = zeros({capacity}, at::kLong);
  r_reward = zeros({capacity});
  r_done = zeros({capacity});
  index = zeros({b}, at::kLong);
  b_obs = zeros({b, in});
  b_next = zeros({b, in});
  b_action = zeros({b}, at::kLong);
  b_reward = zeros({b});
  b_done = zeros({b});
  target_q = zeros({b});
  dq = zeros({b, actions});
}

void DqnLearner::Impl::copy_to_tensor(const Fields& obs, float* row) const {
  if (static_cast<int64_t>(obs.size()) != widths.front())
    throw std::invalid_argument("dqn: an observation of " + std::to_string(obs.size()) + " fields for a network of " +
                                std::to_string(widths.front()) + " inputs");
  for (size_t i = 0; i < obs.size(); ++i) row[i] = static_cast<float>(obs[i] * params.input_scale);
}

DqnLearner::DqnLearner(int inputs, int actions, const DqnParams& params, uint64_t seed)
    : impl_(std::make_unique<Impl>(inputs, actions, params, seed)) {}
DqnLearner::~DqnLearner() = default;
DqnLearner::DqnLearner(DqnLearner&&) noexcept = default;
DqnLearner& DqnLearner::operator=(DqnLearner&&) noexcept = default;

Action DqnLearner::act(const Fields& obs, double epsilon) {
  Impl& m = *impl_;
  const int actions = static_cast<int>(m.widths.back());
  if (m.rng.uniform01() < epsilon) return action_from_index(static_cast<int>(m.rng.uniform(static_cast<uint32_t>(actions))));
  float x[kMaxFields];
  m.copy_to_tensor(obs, x);
  return action_from_index(mlp::argmax_output(m.online, m.widths, x));
}

void DqnLearner::remember(const Fields& obs, Action action, float reward, const Fields& next_obs, bool done) {
  Impl& m = *impl_;
  const auto in = m.widths.front();
  const long i = m.next;
  m.copy_to_tensor(obs, m.r_obs.data_ptr<float>() + i * in);
  m.copy_to_tensor(next_obs, m.r_next.data_ptr<float>() + i * in);
  m.r_action.data_ptr<int64_t>()[i] = action_index(action);
  m.r_reward.data_ptr<float>()[i] = static_cast<float>(reward * m.params.reward_scale);
  m.r_done.data_ptr<float>()[i] = done ? 1.0f : 0.0f;
  m.next = (m.next + 1) % m.capacity;
  if (m.size < m.capacity) ++m.size;
}

void DqnLearner::optimize() {
  Impl& m = *impl_;
  const int64_t b = m.params.batch;
  if (m.size < b) return;
  int64_t* idx = m.index.data_ptr<int64_t>();
  for (int64_t i = 0; i < b; ++i) idx[i] = m.rng.uniform(static_cast<uint32_t>(m.size));
  at::index_select_out(m.b_obs, m.r_obs, 0, m.index);
  at::index_select_out(m.b_next, m.r_next, 0, m.index);
  at::index_select_out(m.b_action, m.r_action, 0, m.index);
  at::index_select_out(m.b_reward, m.r_reward, 0, m.index);
  at::index_select_out(m.b_done, m.r_done, 0, m.index);

  // TD target y = r + γ max_a' Q_target(s', a'), or r at a terminal transition.
  mlp::forward(m.target, m.b_next, m.target_act);
  at::amax_out(m.target_q, m.target_act.back(), {1});
  m.target_q.mul_(1.0f - m.b_done).mul_(m.params.gamma).add_(m.b_reward);

  mlp::forward(m.online, m.b_obs, m.act);
  const at::Tensor taken = m.b_action.unsqueeze(1);
  const at::Tensor diff = m.act.back().gather(1, taken).squeeze(1) - m.target_q;

  // Explicit backward of the mean squared error through the MLP.
  m.dq.zero_();
  m.dq.scatter_(1, taken, diff.mul(2.0 / static_cast<double>(b)).unsqueeze(1));
  mlp::backward(m.online, m.b_obs, m.act, m.dq, m.grad, m.scratch);
  m.grad.flat.clamp_(-m.params.grad_clip, m.params.grad_clip);

  m.adam.step(m.online.flat, m.grad.flat, m.params.lr);
  m.target.flat.mul_(1 - m.params.tau).add_(m.online.flat, m.params.tau);
}

std::vector<float> DqnLearner::q_values(const std::vector<Fields>& obs) const {
  const Impl& m = *impl_;
  const auto n = static_cast<int64_t>(obs.size());
  at::Tensor x = zeros({n, m.widths.front()});
  for (int64_t i = 0; i < n; ++i) m.copy_to_tensor(obs[static_cast<size_t>(i)], x.data_ptr<float>() + i * x.size(1));
  std::vector<at::Tensor> out = mlp::layer_outputs(m.widths, n);
  mlp::forward(m.online, x, out);
  return std::vector<float>(out.back().data_ptr<float>(), out.back().data_ptr<float>() + out.back().numel());
}

long DqnLearner::optimize_steps() const { return impl_->adam.steps; }

QNetwork DqnLearner::network() const { return mlp::deployed(impl_->online, impl_->widths, impl_->params.input_scale); }

namespace {

Tensor to_file(const at::Tensor& t) {
  const at::Tensor c = t.to(at::kFloat).contiguous();
  return {c.sizes().vec(), std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel())};
}

void from_file(const TensorFile& file, const std::string& name, at::Tensor& t) {
  const auto it = file.tensors.find(name);
  if (it == file.tensors.end()) throw std::runtime_error("checkpoint lacks tensor '" + name + "'");
  if (it->second.shape != t.sizes().vec())
    throw std::runtime_error("checkpoint tensor '" + name + "' has another shape than this configuration's");
  const at::Tensor src = at::from_blob(const_cast<float*>(it->second.data.data()), t.sizes(), at::kFloat);
  t.copy_(src);  // converts to t's type (actions are stored as floats)
}

const std::string& meta(const TensorFile& file, const std::string& key) {
  const auto it = file.metadata.find(key);
  if (it == file.metadata.end()) throw std::runtime_error("checkpoint lacks '" + key + "'");
  return it->second;
}

}  // namespace

void DqnLearner::save(TensorFile& file, const std::string& prefix) const {
  const Impl& m = *impl_;
  file.tensors[prefix + "online"] = to_file(m.online.flat);
  file.tensors[prefix + "target"] = to_file(m.target.flat);
  file.tensors[prefix + "adam_m"] = to_file(m.adam.m);
  file.tensors[prefix + "adam_v"] = to_file(m.adam.v);
  file.tensors[prefix + "replay_obs"] = to_file(m.r_obs);
  file.tensors[prefix + "replay_next"] = to_file(m.r_next);
  file.tensors[prefix + "replay_action"] = to_file(m.r_action);
  file.tensors[prefix + "replay_reward"] = to_file(m.r_reward);
  file.tensors[prefix + "replay_done"] = to_file(m.r_done);
  file.metadata[prefix + "steps"] = std::to_string(m.adam.steps);
  file.metadata[prefix + "replay_size"] = std::to_string(m.size);
  file.metadata[prefix + "replay_next"] = std::to_string(m.next);
  file.metadata[prefix + "rng"] = std::to_string(m.rng.state());
}

void DqnLearner::load(const TensorFile& file, const std::string& prefix) {
  Impl& m = *impl_;
  from_file(file, prefix + "online", m.online.flat);
  from_file(file, prefix + "target", m.target.flat);
  from_file(file, prefix + "adam_m", m.adam.m);
  from_file(file, prefix + "adam_v", m.adam.v);
  from_file(file, prefix + "replay_obs", m.r_obs);
  from_file(file, prefix + "replay_next", m.r_next);
  from_file(file, prefix + "replay_action", m.r_action);
  from_file(file, prefix + "replay_reward", m.r_reward);
  from_file(file, prefix + "replay_done", m.r_done);
  m.adam.steps = std::stol(meta(file, prefix + "steps"));
  m.size = std::stol(meta(file, prefix + "replay_size"));
  m.next = std::stol(meta(file, prefix + "replay_next"));
  m.rng = Rng(std::stoull(meta(file, prefix + "rng")));
}

}  // namespace gs
