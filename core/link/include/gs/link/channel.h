#pragma once
// Channel models: what the link does to one copy of a frame. Noise is
// counter-based: the corruption of copy c of the frame sent at (episode, step) to
// receiver r is a pure function of (seed, episode, step, receiver, c, bit index),
// never of call order, thread or process; one process and many give the same runs.
#include <cstdint>
#include <memory>
#include <string>

#include "gs/link/bits.h"

namespace gs {

struct NoiseKey {
  uint64_t seed = 0;
  uint64_t episode = 0;
  uint64_t step = 0;
  uint32_t receiver = 0;
  uint32_t copy = 0;

  uint64_t hash() const;  // the name of this copy's random stream
};

class ChannelModel {
 public:
  virtual ~ChannelModel() = default;
  // Corrupts `frame` in place; returns how many bits flipped.
  virtual int apply(const NoiseKey& key, BitFrame& frame) const = 0;
  virtual std::string describe() const = 0;  // e.g. "bsc(p=0.1)"
};

// Binary symmetric channel: every bit flips independently with probability p.
class BinarySymmetricChannel final : public ChannelModel {
 public:
  explicit BinarySymmetricChannel(double p);  // throws std::invalid_argument outside [0, 0.5]
  int apply(const NoiseKey& key, BitFrame& frame) const override;
  std::string describe() const override;
  double p() const { return p_; }

 private:
  double p_;
  uint64_t threshold_;  // p as a 64-bit binary fraction: a bit flips iff U < threshold
};

}  // namespace gs
