#pragma once
// The multilayer perceptron both learners train (DQN, imitation): Linear layers
// with ReLU between them in one flat parameter buffer, so that Adam and any
// clipping are single vectorised operations; an explicit forward and backward pass
// (no autograd) and Adam as torch.optim.Adam computes it. Internal to learn/: it
// includes ATen, which no public header may.
#include <ATen/ATen.h>

#include <cstdint>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/base/rng.h"

namespace gs::mlp {

at::Tensor zeros(at::IntArrayRef shape, at::ScalarType type = at::kFloat);

// inputs, hidden..., outputs
std::vector<int64_t> layer_widths(int inputs, const std::vector<int>& hidden, int outputs);
int64_t parameter_count(const std::vector<int64_t>& widths);

// Views of one network's Linear layers inside a flat parameter buffer.
struct FlatNet {
  at::Tensor flat;
  std::vector<at::Tensor> weight, bias;

  explicit FlatNet(const std::vector<int64_t>& widths);
};

// torch.nn.Linear's default initialisation, U(±1/√fan_in) for weights and biases
// alike, layer by layer (weight, then bias), drawn from our generator.
void init_like_torch_linear(FlatNet& net, const std::vector<int64_t>& widths, Rng& rng);

// One [rows, width] tensor per layer's output.
std::vector<at::Tensor> layer_outputs(const std::vector<int64_t>& widths, int64_t rows);

// out[k] = layer k's output (after its ReLU, but for the last layer's).
void forward(const FlatNet& net, const at::Tensor& x, std::vector<at::Tensor>& out);

// Scratch for backward(), sized for a batch.
struct BackwardScratch {
  std::vector<at::Tensor> delta, relu_grad;
  BackwardScratch(const std::vector<int64_t>& widths, int64_t rows);
};

// grad = d loss / d parameters, from d_out = d loss / d last layer's output, for the
// batch x whose forward() gave `out`.
void backward(const FlatNet& net, const at::Tensor& x, const std::vector<at::Tensor>& out, const at::Tensor& d_out,
              FlatNet& grad, BackwardScratch& scratch);

// Adam (β = 0.9, 0.999, ε = 1e-8), as torch.optim.Adam computes it.
struct Adam {
  at::Tensor m, v, denom;
  long steps = 0;

  explicit Adam(int64_t parameters);
  void step(at::Tensor& parameters, const at::Tensor& grad, double lr);
};

// The index of the largest output for one input row, without ATen's per-op
// overhead: the same kernel the deployed network runs, on the weights in place.
int argmax_output(const FlatNet& net, const std::vector<int64_t>& widths, const float* x);

// The network as deployed: input_scale folded into the first layer, so that it
// takes raw coordinates, like the seed's.
QNetwork deployed(const FlatNet& net, const std::vector<int64_t>& widths, double input_scale);

}  // namespace gs::mlp
