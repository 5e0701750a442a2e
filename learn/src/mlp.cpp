#include "mlp.h"

#include <cmath>

namespace gs::mlp {

namespace {

// Adam's constants, as torch.optim.Adam's defaults.
constexpr double kBeta1 = 0.9;
constexpr double kBeta2 = 0.999;
constexpr double kAdamEps = 1e-8;

}  // namespace

at::Tensor zeros(at::IntArrayRef shape, at::ScalarType type) {
  return at::zeros(shape, at::TensorOptions().dtype(type));
}

std::vector<int64_t> layer_widths(int inputs, const std::vector<int>& hidden, int outputs) {
  std::vector<int64_t> widths{inputs};
  for (int h : hidden) widths.push_back(h);
  widths.push_back(outputs);
  return widths;
}

int64_t parameter_count(const std::vector<int64_t>& widths) {
  int64_t n = 0;
  for (size_t k = 0; k + 1 < widths.size(); ++k) n += widths[k + 1] * (widths[k] + 1);
  return n;
}

FlatNet::FlatNet(const std::vector<int64_t>& widths) : flat(zeros({parameter_count(widths)})) {
  int64_t offset = 0;
  for (size_t k = 0; k + 1 < widths.size(); ++k) {
    const int64_t in = widths[k], out = widths[k + 1];
    weight.push_back(flat.narrow(0, offset, out * in).view({out, in}));
    offset += out * in;
    bias.push_back(flat.narrow(0, offset, out));
    offset += out;
  }
}

void init_like_torch_linear(FlatNet& net, const std::vector<int64_t>& widths, Rng& rng) {
  for (size_t k = 0; k < net.weight.size(); ++k) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(widths[k]));
    for (at::Tensor* t : {&net.weight[k], &net.bias[k]}) {
      float* d = t->data_ptr<float>();
      for (int64_t i = 0; i < t->numel(); ++i) d[i] = static_cast<float>((2 * rng.uniform01() - 1) * bound);
    }
  }
}

std::vector<at::Tensor> layer_outputs(const std::vector<int64_t>& widths, int64_t rows) {
  std::vector<at::Tensor> out;
  for (size_t k = 1; k < widths.size(); ++k) out.push_back(zeros({rows, widths[k]}));
  return out;
}

void forward(const FlatNet& net, const at::Tensor& x, std::vector<at::Tensor>& out) {
  const at::Tensor* in = &x;
  for (size_t k = 0; k < net.weight.size(); ++k) {
    at::addmm_out(out[k], net.bias[k], *in, net.weight[k].t());
    if (k + 1 < net.weight.size()) out[k].relu_();
    in = &out[k];
  }
}

BackwardScratch::BackwardScratch(const std::vector<int64_t>& widths, int64_t rows)
    : delta(layer_outputs(widths, rows)), relu_grad(layer_outputs(widths, rows)) {}

void backward(const FlatNet& net, const at::Tensor& x, const std::vector<at::Tensor>& out, const at::Tensor& d_out,
              FlatNet& grad, BackwardScratch& scratch) {
  const at::Tensor* d = &d_out;
  for (size_t k = net.weight.size(); k-- > 0;) {
    const at::Tensor& input = k == 0 ? x : out[k - 1];
    at::mm_out(grad.weight[k], d->t(), input);
    at::sum_out(grad.bias[k], *d, {0});
    if (k == 0) break;
    at::mm_out(scratch.relu_grad[k - 1], *d, net.weight[k]);
    at::threshold_backward_out(scratch.delta[k - 1], scratch.relu_grad[k - 1], out[k - 1], 0);  // ReLU's, from its output
    d = &scratch.delta[k - 1];
  }
}

Adam::Adam(int64_t parameters) : m(zeros({parameters})), v(zeros({parameters})), denom(zeros({parameters})) {}

void Adam::step(at::Tensor& parameters, const at::Tensor& grad, double lr) {
  ++steps;
  const double bc1 = 1 - std::pow(kBeta1, static_cast<double>(steps));
  const double bc2 = 1 - std::pow(kBeta2, static_cast<double>(steps));
  m.mul_(kBeta1).add_(grad, 1 - kBeta1);
  v.mul_(kBeta2).addcmul_(grad, grad, 1 - kBeta2);
  at::sqrt_out(denom, v);
  denom.div_(std::sqrt(bc2)).add_(kAdamEps);
  parameters.addcdiv_(m, denom, -lr / bc1);
}

int argmax_output(const FlatNet& net, const std::vector<int64_t>& widths, const float* x) {
  LayerView views[QNetwork::kMaxLayers];
  for (size_t k = 0; k < net.weight.size(); ++k)
    views[k] = {static_cast<int>(widths[k]), static_cast<int>(widths[k + 1]), net.weight[k].data_ptr<float>(),
                net.bias[k].data_ptr<float>()};
  float y[QNetwork::kMaxWidth];
  mlp_forward(views, static_cast<int>(net.weight.size()), x, y);
  return argmax(y, static_cast<int>(widths.back()));
}

QNetwork deployed(const FlatNet& net, const std::vector<int64_t>& widths, double input_scale) {
  std::vector<DenseLayer> layers;
  for (size_t k = 0; k < net.weight.size(); ++k) {
    DenseLayer l;
    l.inputs = static_cast<int>(widths[k]);
    l.outputs = static_cast<int>(widths[k + 1]);
    at::Tensor w = net.weight[k].contiguous();
    if (k == 0) w = w * input_scale;  // raw coordinates in
    l.weight.assign(w.data_ptr<float>(), w.data_ptr<float>() + w.numel());
    l.bias.assign(net.bias[k].data_ptr<float>(), net.bias[k].data_ptr<float>() + net.bias[k].numel());
    layers.push_back(std::move(l));
  }
  return QNetwork(std::move(layers));
}

}  // namespace gs::mlp
