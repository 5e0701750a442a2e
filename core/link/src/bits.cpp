#include "gs/link/bits.h"

#include <stdexcept>

namespace gs {

uint64_t BitFrame::word_mask(int w) const {
  const int bits = size_ - 64 * w;
  if (bits >= 64) return ~0ULL;
  if (bits <= 0) return 0;
  return ~0ULL << (64 - bits);
}

void BitFrame::append(uint64_t value, int nbits) {
  if (nbits < 0 || nbits > 64) throw std::invalid_argument("BitFrame::append: nbits must be in [0, 64]");
  if (size_ + nbits > kMaxBits)
    throw std::length_error("BitFrame: a frame holds at most " + std::to_string(kMaxBits) + " bits");
  if (nbits == 0) return;
  if (nbits < 64) value &= (1ULL << nbits) - 1;
  const int w = size_ >> 6;
  const int offset = size_ & 63;
  // Left-align the value, then split it across the current and the next word.
  const uint64_t aligned = value << (64 - nbits);
  words_[w] |= aligned >> offset;
  if (offset + nbits > 64) words_[w + 1] |= aligned << (64 - offset);
  size_ += nbits;
}

uint64_t BitFrame::read(int pos, int nbits) const {
  if (pos < 0 || nbits < 0 || nbits > 64 || pos + nbits > size_)
    throw std::out_of_range("BitFrame::read: bits [" + std::to_string(pos) + ", " + std::to_string(pos + nbits) +
                            ") outside a frame of " + std::to_string(size_));
  if (nbits == 0) return 0;
  const int w = pos >> 6;
  const int offset = pos & 63;
  uint64_t top = words_[w] << offset;
  if (offset + nbits > 64) top |= words_[w + 1] >> (64 - offset);  // offset > 0 here
  return top >> (64 - nbits);
}

void BitFrame::clear() {
  words_.fill(0);
  size_ = 0;
}

void BitFrame::reset(int nbits) {
  if (nbits < 0 || nbits > kMaxBits)
    throw std::length_error("BitFrame: a frame holds at most " + std::to_string(kMaxBits) + " bits");
  words_.fill(0);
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
    if (f.size_ >= kMaxBits)
      throw std::invalid_argument("bit string: longer than " + std::to_string(kMaxBits) + " bits");
    f.append(ch == '1' ? 1U : 0U, 1);
  }
  return f;
}

bool operator==(const BitFrame& a, const BitFrame& b) {
  if (a.size_ != b.size_) return false;
  for (int w = 0; w < a.word_count(); ++w)
    if (a.words_[w] != b.words_[w]) return false;
  return true;
}

int popcount_diff(const BitFrame& a, const BitFrame& b) {
  int n = 0;
  for (int w = 0; w < a.word_count(); ++w) n += __builtin_popcountll(a.word(w) ^ b.word(w));
  return n;
}

}  // namespace gs
