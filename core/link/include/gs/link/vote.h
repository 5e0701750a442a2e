#pragma once
// Bitwise majority over V received copies of one frame, 64 bits at a time with a
// bit-sliced counter. Ties (even V) go to 0, as in the seed: V = 10 is no better
// than V = 9.
#include "gs/link/bits.h"

namespace gs {

constexpr int kMaxCopies = 63;

// copies[0..count) must all have the same size; 1 <= count <= kMaxCopies.
void majority_vote(const BitFrame* copies, int count, BitFrame& out);

// The same over an erasure channel: erased[c] marks the bits copy c lost; a bit is
// 1 when more than half of the copies that kept it have it 1 (0 when none did).
void majority_vote(const BitFrame* copies, const BitFrame* erased, int count, BitFrame& out);

}  // namespace gs
