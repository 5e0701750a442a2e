#pragma once
// The wire types as plain C++ structs: what the processes read and write. Each
// mirrors one struct of idl/guidescout.idl field for field; the vendor backends
// convert to and from their generated types, so no vendor type leaks past the seam.
#include <cstdint>
#include <string>
#include <vector>

namespace gs::wire {

struct LinkFrame {
  uint32_t episode = 0;
  uint32_t step = 0;
  uint16_t sender = 0;
  uint16_t receiver = 0;
  uint8_t copies = 0;
  uint16_t bit_length = 0;
  std::vector<uint8_t> bits;  // copies * bit_length bits, MSB first, at most 8192 bytes
  std::vector<uint8_t> erased;  // empty, or as `bits`: 1 marks a bit the channel erased
};

struct WorldState {
  uint32_t episode = 0;
  uint32_t step = 0;
  int32_t reward = 0;
  uint8_t items_in_play = 0;
  std::vector<uint8_t> fields;  // at most 64
};

struct ScoutAction {
  uint32_t episode = 0;
  uint32_t step = 0;
  uint16_t scout = 0;
  uint8_t action = 0;
};

struct CopyAdjust {
  uint32_t episode = 0;
  uint32_t step = 0;
  uint16_t scout = 0;
  bool check_passed = false;
  uint8_t copies = 0;
  bool locked = true;
};

enum class ControlKind : uint8_t { Ready = 0, Start = 1, End = 2, Shutdown = 3 };

struct EpisodeControl {
  uint8_t kind = 0;  // ControlKind
  uint16_t sender = 0;
  uint32_t episode = 0;
  uint64_t seed = 0;
  uint32_t steps = 0;
  bool capped = false;
  int64_t team_return = 0;
  uint32_t missed_actions = 0;
};

struct ChannelControl {
  uint32_t sequence = 0;
  std::string model;  // at most 16 characters
  double p = 0;
  double burst = 32;
  double depth = 0.1;
  uint32_t period = 64;
  uint64_t seed = 0;
};

struct ChannelStats {
  uint16_t scout = 0;
  uint64_t frames = 0;
  uint64_t bits = 0;
  uint64_t flipped = 0;
  std::string model;  // at most 32 characters
};

struct ScoutStats {
  uint16_t scout = 0;
  uint64_t frames = 0;
  uint64_t check_failures = 0;
  uint8_t copies = 0;
};

// Bounds the IDL puts on sequences and strings; the seam rejects a sample past them.
constexpr size_t kMaxFrameBytes = 8192;
constexpr size_t kMaxFields = 64;
constexpr size_t kMaxModelName = 16;
constexpr size_t kMaxModelDescription = 64;

}  // namespace gs::wire
