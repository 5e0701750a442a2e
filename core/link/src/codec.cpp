#include "gs/link/codec.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "gs/link/checksum.h"
#include "gs/link/crc.h"

namespace gs {

const char* check_name(Check c) {
  switch (c) {
    case Check::None: return "none";
    case Check::Crc8: return "crc8";
    case Check::SumComplement: return "checksum";
  }
  return "?";
}

bool parse_check(const std::string& name, Check& out) {
  for (Check c : {Check::None, Check::Crc8, Check::SumComplement})
    if (name == check_name(c)) {
      out = c;
      return true;
    }
  return false;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Passed: return "pass";
    case Verdict::Failed: return "FAIL";
    case Verdict::Unchecked: return "unchecked";
  }
  return "?";
}

int8_t wire_reward(int reward) { return static_cast<int8_t>(std::clamp(reward, -128, 127)); }

namespace {

uint8_t check_byte(Check check, const uint8_t* payload, size_t size) {
  return check == Check::Crc8 ? crc8(payload, size) : sum_complement8(payload, size);
}

}  // namespace

void encode_frame(const FrameLayout& layout, const Fields& fields, int reward, BitFrame& out) {
  if (static_cast<int>(fields.size()) != layout.fields)
    throw std::invalid_argument("encode_frame: " + std::to_string(fields.size()) + " fields given, layout has " +
                                std::to_string(layout.fields));
  std::array<uint8_t, kMaxFields + 1> payload{};
  std::copy(fields.begin(), fields.end(), payload.begin());
  payload[fields.size()] = static_cast<uint8_t>(wire_reward(reward));
  const auto n = static_cast<size_t>(layout.payload_bytes());
  out.clear();
  for (size_t i = 0; i < n; ++i) out.append(payload[i], 8);
  if (layout.check != Check::None) out.append(check_byte(layout.check, payload.data(), n), 8);
}

void decode_frame(const FrameLayout& layout, const BitFrame& frame, Message& out) {
  if (frame.size() != layout.frame_bits())
    throw std::invalid_argument("frame has " + std::to_string(frame.size()) + " bits; this layout needs " +
                                std::to_string(layout.frame_bits()) + " (" + std::to_string(layout.fields) +
                                " coordinates, reward, " + check_name(layout.check) + ")");
  std::array<uint8_t, kMaxFields + 1> payload{};
  const auto n = static_cast<size_t>(layout.payload_bytes());
  for (size_t i = 0; i < n; ++i) payload[i] = static_cast<uint8_t>(frame.read(static_cast<int>(8 * i), 8));
  out.fields.assign(payload.begin(), payload.begin() + layout.fields);
  out.reward = static_cast<int8_t>(payload[n - 1]);
  if (layout.check == Check::None) {
    out.verdict = Verdict::Unchecked;
    return;
  }
  const auto received = static_cast<uint8_t>(frame.read(layout.payload_bits(), 8));
  const bool ok = layout.check == Check::Crc8 ? crc8(payload.data(), n) == received
                                              : sum_complement8_ok(payload.data(), n, received);
  out.verdict = ok ? Verdict::Passed : Verdict::Failed;
}

}  // namespace gs
