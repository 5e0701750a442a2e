#pragma once
// Named float32 tensors in a safetensors file (an 8-byte little-endian header
// length, a JSON header, raw little-endian data): the model format, readable from
// Python with `safetensors.torch.load_file` or a few lines of numpy.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gs {

struct Tensor {
  std::vector<int64_t> shape;
  std::vector<float> data;  // row-major
};

struct TensorFile {
  std::map<std::string, Tensor> tensors;
  std::map<std::string, std::string> metadata;  // safetensors' "__metadata__"
};

// Both throw std::runtime_error naming the file and what is wrong with it. The
// write is atomic (a temporary file renamed into place).
void write_tensor_file(const std::string& path, const TensorFile& file);
TensorFile read_tensor_file(const std::string& path);

}  // namespace gs
