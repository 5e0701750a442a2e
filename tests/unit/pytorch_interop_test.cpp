#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gs/agent/q_network.h"
#include "gs/base/rng.h"

namespace gs {
namespace {

// The README promises that a shipped model loads into torch.nn.Sequential. Python's
// PyTorch (Debian's python3-torch) loads it and must agree with our Eigen forward.
TEST(ShippedModel, LoadsIntoPyTorchAndGivesTheSameQValues) {
  const std::string model = std::string(GS_SOURCE_DIR) + "/models/finding_treat/scout1.safetensors";
  const QNetwork net = QNetwork::from_tensors(read_tensor_file(model), model);
  std::ostringstream cases;
  cases << "{\"hidden\": [";
  for (size_t k = 0; k + 1 < net.layers().size(); ++k) cases << (k ? ", " : "") << net.layers()[k].outputs;
  cases << "], \"cases\": [";
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    float x[10], q[kActionCount];
    cases << (i ? ", " : "") << "{\"obs\": [";
    for (int k = 0; k < 10; ++k) {
      x[k] = static_cast<float>(rng.uniform(5));
      cases << (k ? ", " : "") << x[k];
    }
    net.evaluate(x, q);
    cases << "], \"q\": [";
    for (int a = 0; a < kActionCount; ++a) cases << (a ? ", " : "") << q[a];
    cases << "]}";
  }
  cases << "]}";
  const std::string path = ::testing::TempDir() + "/pytorch_cases.json";
  std::ofstream(path) << cases.str();
  const std::string command =
      "/usr/bin/python3 " + std::string(GS_SOURCE_DIR) + "/tests/python/load_in_pytorch.py " + model + " " + path;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

}  // namespace
}  // namespace gs
