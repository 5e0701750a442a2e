#include "gs/agent/tensor_file.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "gs/base/atomic_file.h"

namespace gs {

namespace {

using Offsets = std::vector<std::pair<std::string, std::pair<uint64_t, uint64_t>>>;

// nlohmann's message without its "[json.exception.parse_error.101] " prefix, nor a
// parse error's "parse error at line 1, column 9: " (the byte is given in the file's terms).
std::string reason(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const size_t column = what.find("column ");
  const size_t at = column == std::string::npos ? what.find("] ") : what.find(": ", column);
  return at == std::string::npos ? what : what.substr(at + 2);
}

// The header's members, checked: what is wrong throws "PATH: safetensors header: WHAT".
class Header {
 public:
  Header(const std::string& text, const std::string& path) : path_(path) {
    try {
      j_ = nlohmann::json::parse(text);  // the padding is trailing whitespace
    } catch (const nlohmann::json::parse_error& e) {
      // e.byte: the 1-based index of the last character read, 8 bytes into the file.
      throw std::runtime_error(path + ": safetensors header is not JSON (byte " + std::to_string(8 + e.byte - 1) +
                               " of the file: " + reason(e) + ")");
    }
    if (!j_.is_object()) fail(std::string("a JSON ") + j_.type_name() + ", not an object");
  }

  void read(TensorFile& out, Offsets& offsets) const {
    for (const auto& [name, value] : j_.items()) {
      if (name == "__metadata__")
        metadata(value, out);
      else
        tensor(name, value, out, offsets);
    }
  }

 private:
  void metadata(const nlohmann::json& m, TensorFile& out) const {
    if (!m.is_object()) fail(std::string("__metadata__ is a JSON ") + m.type_name() + ", not an object of strings");
    for (const auto& [key, value] : m.items()) {
      if (!value.is_string())
        fail("__metadata__ '" + key + "' is a JSON " + value.type_name() + ", not a string");
      out.metadata[key] = value.get<std::string>();
    }
  }

  void tensor(const std::string& name, const nlohmann::json& entry, TensorFile& out, Offsets& offsets) const {
    if (!entry.is_object()) fail("tensor '" + name + "' is a JSON " + entry.type_name() + ", not an object");
    for (const auto& [key, value] : entry.items())
      if (key != "dtype" && key != "shape" && key != "data_offsets")
        fail("tensor '" + name + "' has unknown key '" + key + "'");
    const auto member = [&](const char* key) -> const nlohmann::json& {
      const auto it = entry.find(key);
      if (it == entry.end()) fail("tensor '" + name + "' has no " + key);
      return *it;
    };
    const nlohmann::json& dtype = member("dtype");
    if (!dtype.is_string()) fail("tensor '" + name + "' has a dtype that is not a string: " + dtype.dump());
    if (dtype.get_ref<const std::string&>() != "F32")
      fail("tensor '" + name + "' has dtype " + dtype.get<std::string>() + "; only F32 is supported");
    Tensor t;
    for (uint64_t d : integers(member("shape"), name, "shape")) t.shape.push_back(static_cast<int64_t>(d));
    const std::vector<uint64_t> range = integers(member("data_offsets"), name, "data_offsets");
    if (range.size() != 2 || range[1] < range[0]) fail("tensor '" + name + "' has bad data_offsets");
    out.tensors[name] = std::move(t);
    offsets.push_back({name, {range[0], range[1]}});
  }

  // An array of non-negative integers (each below 2^63: a shape is int64_t).
  std::vector<uint64_t> integers(const nlohmann::json& v, const std::string& name, const char* key) const {
    const auto bad = [&] {
      fail("tensor '" + name + "' has " + key + " " + v.dump() + ", not a list of non-negative integers");
    };
    if (!v.is_array()) bad();
    std::vector<uint64_t> out;
    for (const auto& e : v) {
      if (!e.is_number_unsigned() || e.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)) bad();
      out.push_back(e.get<uint64_t>());
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": safetensors header: " + what);
  }

  const std::string& path_;
  nlohmann::json j_;
};

}  // namespace

void write_tensor_file(const std::string& path, const TensorFile& file) {
  // Keys in the order they are set: __metadata__ first, then the tensors by name,
  // each {"dtype", "shape", "data_offsets"}; dump() writes no spaces.
  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!file.metadata.empty()) {
    nlohmann::ordered_json& metadata = header["__metadata__"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : file.metadata) metadata[k] = v;
  }
  uint64_t offset = 0;
  for (const auto& [name, t] : file.tensors) {
    if (name == "__metadata__") throw std::runtime_error(path + ": a tensor may not be named __metadata__");
    int64_t count = 1;
    for (int64_t d : t.shape) {
      if (d < 0) throw std::runtime_error(path + ": tensor '" + name + "' has a negative dimension");
      count *= d;
    }
    if (count != static_cast<int64_t>(t.data.size()))
      throw std::runtime_error(path + ": tensor '" + name + "' has " + std::to_string(t.data.size()) +
                               " values for its shape");
    const uint64_t bytes = 4 * t.data.size();
    nlohmann::ordered_json entry = nlohmann::ordered_json::object();
    entry["dtype"] = "F32";
    entry["shape"] = t.shape;
    entry["data_offsets"] = {offset, offset + bytes};
    header[name] = std::move(entry);
    offset += bytes;
  }
  std::string h;
  try {
    h = header.dump();
  } catch (const nlohmann::json::type_error& e) {  // a name or a metadata string that is not UTF-8
    throw std::runtime_error(path + ": safetensors header: a tensor name or metadata string is not UTF-8 (" +
                             reason(e) + ")");
  }
  while (h.size() % 8 != 0) h += ' ';  // the data starts 8-byte aligned
  std::string bytes(8, '\0');
  for (int i = 0; i < 8; ++i) bytes[static_cast<size_t>(i)] = static_cast<char>(h.size() >> (8 * i));
  bytes += h;
  for (const auto& [name, t] : file.tensors)  // little-endian host (x86_64, arm64)
    bytes.append(reinterpret_cast<const char*>(t.data.data()), 4 * t.data.size());
  write_file_atomic(path, bytes);
}

TensorFile read_tensor_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8) throw std::runtime_error(path + ": too short for a safetensors file");
  uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[static_cast<size_t>(i)]);
  if (n > bytes.size() - 8) throw std::runtime_error(path + ": header length " + std::to_string(n) + " exceeds the file");
  const std::string header = bytes.substr(8, n);
  TensorFile file;
  Offsets offsets;
  Header(header, path).read(file, offsets);
  const uint64_t data_start = 8 + n;
  for (const auto& [name, range] : offsets) {
    Tensor& t = file.tensors[name];
    int64_t count = 1;
    for (int64_t d : t.shape) count *= d;
    if (range.second - range.first != 4 * static_cast<uint64_t>(count))
      throw std::runtime_error(path + ": tensor '" + name + "' data size does not match its shape");
    if (data_start + range.second > bytes.size())
      throw std::runtime_error(path + ": tensor '" + name + "' data runs past the end of the file");
    t.data.resize(static_cast<size_t>(count));
    std::memcpy(t.data.data(), bytes.data() + data_start + range.first, 4 * static_cast<size_t>(count));
  }
  return file;
}

}  // namespace gs
