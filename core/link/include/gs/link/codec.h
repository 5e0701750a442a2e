#pragma once
// The guide's message as bits: one byte per observation coordinate, the team
// reward as a signed byte, then an 8-bit check. docs/PROTOCOL.md draws the layout.
#include <cstdint>
#include <string>

#include "gs/base/spec.h"
#include "gs/link/bits.h"

namespace gs {

enum class Check : uint8_t { None, Crc8, SumComplement };
const char* check_name(Check c);                       // "none", "crc8", "checksum"
bool parse_check(const std::string& name, Check& out);

struct FrameLayout {
  int fields = 0;            // coordinates carried (WorldSpec::field_count())
  Check check = Check::Crc8;

  int payload_bytes() const { return fields + 1; }  // coordinates + reward
  int payload_bits() const { return 8 * payload_bytes(); }
  int check_bits() const { return check == Check::None ? 0 : 8; }
  int frame_bits() const { return payload_bits() + check_bits(); }
};

// The reward on the wire: clamped to a signed byte (rewards of the report's two
// instances lie in [-61, 119]; larger worlds saturate).
int8_t wire_reward(int reward);

void encode_frame(const FrameLayout& layout, const Fields& fields, int reward, BitFrame& out);

enum class Verdict : uint8_t { Passed, Failed, Unchecked };
const char* verdict_name(Verdict v);  // "pass", "FAIL", "unchecked"

struct Message {
  Fields fields;
  int reward = 0;
  Verdict verdict = Verdict::Unchecked;
};

// Reads a frame of exactly layout.frame_bits() bits (throws std::invalid_argument
// otherwise). Reuses out's storage.
void decode_frame(const FrameLayout& layout, const BitFrame& frame, Message& out);

}  // namespace gs
