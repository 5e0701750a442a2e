#include "gs/learn/dqn.h"

#include <ATen/ATen.h>

#include <cmath>
#include <stdexcept>

#include "gs/base/rng.h"

namespace gs {

namespace {

// Adam's constants, as torch.optim.Adam's defaults.
constexpr double kBeta1 = 0.9;
constexpr double kBeta2 = 0.999;
constexpr double kAdamEps = 1e-8;

at::Tensor zeros(at::IntArrayRef shape, at::ScalarType type = at::kFloat) {
  return at::zeros(shape, at::TensorOptions().dtype(type));
}

// Views of one network's Linear layers inside a flat parameter buffer, so that
// Adam, clipping and the soft update are each one vectorised op on the buffer.
struct FlatNet {
  at::Tensor flat;
  std::vector<at::Tensor> weight, bias;

  FlatNet(const std::vector<int64_t>& widths, int64_t total) : flat(zeros({total})) {
    int64_t offset = 0;
    for (size_t k = 0; k + 1 < widths.size(); ++k) {
      const int64_t in = widths[k], out = widths[k + 1];
      weight.push_back(flat.narrow(0, offset, out * in).view({out, in}));
      offset += out * in;
      bias.push_back(flat.narrow(0, offset, out));
      offset += out;
    }
  }
};

int64_t parameter_count(const std::vector<int64_t>& widths) {
  int64_t n = 0;
  for (size_t k = 0; k + 1 < widths.size(); ++k) n += widths[k + 1] * (widths[k] + 1);
  return n;
}

}  // namespace

struct DqnLearner::Impl {
  Impl(int inputs, int actions, const DqnParams& p, uint64_t seed);

  void forward(const FlatNet& net, const at::Tensor& x, std::vector<at::Tensor>& act) const;
  void copy_to_tensor(const Fields& obs, float* row) const;

  DqnParams params;
  std::vector<int64_t> widths;  // inputs, hidden..., actions
  Rng rng;
  FlatNet online, target, grad;
  at::Tensor adam_m, adam_v, adam_denom;
  long steps = 0;

  // Replay: a ring of `capacity` transitions.
  long capacity, size = 0, next = 0;
  at::Tensor r_obs, r_next, r_action, r_reward, r_done;

  // Preallocated batch buffers and activations.
  at::Tensor index, b_obs, b_next, b_action, b_reward, b_done, target_q, dq;
  std::vector<at::Tensor> act, target_act, delta, relu_grad;
};

DqnLearner::Impl::Impl(int inputs, int actions, const DqnParams& p, uint64_t seed)
    : params(p),
      widths([&] {
        std::vector<int64_t> w{inputs};
        for (int h : p.hidden) w.push_back(h);
        w.push_back(actions);
        return w;
      }()),
      rng(seed),
      online(widths, parameter_count(widths)),
      target(widths, parameter_count(widths)),
      grad(widths, parameter_count(widths)),
      adam_m(zeros({parameter_count(widths)})),
      adam_v(zeros({parameter_count(widths)})),
      adam_denom(zeros({parameter_count(widths)})),
      capacity(p.replay) {
  if (p.batch < 1 || p.replay < p.batch) throw std::invalid_argument("dqn: need 1 <= batch <= replay");
  // torch.nn.Linear's default initialisation: U(-1/sqrt(fan_in), 1/sqrt(fan_in))
  // for weights and biases alike, drawn from our generator.
  for (size_t k = 0; k < online.weight.size(); ++k) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(widths[k]));
    for (at::Tensor* t : {&online.weight[k], &online.bias[k]}) {
      float* d = t->data_ptr<float>();
      for (int64_t i = 0; i < t->numel(); ++i) d[i] = static_cast<float>((2 * rng.uniform01() - 1) * bound);
    }
  }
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
  for (size_t k = 1; k < widths.size(); ++k) {
    act.push_back(zeros({b, widths[k]}));
    target_act.push_back(zeros({b, widths[k]}));
    delta.push_back(zeros({b, widths[k]}));
    relu_grad.push_back(zeros({b, widths[k]}));
  }
}

