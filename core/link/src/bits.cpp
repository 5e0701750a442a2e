#include "gs/link/bits.h"

#include <algorithm>
#include <stdexcept>

namespace gs {

void BitFrame::reserve(int nbits) {
  if (nbits < 0 || nbits > kMaxBits)
    throw std::length_error("BitFrame: " + std::to_string(nbits) + " bits, a frame holds at most " +
                            std::to_string(kMaxBits));
  const size_t needed = static_cast<size_t>((nbits + 63) / 64);
  if (heap_.empty()) {
    if (needed <= inline_.size()) return;
    heap_.assign(inline_.begin(), inline_.end());
    inline_.fill(0);
  }
  // Grow geometrically: a frame built by appends costs amortised O(1) per word.
  if (needed > heap_.size()) heap_.resize(std::max(needed, 2 * heap_.size()), 0);
}

void BitFrame::append(uint64_t value, int nbits) {
  if (nbits < 0 || nbits > 64) throw std::invalid_argument("BitFrame::append: nbits must be in [0, 64]");
  if (nbits == 0) return;
  if (size_ + nbits > capacity_bits()) reserve(size_ + nbits);
  uint64_t* data = words();
  if (nbits < 64) value &= (1ULL << nbits) - 1;
  const int w = size_ >> 6;
  const int offset = size_ & 63;
  // Left-align the value, then split it across the current and the next word.
  const uint64_t aligned = value << (64 - nbits);
  data[w] |= aligned >> offset;
  if (offset + nbits > 64) data[w + 1] |= aligned << (64 - offset);
  size_ += nbits;
}

uint64_t BitFrame::read(int pos, int nbits) const {
  if (pos < 0 || nbits < 0 || nbits > 64 || pos + nbits > size_)
    throw std::out_of_range("BitFrame::read: bits [" + std::to_string(pos) + ", " + std::to_string(pos + nbits) +
                            ") outside a frame of " + std::to_string(size_));
  if (nbits == 0) return 0;
  const uint64_t* data = words();
  const int w = pos >> 6;
  const int offset = pos & 63;
  uint64_t top = data[w] << offset;
  if (offset + nbits > 64) top |= data[w + 1] >> (64 - offset);  // offset > 0 here
  return top >> (64 - nbits);
}

void BitFrame::clear() {
  std::fill_n(words(), word_count(), 0);  // the words past size() are zero already
  size_ = 0;
}

void BitFrame::reset(int nbits) {
  clear();
  reserve(nbits);
  size_ = nbits;
}

std::string BitFrame::to_string() const {
  std::string s(static_cast<size_t>(size_), '0');
  for (int i = 0; i < size_; ++i)
    if (bit(i)) s[static_cast<size_t>(i)] = '1';
  return s;
}

BitFrame BitFrame::parse(std::string_view text) {
  BitFrame f;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == ' ' || ch == '_' || ch == '|' || ch == '\t' || ch == '\n') continue;
    if (ch != '0' && ch != '1')
      throw std::invalid_argument("bit string: character " + std::to_string(i + 1) + " is '" + std::string(1, ch) +
                                  "', expected '0' or '1'");
    f.append(ch == '1' ? 1U : 0U, 1);
  }
  return f;
}

bool operator==(const BitFrame& a, const BitFrame& b) {
  if (a.size_ != b.size_) return false;
  return std::equal(a.words(), a.words() + a.word_count(), b.words());
}

int popcount_diff(const BitFrame& a, const BitFrame& b) {
  int n = 0;
  for (int w = 0; w < a.word_count(); ++w) n += __builtin_popcountll(a.word(w) ^ b.word(w));
  return n;
}

}  // namespace gs
