#pragma once
// The sum-complement checksum of §6.1.2: the one's-complement sum of 8-bit blocks
// (end-around carry), complemented. Position-blind by design: the report's example
// shows an error pattern it cannot see, which is why the CRC model wins.
#include <cstddef>
#include <cstdint>

namespace gs {

uint8_t sum_complement8(const uint8_t* data, size_t size);

// True when data followed by its checksum sums to all ones (the receiver's test).
bool sum_complement8_ok(const uint8_t* data, size_t size, uint8_t checksum);

}  // namespace gs
