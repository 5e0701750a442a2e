#pragma once
// A frame on the link: a sequence of bits, packed MSB-first into 64-bit words so
// that voting and noise work on 64 bits at a time. Frames of up to kInlineBits live
// inside the object (every frame of the report's worlds: no allocation on their
// per-step path); longer ones, which bigger worlds and budgets need, on the heap.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gs {

class BitFrame {
 public:
  static constexpr int kInlineWords = 16;
  static constexpr int kInlineBits = 64 * kInlineWords;
  // Not a ceiling any world reaches (the largest the config accepts needs 63 copies
  // of a 528-bit frame, 33,264 bits): a guard against a length read from bad input.
  static constexpr int kMaxBits = 1 << 24;

  BitFrame() = default;
  BitFrame(const BitFrame&) = default;
  BitFrame(BitFrame&&) = default;
  BitFrame& operator=(BitFrame&&) = default;
  // Copies the words in use, not the whole inline store: a link copies every
  // frame once per copy and receiver, and most frames use 2 of its 16 words.
  BitFrame& operator=(const BitFrame& other) {
    if (this == &other) return *this;
    if (!heap_.empty() || !other.heap_.empty()) {
      inline_ = other.inline_;
      heap_ = other.heap_;
      size_ = other.size_;
      return *this;
    }
    const int had = word_count(), has = other.word_count();
    for (int w = 0; w < has; ++w) inline_[static_cast<size_t>(w)] = other.inline_[static_cast<size_t>(w)];
    for (int w = has; w < had; ++w) inline_[static_cast<size_t>(w)] = 0;  // keeps bits past size() zero
    size_ = other.size_;
    return *this;
  }

  int size() const { return size_; }
  int word_count() const { return (size_ + 63) / 64; }
  // Bits past size() are always zero, so whole words can be compared and counted.
  uint64_t word(int w) const { return words()[w]; }
  // The mask of the bits of word w that belong to the frame.
  uint64_t word_mask(int w) const {
    const int bits = size_ - 64 * w;
    return bits >= 64 ? ~0ULL : bits <= 0 ? 0 : ~0ULL << (64 - bits);
  }

  // Bit i is bit (63 - i % 64) of word i / 64: bit 0 is the most significant.
  bool bit(int i) const { return (words()[i >> 6] >> (63 - (i & 63))) & 1U; }
  void flip(int i) { words()[i >> 6] ^= 1ULL << (63 - (i & 63)); }

  // Appends the low `nbits` of value, most significant first. Throws
  // std::length_error past kMaxBits.
  void append(uint64_t value, int nbits);
  // Reads `nbits` (<= 64) starting at bit `pos`, most significant first.
  uint64_t read(int pos, int nbits) const;

  void clear();
  // Makes this a frame of nbits zeros.
  void reset(int nbits);
  // Sets word w, keeping the invariant that bits past size() are zero.
  void set_word(int w, uint64_t value) { words()[w] = value & word_mask(w); }
  std::string to_string() const;  // "0101..."
  // Parses '0'/'1' characters; spaces, '_' and '|' are ignored as separators.
  // Throws std::invalid_argument naming the offending character and position.
  static BitFrame parse(std::string_view text);

  friend bool operator==(const BitFrame& a, const BitFrame& b);
  friend bool operator!=(const BitFrame& a, const BitFrame& b) { return !(a == b); }

 private:
  const uint64_t* words() const { return heap_.empty() ? inline_.data() : heap_.data(); }
  uint64_t* words() { return heap_.empty() ? inline_.data() : heap_.data(); }
  int capacity_bits() const { return 64 * (heap_.empty() ? kInlineWords : static_cast<int>(heap_.size())); }
  // Makes room for nbits (zero beyond size()); moves inline bits to the heap once.
  void reserve(int nbits);

  std::array<uint64_t, kInlineWords> inline_{};
  std::vector<uint64_t> heap_;  // in use when not empty
  int size_ = 0;
};

int popcount_diff(const BitFrame& a, const BitFrame& b);  // Hamming distance (same size)

}  // namespace gs
