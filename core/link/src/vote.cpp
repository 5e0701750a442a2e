#include "gs/link/vote.h"

#include <stdexcept>
#include <string>

namespace gs {

namespace {

constexpr int kPlanes = 6;  // counts up to 63 copies

}  // namespace

void majority_vote(const BitFrame* copies, int count, BitFrame& out) {
  if (count < 1 || count > kMaxCopies)
    throw std::invalid_argument("majority_vote: copy count " + std::to_string(count) + " outside [1, " +
                                std::to_string(kMaxCopies) + "]");
  const int size = copies[0].size();
  for (int c = 1; c < count; ++c)
    if (copies[c].size() != size)
      throw std::invalid_argument("majority_vote: copy " + std::to_string(c) + " has " +
                                  std::to_string(copies[c].size()) + " bits, copy 0 has " + std::to_string(size));
  out.reset(size);
  const int threshold = count / 2 + 1;  // strictly more than half: ties go to 0
  for (int w = 0; w < copies[0].word_count(); ++w) {
    // plane[b] holds bit b of the per-lane count of ones (a ripple-carry adder).
    uint64_t plane[kPlanes] = {};
    for (int c = 0; c < count; ++c) {
      uint64_t carry = copies[c].word(w);
      for (int b = 0; b < kPlanes && carry; ++b) {
        const uint64_t next = plane[b] & carry;
        plane[b] ^= carry;
        carry = next;
      }
    }
    // count >= threshold, compared MSB first, lane by lane.
    uint64_t greater = 0;
    uint64_t equal = ~0ULL;
    for (int b = kPlanes - 1; b >= 0; --b) {
      if ((threshold >> b) & 1) {
        equal &= plane[b];
      } else {
        greater |= equal & plane[b];
        equal &= ~plane[b];
      }
    }
    out.set_word(w, greater | equal);
  }
}

void majority_vote(const BitFrame* copies, const BitFrame* erased, int count, BitFrame& out) {
  majority_vote(copies, count, out);  // checks the shapes
  for (int c = 0; c < count; ++c)
    if (erased[c].size() != copies[0].size())
      throw std::invalid_argument("majority_vote: erasure mask " + std::to_string(c) + " has " +
                                  std::to_string(erased[c].size()) + " bits, the copies " + std::to_string(copies[0].size()));
  for (int i = 0; i < out.size(); ++i) {
    int ones = 0, kept = 0;
    for (int c = 0; c < count; ++c) {
      if (erased[c].bit(i)) continue;
      ++kept;
      ones += copies[c].bit(i) ? 1 : 0;
    }
    if ((2 * ones > kept) != out.bit(i)) out.flip(i);
  }
}

}  // namespace gs