void DqnLearner::Impl::forward(const FlatNet& net, const at::Tensor& x, std::vector<at::Tensor>& out) const {
  const at::Tensor* in = &x;
  for (size_t k = 0; k < net.weight.size(); ++k) {
    at::addmm_out(out[k], net.bias[k], *in, net.weight[k].t());
    if (k + 1 < net.weight.size()) out[k].relu_();
    in = &out[k];
  }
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
  // Batch-1 forward without ATen's per-op overhead: the same kernel the deployed
  // network runs, on the online weights in place.
  LayerView views[QNetwork::kMaxLayers];
  for (size_t k = 0; k < m.online.weight.size(); ++k)
    views[k] = {static_cast<int>(m.widths[k]), static_cast<int>(m.widths[k + 1]), m.online.weight[k].data_ptr<float>(),
                m.online.bias[k].data_ptr<float>()};
  float x[kMaxFields];
  m.copy_to_tensor(obs, x);
  float q[QNetwork::kMaxWidth];
  mlp_forward(views, static_cast<int>(m.online.weight.size()), x, q);
  return action_from_index(argmax(q, actions));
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
  m.forward(m.target, m.b_next, m.target_act);
  at::amax_out(m.target_q, m.target_act.back(), {1});
  m.target_q.mul_(1.0f - m.b_done).mul_(m.params.gamma).add_(m.b_reward);

  m.forward(m.online, m.b_obs, m.act);
  const at::Tensor taken = m.b_action.unsqueeze(1);
  const at::Tensor diff = m.act.back().gather(1, taken).squeeze(1) - m.target_q;

  // Explicit backward of the mean squared error through the MLP.
  m.dq.zero_();
  m.dq.scatter_(1, taken, diff.mul(2.0 / static_cast<double>(b)).unsqueeze(1));
  const at::Tensor* d = &m.dq;
  for (size_t k = m.online.weight.size(); k-- > 0;) {
    const at::Tensor& input = k == 0 ? m.b_obs : m.act[k - 1];
    at::mm_out(m.grad.weight[k], d->t(), input);
    at::sum_out(m.grad.bias[k], *d, {0});
    if (k == 0) break;
    at::mm_out(m.relu_grad[k - 1], *d, m.online.weight[k]);
    at::threshold_backward_out(m.delta[k - 1], m.relu_grad[k - 1], m.act[k - 1], 0);  // ReLU's, from its output
    d = &m.delta[k - 1];
  }
  m.grad.flat.clamp_(-m.params.grad_clip, m.params.grad_clip);

  // Adam, as torch.optim.Adam computes it, on the flat buffer.
  ++m.steps;
  const double bc1 = 1 - std::pow(kBeta1, static_cast<double>(m.steps));
  const double bc2 = 1 - std::pow(kBeta2, static_cast<double>(m.steps));
  m.adam_m.mul_(kBeta1).add_(m.grad.flat, 1 - kBeta1);
  m.adam_v.mul_(kBeta2).addcmul_(m.grad.flat, m.grad.flat, 1 - kBeta2);
  at::sqrt_out(m.adam_denom, m.adam_v);
  m.adam_denom.div_(std::sqrt(bc2)).add_(kAdamEps);
  m.online.flat.addcdiv_(m.adam_m, m.adam_denom, -m.params.lr / bc1);

  m.target.flat.mul_(1 - m.params.tau).add_(m.online.flat, m.params.tau);
}

std::vector<float> DqnLearner::q_values(const std::vector<Fields>& obs) const {
  const Impl& m = *impl_;
  const auto n = static_cast<int64_t>(obs.size());
  at::Tensor x = zeros({n, m.widths.front()});
  for (int64_t i = 0; i < n; ++i) m.copy_to_tensor(obs[static_cast<size_t>(i)], x.data_ptr<float>() + i * x.size(1));
  std::vector<at::Tensor> out;
  for (size_t k = 1; k < m.widths.size(); ++k) out.push_back(zeros({n, m.widths[k]}));
  m.forward(m.online, x, out);
  return std::vector<float>(out.back().data_ptr<float>(), out.back().data_ptr<float>() + out.back().numel());
}

long DqnLearner::optimize_steps() const { return impl_->steps; }

QNetwork DqnLearner::network() const {
  const Impl& m = *impl_;
  std::vector<DenseLayer> layers;
  for (size_t k = 0; k < m.online.weight.size(); ++k) {
    DenseLayer l;
    l.inputs = static_cast<int>(m.widths[k]);
    l.outputs = static_cast<int>(m.widths[k + 1]);
    at::Tensor w = m.online.weight[k].contiguous();
    if (k == 0) w = w * m.params.input_scale;  // raw coordinates in, as the seed's network takes
    l.weight.assign(w.data_ptr<float>(), w.data_ptr<float>() + w.numel());
    l.bias.assign(m.online.bias[k].data_ptr<float>(), m.online.bias[k].data_ptr<float>() + m.online.bias[k].numel());
    layers.push_back(std::move(l));
  }
  return QNetwork(std::move(layers));
}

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
  file.tensors[prefix + "adam_m"] = to_file(m.adam_m);
  file.tensors[prefix + "adam_v"] = to_file(m.adam_v);
  file.tensors[prefix + "replay_obs"] = to_file(m.r_obs);
  file.tensors[prefix + "replay_next"] = to_file(m.r_next);
  file.tensors[prefix + "replay_action"] = to_file(m.r_action);
  file.tensors[prefix + "replay_reward"] = to_file(m.r_reward);
  file.tensors[prefix + "replay_done"] = to_file(m.r_done);
  file.metadata[prefix + "steps"] = std::to_string(m.steps);
  file.metadata[prefix + "replay_size"] = std::to_string(m.size);
  file.metadata[prefix + "replay_next"] = std::to_string(m.next);
  file.metadata[prefix + "rng"] = std::to_string(m.rng.state());
}

void DqnLearner::load(const TensorFile& file, const std::string& prefix) {
  Impl& m = *impl_;
  from_file(file, prefix + "online", m.online.flat);
  from_file(file, prefix + "target", m.target.flat);
  from_file(file, prefix + "adam_m", m.adam_m);
  from_file(file, prefix + "adam_v", m.adam_v);
  from_file(file, prefix + "replay_obs", m.r_obs);
  from_file(file, prefix + "replay_next", m.r_next);
  from_file(file, prefix + "replay_action", m.r_action);
  from_file(file, prefix + "replay_reward", m.r_reward);
  from_file(file, prefix + "replay_done", m.r_done);
  m.steps = std::stol(meta(file, prefix + "steps"));
  m.size = std::stol(meta(file, prefix + "replay_size"));
  m.next = std::stol(meta(file, prefix + "replay_next"));
  m.rng = Rng(std::stoull(meta(file, prefix + "rng")));
}

double epsilon_for(long episode, double start, double end, double decay) {
  return end + (start - end) * std::exp(-static_cast<double>(episode) / decay);
}

}  // namespace gs
