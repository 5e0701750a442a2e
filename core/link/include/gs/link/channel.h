#pragma once
// Channel models: what the link does to one copy of a frame. Noise is
// counter-based: the corruption of copy c of the frame sent at (episode, step) to
// receiver r is a pure function of (seed, episode, step, receiver, c, bit index),
// never of call order, thread or process; one process and many give the same runs.
#include <cstdint>
#include <memory>
#include <string>
#include <memory>

#include "gs/link/bits.h"

namespace gs {

struct NoiseKey {
  uint64_t seed = 0;
  uint64_t episode = 0;
  uint64_t step = 0;
  uint32_t receiver = 0;
  uint32_t copy = 0;
  // hash() of (seed, episode, step, receiver), when the caller has it (0: not given):
  // a link sends V copies to each receiver, and the copies share it.
  uint64_t receiver_stream = 0;

  uint64_t hash() const;  // the name of this copy's random stream
  uint64_t receiver_hash() const;  // the part of it that names the receiver's stream
};

class ChannelModel {
 public:
  virtual ~ChannelModel() = default;
  // Corrupts `frame` in place; returns how many bits it flipped or erased. With
  // `erased`, marks the erased bits there (a frame of the same size; all zero for a
  // channel that only flips).
  int apply(const NoiseKey& key, BitFrame& frame, BitFrame* erased = nullptr) const {
    if (erased) erased->reset(frame.size());
    return corrupt(key, frame, erased);
  }
  virtual bool erases() const { return false; }  // receivers must be told which bits
  virtual std::string describe() const = 0;  // e.g. "bsc(p=0.1)"

 private:
  virtual int corrupt(const NoiseKey& key, BitFrame& frame, BitFrame* erased) const = 0;
};

// What a channel is, as a config file, gsctl noise and the proxy name it. p is
// always the mean flip probability, so one sweep over p compares models.
struct ChannelSpec {
  std::string model = "bsc";  // bsc, gilbert_elliott, fading, erasure
  double p = 0.0;             // mean bit-flip probability (erasure: erasure probability), in [0, 0.5]
  double burst = 32;          // gilbert_elliott: mean length of a bad spell, in bits (>= 1)
  double depth = 0.1;         // fading: p swings between p - depth and p + depth (narrower near 0 and 0.5)
  int period = 64;            // fading: steps per fade cycle (>= 1)
};
extern const char* const kChannelModelNames[4];

// Throws std::invalid_argument naming the parameter that is out of range.
// For `erasure`, p is the probability that a bit is erased.
std::unique_ptr<ChannelModel> make_channel(const ChannelSpec& spec);

// Binary symmetric channel: every bit flips independently with probability p.
class BinarySymmetricChannel final : public ChannelModel {
 public:
  explicit BinarySymmetricChannel(double p);  // throws std::invalid_argument outside [0, 0.5]
  std::string describe() const override;
  double p() const { return p_; }

 private:
  int corrupt(const NoiseKey& key, BitFrame& frame, BitFrame* erased) const override;
  double p_;
  uint64_t threshold_;  // p as a 64-bit binary fraction: a bit flips iff U < threshold
};

// Gilbert-Elliott burst channel: a two-state Markov chain, stepped once per bit.
// In the good state no bit flips; in the bad state every bit is noise (flips with
// probability 1/2). Bad spells last `burst` bits on average and the chain is bad a
// fraction 2p of the time, so the mean flip rate is p. Each copy starts in a state
// drawn from the chain's stationary law. Bursts are what interleaving is for.
class GilbertElliottChannel final : public ChannelModel {
 public:
  GilbertElliottChannel(double p, double burst);  // throws unless 0 <= p <= 0.5, burst >= 1, burst long enough for p
  std::string describe() const override;

 private:
  int corrupt(const NoiseKey& key, BitFrame& frame, BitFrame* erased) const override;
  double p_, burst_;
  uint64_t bad_share_, to_good_, to_bad_;  // probabilities as 64-bit fractions
};

// Slow fading: a binary symmetric channel whose p drifts with time,
// p_t = p + swing * sin(2 pi (t / period + phase)), t the step and the phase drawn
// per episode. swing = min(depth, p, 0.5 - p): the swing narrows near 0 and 0.5
// instead of being clipped there, so p is the mean flip rate whatever the depth,
// and p = 0 is a noise-free link. Within a frame p is constant.
class FadingChannel final : public ChannelModel {
 public:
  FadingChannel(double p, double depth, int period);
  std::string describe() const override;
  double p_at(uint64_t seed, uint64_t episode, uint64_t step) const;
  double swing() const { return swing_; }

 private:
  int corrupt(const NoiseKey& key, BitFrame& frame, BitFrame* erased) const override;
  double p_, depth_, swing_;
  int period_;
};

// Bit-erasure channel: every bit is lost with probability p, independently, and
// the receiver knows which (the mask); a lost bit carries 0. Without a mask the
// receiver cannot tell, and a lost bit is a coin flip instead.
class BitErasureChannel final : public ChannelModel {
 public:
  explicit BitErasureChannel(double p);
  bool erases() const override { return true; }
  std::string describe() const override;

 private:
  int corrupt(const NoiseKey& key, BitFrame& frame, BitFrame* erased) const override;
  double p_;
  uint64_t threshold_;
};

}  // namespace gs
