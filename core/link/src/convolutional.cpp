#include "gs/link/convolutional.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>

#include "viterbi_simd.h"

extern "C" {
#include <fec.h>
}

namespace gs {

namespace {

// libfec's polynomials, bits entering the register from the low end: the same
// convention as its decoder, so the pair is consistent by construction.
constexpr int kPolynomials[ConvolutionalCode::kRate] = {V615POLYA, V615POLYB, V615POLYC,
                                                        V615POLYD, V615POLYE, V615POLYF};
constexpr size_t kAlignment = viterbi615::kMetricAlignment;

int parity_of(unsigned x) { return __builtin_parity(x); }

// libfec fills shared tables on its first use, unguarded: do that once.
void init_libfec() {
  static std::once_flag once;
  std::call_once(once, [] {
    void* warm = create_viterbi615(1);
    delete_viterbi615(warm);
  });
}

bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

// viterbi_avx512.cpp is built with -mavx512f -mavx512bw: the CPU needs both.
bool cpu_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
}

bool cpu_has(ViterbiTrellis trellis) {
  switch (trellis) {
    case ViterbiTrellis::Portable: return true;
    case ViterbiTrellis::Avx2: return cpu_has_avx2();
    case ViterbiTrellis::Avx512: return cpu_has_avx512();
  }
  return false;
}

bool is_simd(ViterbiTrellis trellis) { return trellis != ViterbiTrellis::Portable; }

// The widest trellis the CPU runs; all give the same message.
ViterbiTrellis chosen_trellis() {
  const char* forced = std::getenv("GS_VITERBI");
  if (!forced || !*forced)
    return cpu_has_avx512() ? ViterbiTrellis::Avx512 : cpu_has_avx2() ? ViterbiTrellis::Avx2 : ViterbiTrellis::Portable;
  const std::string name = forced;
  if (name == "portable") return ViterbiTrellis::Portable;
  if (name == "avx2") {
    if (!cpu_has_avx2()) throw std::runtime_error("GS_VITERBI=avx2, but this CPU has no AVX2");
    return ViterbiTrellis::Avx2;
  }
  if (name == "avx512") {
    if (!cpu_has_avx512()) throw std::runtime_error("GS_VITERBI=avx512, but this CPU has no AVX-512F and AVX-512BW");
    return ViterbiTrellis::Avx512;
  }
  throw std::invalid_argument("GS_VITERBI=" + name + ": expected portable, avx2 or avx512");
}

// A buffer of T aligned for the SIMD trellises' loads and stores.
template <typename T>
class AlignedBuffer {
 public:
  explicit AlignedBuffer(size_t count) : storage_(count * sizeof(T) + kAlignment) {
    void* start = storage_.data();
    size_t space = storage_.size();
    data_ = static_cast<T*>(std::align(kAlignment, count * sizeof(T), start, space));
  }
  T* data() { return data_; }

 private:
  std::vector<unsigned char> storage_;
  T* data_;
};

}  // namespace

// The SIMD trellises' memory: the same for either width.
struct ViterbiDecoder::SimdWorkspace {
  explicit SimdWorkspace(int message_bits)
      : metrics(2 * viterbi615::kStates),
        decisions(viterbi615::decision_words(message_bits)),
        tail_decisions(viterbi615::kTailDecisionWords),
        bits(static_cast<size_t>(message_bits)) {}
  AlignedBuffer<uint16_t> metrics;
  std::vector<uint32_t> decisions, tail_decisions;
  std::vector<uint8_t> bits;
};

namespace {

// The six output bits of every register state, polynomial 0 first (most significant):
// a belief scout encodes a codeword per hypothesis per frame, so the parities are
// looked up, not computed.
const std::array<uint8_t, 1U << ConvolutionalCode::kConstraint>& output_table() {
  static const auto table = [] {
    std::array<uint8_t, 1U << ConvolutionalCode::kConstraint> t{};
    for (unsigned reg = 0; reg < t.size(); ++reg) {
      unsigned out = 0;
      for (int k = 0; k < ConvolutionalCode::kRate; ++k)
        out = (out << 1) | static_cast<unsigned>(parity_of(reg & static_cast<unsigned>(kPolynomials[k])));
      t[reg] = static_cast<uint8_t>(out);
    }
    return t;
  }();
  return table;
}

}  // namespace

