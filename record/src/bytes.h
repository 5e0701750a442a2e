#pragma once
// Little-endian field encoders for MCAP records (the spec's primitive types).
#include <cstdint>
#include <map>
#include <string>

namespace gs::record::bytes {

template <class T>
void put(std::string& out, T value) {
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((static_cast<uint64_t>(value) >> (8 * i)) & 0xFF));
}
// String and Bytes with a u32 length prefix.
inline void put_string(std::string& out, const std::string& s) {
  put<uint32_t>(out, static_cast<uint32_t>(s.size()));
  out += s;
}
// A whole record: opcode, u64 length, then the body.
inline void put_record(std::string& out, uint8_t op, const std::string& body) {
  out.push_back(static_cast<char>(op));
  put<uint64_t>(out, body.size());
  out += body;
}
// Map<K, V> with a u32 byte-length prefix; `entry` appends one pair.
template <class K, class V, class F>
void put_map(std::string& out, const std::map<K, V>& m, F entry) {
  std::string body;
  for (const auto& [k, v] : m) entry(body, k, v);
  put_string(out, body);
}

}  // namespace gs::record::bytes
