#include "gs/link/convolutional.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

extern "C" {
#include <fec.h>
}

namespace gs {

namespace {

// libfec's polynomials, bits entering the register from the low end: the same
// convention as its decoder, so the pair is consistent by construction.
constexpr int kPolynomials[ConvolutionalCode::kRate] = {V615POLYA, V615POLYB, V615POLYC,
                                                        V615POLYD, V615POLYE, V615POLYF};

int parity_of(unsigned x) { return __builtin_parity(x); }

// libfec fills shared tables on its first use, unguarded: do that once.
void init_libfec() {
  static std::once_flag once;
  std::call_once(once, [] {
    void* warm = create_viterbi615(1);
    delete_viterbi615(warm);
  });
}

}  // namespace

void ConvolutionalCode::encode(const BitFrame& message, BitFrame& coded) {
  coded.clear();
  unsigned reg = 0;
  const int steps = message.size() + kConstraint - 1;
  for (int i = 0; i < steps; ++i) {
    const unsigned bit = i < message.size() && message.bit(i) ? 1U : 0U;
    reg = ((reg << 1) | bit) & ((1U << kConstraint) - 1);
    uint64_t out = 0;
    for (int k = 0; k < kRate; ++k) out = (out << 1) | static_cast<uint64_t>(parity_of(reg & static_cast<unsigned>(kPolynomials[k])));
    coded.append(out, kRate);
  }
}

ViterbiDecoder::ViterbiDecoder(int message_bits) : message_bits_(message_bits), fec_(nullptr) {
  if (message_bits < 1 || message_bits > 512)
    throw std::invalid_argument("ViterbiDecoder: message of " + std::to_string(message_bits) + " bits, not 1 to 512");
  init_libfec();
  fec_ = create_viterbi615(message_bits);
  if (!fec_) throw std::runtime_error("ViterbiDecoder: libfec could not allocate a decoder");
  symbols_.resize(static_cast<size_t>(ConvolutionalCode::coded_bits(message_bits)));
  decoded_.resize(static_cast<size_t>((message_bits + 7) / 8 + 1));
}

ViterbiDecoder::~ViterbiDecoder() { delete_viterbi615(fec_); }

// The encoder run backwards on the first polynomial's outputs (its newest tap is 1,
// so each output gives its input bit). When every coded bit's votes agree with the
// codeword found (a zero vote abstains), that codeword reaches the largest
// correlation any can, sum |soft|, so it is the maximum-likelihood answer the trellis
// would give, found in microseconds instead of milliseconds.
bool ViterbiDecoder::read_agreeing(const int* soft, BitFrame& message) const {
  static_assert(kPolynomials[0] & 1, "the first polynomial must tap the newest bit");
  const unsigned mask = (1U << ConvolutionalCode::kConstraint) - 1;
  unsigned reg = 0;
  message.clear();
  for (int t = 0; t < message_bits_ + ConvolutionalCode::kConstraint - 1; ++t) {
    const int* votes = soft + static_cast<ptrdiff_t>(t) * ConvolutionalCode::kRate;
    if (votes[0] == 0) return false;
    const unsigned older = (reg << 1) & mask;
    const unsigned bit = (votes[0] > 0 ? 1U : 0U) ^ static_cast<unsigned>(parity_of(older & static_cast<unsigned>(kPolynomials[0])));
    if (t >= message_bits_ && bit) return false;  // the tail is zeros
    reg = older | bit;
    for (int k = 1; k < ConvolutionalCode::kRate; ++k) {
      const bool one = parity_of(reg & static_cast<unsigned>(kPolynomials[k])) != 0;
      if (votes[k] != 0 && (votes[k] > 0) != one) return false;
    }
    if (t < message_bits_) message.append(bit, 1);
  }
  return true;
}

void ViterbiDecoder::decode(const int* soft, BitFrame& message) {
  if (read_agreeing(soft, message)) return;
  // libfec takes 8-bit soft symbols, 0 a sure 0 and 255 a sure 1, and its branch
  // metric is linear in them: scaling the votes linearly keeps the decision
  // maximum-likelihood (up to rounding) however many frames were summed.
  int largest = 1;
  for (size_t i = 0; i < symbols_.size(); ++i) largest = std::max(largest, std::abs(soft[i]));
  const double scale = 127.0 / largest;
  for (size_t i = 0; i < symbols_.size(); ++i)
    symbols_[i] = static_cast<unsigned char>(std::clamp(128 + static_cast<int>(soft[i] * scale + (soft[i] >= 0 ? 0.5 : -0.5)), 0, 255));
  init_viterbi615(fec_, 0);
  update_viterbi615_blk(fec_, symbols_.data(), message_bits_ + ConvolutionalCode::kConstraint - 1);
  chainback_viterbi615(fec_, decoded_.data(), static_cast<unsigned>(message_bits_), 0);
  message.clear();
  for (int i = 0; i < message_bits_; ++i)
    message.append((decoded_[static_cast<size_t>(i / 8)] >> (7 - i % 8)) & 1U, 1);
}

}  // namespace gs
