#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gs/agent/q_network.h"
#include "gs/base/rng.h"

namespace gs {
namespace {

// The README promises that a shipped model loads into torch.nn.Sequential. Python's
// PyTorch (Debian's python3-torch) loads it and must agree with our Eigen forward;
// the same for the model as write_tensor_file writes it again.
TEST(ShippedModel, LoadsIntoPyTorchAndGivesTheSameQValues) {
  const std::string model = std::string(GS_SOURCE_DIR) + "/models/finding_treat/scout1.safetensors";
  const QNetwork net = QNetwork::from_tensors(read_tensor_file(model), model);
  nlohmann::json cases = {{"hidden", nlohmann::json::array()}, {"cases", nlohmann::json::array()}};
  for (size_t k = 0; k + 1 < net.layers().size(); ++k) cases["hidden"].push_back(net.layers()[k].outputs);
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    float x[10], q[kActionCount];
    for (float& v : x) v = static_cast<float>(rng.uniform(5));
    net.evaluate(x, q);
    // Each float as the double it is: Python reads back the very inputs we evaluated.
    cases["cases"].push_back({{"obs", x}, {"q", q}});
  }
  const std::string path = ::testing::TempDir() + "/pytorch_cases.json";
  std::ofstream(path) << cases.dump();
  const std::string rewritten = ::testing::TempDir() + "/pytorch_rewritten.safetensors";
  write_tensor_file(rewritten, read_tensor_file(model));
  for (const std::string& file : {model, rewritten}) {
    const std::string command =
        "/usr/bin/python3 " + std::string(GS_SOURCE_DIR) + "/tests/python/load_in_pytorch.py " + file + " " + path;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
}

}  // namespace
}  // namespace gs
