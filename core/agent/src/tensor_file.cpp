#include "gs/agent/tensor_file.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "gs/base/atomic_file.h"

namespace gs {

namespace {

// The subset of JSON a safetensors header uses: objects, arrays, strings and
// integers. Enough to read files written by Python's safetensors too.
class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& path) : s_(text), path_(path) {}

  void parse(TensorFile& out, std::vector<std::pair<std::string, std::pair<uint64_t, uint64_t>>>& offsets) {
    expect('{');
    if (peek() == '}') return void(++i_);
    for (;;) {
      const std::string name = string();
      expect(':');
      if (name == "__metadata__") {
        expect('{');
        if (peek() != '}')
          for (;;) {
            const std::string key = string();
            expect(':');
            out.metadata[key] = string();
            if (peek() != ',') break;
            ++i_;
          }
        expect('}');
      } else {
        tensor(name, out, offsets);
      }
      if (peek() != ',') break;
      ++i_;
    }
    expect('}');
  }

 private:
  void tensor(const std::string& name, TensorFile& out,
              std::vector<std::pair<std::string, std::pair<uint64_t, uint64_t>>>& offsets) {
    Tensor t;
    std::string dtype;
    std::vector<uint64_t> range;
    expect('{');
    for (;;) {
      const std::string key = string();
      expect(':');
      if (key == "dtype") {
        dtype = string();
      } else if (key == "shape") {
        for (uint64_t d : integers()) t.shape.push_back(static_cast<int64_t>(d));
      } else if (key == "data_offsets") {
        range = integers();
      } else {
        fail("tensor '" + name + "' has unknown key '" + key + "'");
      }
      if (peek() != ',') break;
      ++i_;
    }
    expect('}');
    if (dtype != "F32") fail("tensor '" + name + "' has dtype " + dtype + "; only F32 is supported");
    if (range.size() != 2 || range[1] < range[0]) fail("tensor '" + name + "' has bad data_offsets");
    out.tensors[name] = std::move(t);
    offsets.push_back({name, {range[0], range[1]}});
  }

  std::vector<uint64_t> integers() {
    std::vector<uint64_t> v;
    expect('[');
    if (peek() == ']') return ++i_, v;
    for (;;) {
      skip();
      if (i_ >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[i_]))) fail("expected an integer");
      uint64_t x = 0;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
        x = x * 10 + static_cast<uint64_t>(s_[i_++] - '0');
      v.push_back(x);
      if (peek() != ',') break;
      ++i_;
    }
    expect(']');
    return v;
  }

  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        if (++i_ >= s_.size()) break;
        const char e = s_[i_];
        out += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      } else {
        out += s_[i_];
      }
      ++i_;
    }
    expect('"');
    return out;
  }

  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  char peek() {
    skip();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(path_ + ": safetensors header, byte " + std::to_string(i_ + 8) + ": " + what);
  }

  const std::string& s_;
  const std::string& path_;
  size_t i_ = 0;
};

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

void write_tensor_file(const std::string& path, const TensorFile& file) {
  std::ostringstream header;
  header << '{';
  bool first_entry = true;
  if (!file.metadata.empty()) {
    header << "\"__metadata__\":{";
    first_entry = false;
    bool first = true;
    for (const auto& [k, v] : file.metadata) {
      header << (first ? "" : ",") << '"' << escaped(k) << "\":\"" << escaped(v) << '"';
      first = false;
    }
    header << '}';
  }
  uint64_t offset = 0;
  for (const auto& [name, t] : file.tensors) {
    int64_t count = 1;
    for (int64_t d : t.shape) count *= d;
    if (count != static_cast<int64_t>(t.data.size()))
      throw std::runtime_error(path + ": tensor '" + name + "' has " + std::to_string(t.data.size()) +
                               " values for its shape");
    header << (first_entry ? "" : ",") << '"' << escaped(name)
           << "\":{\"dtype\":\"F32\",\"shape\":[";
    for (size_t i = 0; i < t.shape.size(); ++i) header << (i ? "," : "") << t.shape[i];
    const uint64_t bytes = 4 * t.data.size();
    header << "],\"data_offsets\":[" << offset << ',' << offset + bytes << "]}";
    offset += bytes;
    first_entry = false;
  }
  header << '}';
  std::string h = header.str();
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
  std::vector<std::pair<std::string, std::pair<uint64_t, uint64_t>>> offsets;
  HeaderParser(header, path).parse(file, offsets);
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
