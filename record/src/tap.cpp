#include "gs/record/tap.h"

#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <type_traits>

namespace gs::record {

namespace {

constexpr char kTapMagic[8] = {'G', 'S', 'T', 'A', 'P', '1', '\n', '\0'};
constexpr uint8_t kTopic = 1, kSample = 2;
constexpr size_t kFlushAt = 64 * 1024;

template <class T> void put(std::string& out, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));  // little-endian hosts (x86_64, arm64), as the MCAP writer
  out.append(bytes, sizeof(T));
}

struct Encode {
  std::string& out;
  template <class T> void operator()(const T& v) const {
    if constexpr (std::is_same_v<T, std::vector<uint8_t>> || std::is_same_v<T, std::string>) {
      put(out, static_cast<uint32_t>(v.size()));
      out.append(reinterpret_cast<const char*>(v.data()), v.size());
    } else {
      put(out, v);
    }
  }
};

// Reads fields from [at, end); false when they run past it.
struct Decode {
  const char*& at;
  const char* end;
  bool ok = true;
  template <class T> void operator()(T& v) {
    if constexpr (std::is_same_v<T, std::vector<uint8_t>> || std::is_same_v<T, std::string>) {
      uint32_t n = 0;
      if (!take(&n, sizeof n) || static_cast<size_t>(end - at) < n) return void(ok = false);
      v.assign(at, at + n);
      at += n;
    } else {
      ok = ok && take(&v, sizeof(T));
    }
  }
  bool take(void* dst, size_t n) {
    if (!ok || static_cast<size_t>(end - at) < n) return false;
    std::memcpy(dst, at, n);
    at += n;
    return true;
  }
};

uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

}  // namespace

TapWriter::TapWriter(const std::string& path) : path_(path) {
  for (int n = 1; exists(path_); ++n) path_ = path + "." + std::to_string(n);
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) throw std::runtime_error(path_ + ": cannot create (" + std::strerror(errno) + ")");
  buffer_.assign(kTapMagic, sizeof kTapMagic);
}

TapWriter::~TapWriter() {
  flush();
  std::fclose(file_);
}

void TapWriter::add(const std::string& topic, transport::WireType type, const void* sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(topic);
  if (it == topics_.end()) {
    it = topics_.emplace(topic, static_cast<uint16_t>(topics_.size())).first;
    buffer_ += static_cast<char>(kTopic);
    put(buffer_, it->second);
    put(buffer_, static_cast<uint16_t>(topic.size()));
    buffer_ += topic;
  }
  last_ = std::max(last_, now_ns());
  buffer_ += static_cast<char>(kSample);
  put(buffer_, last_);
  put(buffer_, it->second);
  put(buffer_, static_cast<uint8_t>(type));
  const size_t length_at = buffer_.size();
  put(buffer_, uint32_t{0});
  transport::with_wire_type(type, [&](auto* tag) {
    using T = std::remove_pointer_t<decltype(tag)>;
    const T& s = *static_cast<const T*>(sample);
    wire::for_each_field<T>([&](const auto& f) { Encode{buffer_}(s.*f.member); });
  });
  const auto length = static_cast<uint32_t>(buffer_.size() - length_at - 4);
  std::memcpy(&buffer_[length_at], &length, 4);
  if (buffer_.size() >= kFlushAt) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    buffer_.clear();
  }
}

void TapWriter::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!buffer_.empty()) std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  buffer_.clear();
  std::fflush(file_);
}

TapReader::TapReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw std::runtime_error(path + ": cannot open");
  char magic[sizeof kTapMagic];
  if (!in_.read(magic, sizeof magic) || std::memcmp(magic, kTapMagic, sizeof magic) != 0)
    throw std::runtime_error(path + ": not a tap (no GSTAP1 magic)");
  at_ = sizeof kTapMagic;
}

// Reads n bytes of the record in progress into buffer_; false when the file ends first.
bool TapReader::read(size_t n) {
  buffer_.resize(n);
  if (n > 0 && !in_.read(buffer_.data(), static_cast<std::streamsize>(n))) return false;
  at_ += n;
  return true;
}

bool TapReader::next(TapRecord& out) {
  char kind_byte = 0;
  while (in_.get(kind_byte)) {
    const uint64_t start = at_++;
    const auto kind = static_cast<uint8_t>(kind_byte);
    auto where = [&] { return path_ + ": offset " + std::to_string(start) + ": "; };
    if (kind == kTopic) {
      uint16_t id = 0, length = 0;
      if (!read(4)) return truncated_ = true, false;
      std::memcpy(&id, buffer_.data(), 2);
      std::memcpy(&length, buffer_.data() + 2, 2);
      if (!read(length)) return truncated_ = true, false;
      topics_[id] = buffer_;
      continue;
    }
    if (kind != kSample) throw std::runtime_error(where() + "unknown record kind " + std::to_string(kind));
    uint16_t topic = 0;
    uint8_t type = 0;
    uint32_t length = 0;
    if (!read(15)) return truncated_ = true, false;
    std::memcpy(&out.time_ns, buffer_.data(), 8);
    std::memcpy(&topic, buffer_.data() + 8, 2);
    std::memcpy(&type, buffer_.data() + 10, 1);
    std::memcpy(&length, buffer_.data() + 11, 4);
    const auto name = topics_.find(topic);
    if (name == topics_.end()) throw std::runtime_error(where() + "a sample on topic id " + std::to_string(topic) + ", never named");
    if (type >= std::variant_size_v<wire::Sample>) throw std::runtime_error(where() + "wire type " + std::to_string(type) + " unknown");
    if (!read(length)) return truncated_ = true, false;
    out.topic = name->second;
    const char* body = buffer_.data();
    const char* body_end = body + length;
    bool ok = true;
    transport::with_wire_type(static_cast<transport::WireType>(type), [&](auto* tag) {
      using T = std::remove_pointer_t<decltype(tag)>;
      T s{};
      Decode fields{body, body_end};
      wire::for_each_field<T>([&](const auto& f) { fields(s.*f.member); });
      ok = fields.ok && body == body_end;
      out.sample = std::move(s);
    });
    if (!ok) throw std::runtime_error(where() + "a sample's fields do not fill its " + std::to_string(length) + " bytes");
    return true;
  }
  return false;
}

}  // namespace gs::record
