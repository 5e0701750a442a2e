#include "gs/link/spreader.h"

#include <numeric>
#include <stdexcept>
#include <string>

namespace gs {

Spreader::Spreader(int coded_bits, int channel_bits, bool interleave) : coded_bits_(coded_bits) {
  if (coded_bits < 1 || channel_bits < 1 || channel_bits > BitFrame::kMaxBits)
    throw std::invalid_argument("Spreader: " + std::to_string(coded_bits) + " coded bits in " +
                                std::to_string(channel_bits) + " channel bits (need coded >= 1 and 1 <= channel <= " +
                                std::to_string(BitFrame::kMaxBits) + ", a frame's guard)");
  if (interleave && coded_bits > 2) {
    stride_ = static_cast<int>(coded_bits * 0.6180339887 + 0.5);
    while (std::gcd(stride_, coded_bits) != 1) ++stride_;
  }
  source_.resize(static_cast<size_t>(channel_bits));
  for (int i = 0; i < channel_bits; ++i)
    source_[static_cast<size_t>(i)] = static_cast<int>((static_cast<long>(i) * stride_) % coded_bits);
}

void Spreader::spread(const BitFrame& coded, BitFrame& channel) const {
  if (coded.size() != coded_bits_)
    throw std::invalid_argument("Spreader::spread: " + std::to_string(coded.size()) + " coded bits, expected " +
                                std::to_string(coded_bits_));
  channel.reset(channel_bits());
  for (int i = 0; i < channel_bits(); ++i)
    if (coded.bit(source_[static_cast<size_t>(i)])) channel.flip(i);
}

void Spreader::gather(const BitFrame& channel, int* soft) const {
  if (channel.size() != channel_bits())
    throw std::invalid_argument("Spreader::gather: " + std::to_string(channel.size()) + " channel bits, expected " +
                                std::to_string(channel_bits()));
  for (int i = 0; i < channel_bits(); ++i) soft[source_[static_cast<size_t>(i)]] += channel.bit(i) ? 1 : -1;
}

}  // namespace gs
