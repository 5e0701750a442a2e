#pragma once
// Frames between the core's BitFrame and the wire's LinkFrame: V copies packed
// back to back, MSB first. Unpacking validates every field against the layout the
// receiver expects, so a bad frame is refused with the field named, never trusted.
#include <string>
#include <vector>

#include "gs/link/bits.h"
#include "gs/transport/wire.h"

namespace gs {

// With `erased` (masks as the copies), the frame says which bits were erased.
void pack_copies(const BitFrame* copies, int count, wire::LinkFrame& out, const BitFrame* erased = nullptr);

// Fills copies[0..frame.copies) (and, when the frame has erasure masks, erased the
// same way; cleared otherwise) and returns "" when the frame is well formed for a
// layout of `expected_bits` bits per copy; otherwise returns what is wrong
// ("bit_length 90, expected 96") and leaves copies unspecified.
std::string unpack_copies(const wire::LinkFrame& frame, int expected_bits, std::vector<BitFrame>& copies,
                          std::vector<BitFrame>* erased = nullptr);

}  // namespace gs
