#pragma once
// Frames between the core's BitFrame and the wire's LinkFrame: V copies packed
// back to back, MSB first. Unpacking validates every field against the layout the
// receiver expects, so a bad frame is refused with the field named, never trusted.
#include <string>
#include <vector>

#include "gs/link/bits.h"
#include "gs/transport/wire.h"

namespace gs {

void pack_copies(const BitFrame* copies, int count, wire::LinkFrame& out);

// Fills copies[0..frame.copies) and returns "" when the frame is well formed for a
// layout of `expected_bits` bits per copy; otherwise returns what is wrong
// ("bit_length 90, expected 96") and leaves copies unspecified.
std::string unpack_copies(const wire::LinkFrame& frame, int expected_bits, std::vector<BitFrame>& copies);

}  // namespace gs