void ConvolutionalCode::encode(const BitFrame& message, BitFrame& coded) {
  const auto& table = output_table();
  coded.clear();
  unsigned reg = 0;
  const int steps = message.size() + kConstraint - 1;
  // Ten steps' outputs (60 bits) gathered in a word before each append.
  uint64_t pending = 0;
  int pending_bits = 0;
  for (int i = 0; i < steps; ++i) {
    const unsigned bit = i < message.size() && message.bit(i) ? 1U : 0U;
    reg = ((reg << 1) | bit) & ((1U << kConstraint) - 1);
    pending = (pending << kRate) | table[reg];
    pending_bits += kRate;
    if (pending_bits + kRate > 64) {
      coded.append(pending, pending_bits);
      pending = 0;
      pending_bits = 0;
    }
  }
  coded.append(pending, pending_bits);
}

ViterbiDecoder::ViterbiDecoder(int message_bits) : message_bits_(message_bits), trellis_(chosen_trellis()) {
  // Past this, the coded length no longer fits an int.
  const int longest = std::numeric_limits<int>::max() / ConvolutionalCode::kRate - ConvolutionalCode::kConstraint;
  if (message_bits < 1 || message_bits > longest)
    throw std::invalid_argument("ViterbiDecoder: message of " + std::to_string(message_bits) + " bits, not 1 to " +
                                std::to_string(longest));
  try {
    symbols_.resize(static_cast<size_t>(ConvolutionalCode::coded_bits(message_bits)));
    decoded_.resize(static_cast<size_t>((message_bits + 7) / 8 + 1));
    if (is_simd(trellis_))
      simd_ = std::make_unique<SimdWorkspace>(message_bits);
    else
      libfec();
  } catch (const std::bad_alloc&) {
    throw std::invalid_argument("ViterbiDecoder: no memory for a message of " + std::to_string(message_bits) + " bits");
  }
}

ViterbiDecoder::~ViterbiDecoder() {
  if (fec_) delete_viterbi615(fec_);
}

bool ViterbiDecoder::available(ViterbiTrellis trellis) { return cpu_has(trellis); }

void* ViterbiDecoder::libfec() {
  if (!fec_) {
    init_libfec();
    fec_ = create_viterbi615(message_bits_);
    if (!fec_)
      throw std::invalid_argument("ViterbiDecoder: libfec has no memory for a message of " + std::to_string(message_bits_) +
                                  " bits");
  }
  return fec_;
}

// libfec takes 8-bit soft symbols, 0 a sure 0 and 255 a sure 1, and its branch
// metric is linear in them: scaling the votes linearly keeps the decision
// maximum-likelihood (up to rounding) however many frames were summed.
void ViterbiDecoder::quantise(const int* soft, int count, unsigned char* symbols) {
  int largest = 1;
  for (int i = 0; i < count; ++i) largest = std::max(largest, std::abs(soft[i]));
  const double scale = 127.0 / largest;
  for (int i = 0; i < count; ++i)
    symbols[i] = static_cast<unsigned char>(std::clamp(128 + static_cast<int>(soft[i] * scale + (soft[i] >= 0 ? 0.5 : -0.5)), 0, 255));
}

void ViterbiDecoder::decode(const int* soft, BitFrame& message) {
  quantise(soft, static_cast<int>(symbols_.size()), symbols_.data());
  if (decode_certified(symbols_.data(), message)) return;
  decode_trellis(symbols_.data(), trellis_, message);
}

void ViterbiDecoder::decode_trellis(const unsigned char* symbols, ViterbiTrellis trellis, BitFrame& message) {
  message.clear();
  if (is_simd(trellis)) {
    if (!cpu_has(trellis))
      throw std::runtime_error(trellis == ViterbiTrellis::Avx2
                                   ? "ViterbiDecoder: the AVX2 trellis asked for on a CPU without AVX2"
                                   : "ViterbiDecoder: the AVX-512 trellis asked for on a CPU without AVX-512F and AVX-512BW");
    if (!simd_) simd_ = std::make_unique<SimdWorkspace>(message_bits_);
    const auto decode = trellis == ViterbiTrellis::Avx2 ? viterbi615::decode_avx2 : viterbi615::decode_avx512;
    decode(symbols, message_bits_, simd_->metrics.data(), simd_->decisions.data(), simd_->tail_decisions.data(),
           simd_->bits.data());
    for (int i = 0; i < message_bits_; ++i) message.append(simd_->bits[static_cast<size_t>(i)], 1);
    return;
  }
  void* fec = libfec();
  // libfec's API takes mutable symbols, and reads them only.
  unsigned char* readable = const_cast<unsigned char*>(symbols);
  init_viterbi615(fec, 0);
  update_viterbi615_blk(fec, readable, message_bits_ + ConvolutionalCode::kConstraint - 1);
  chainback_viterbi615(fec, decoded_.data(), static_cast<unsigned>(message_bits_), 0);
  for (int i = 0; i < message_bits_; ++i)
    message.append((decoded_[static_cast<size_t>(i / 8)] >> (7 - i % 8)) & 1U, 1);
}

}  // namespace gs
