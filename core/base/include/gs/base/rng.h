#pragma once
// Deterministic, platform-independent random numbers. std:: distributions are
// implementation-defined, so every draw here is our own arithmetic: the same seed
// gives the same episodes on any compiler, thread or process.
#include <cstdint>

namespace gs {

// SplitMix64's finaliser: a bijective 64-bit mixer.
constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

constexpr uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

// Folds one more value into a key; order matters, so (a, b) and (b, a) differ.
constexpr uint64_t hash_combine(uint64_t key, uint64_t value) {
  return mix64(key ^ mix64(value + kGolden));
}

// Counter-based draw: the k-th number of the stream named by key, with no state.
constexpr uint64_t draw(uint64_t key, uint64_t k) { return mix64(key + (k + 1) * kGolden); }

// A small sequential generator (SplitMix64) for world placement and policies.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}

  uint64_t next() {
    state_ += kGolden;
    return mix64(state_);
  }

  // Uniform in [0, n), unbiased (Lemire's multiply-and-reject).
  uint32_t uniform(uint32_t n) {
    uint64_t m = (next() >> 32) * n;
    auto low = static_cast<uint32_t>(m);
    if (low < n) {
      const uint32_t reject_below = static_cast<uint32_t>(-n) % n;
      while (low < reject_below) {
        m = (next() >> 32) * n;
        low = static_cast<uint32_t>(m);
      }
    }
    return static_cast<uint32_t>(m >> 32);
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // The whole state: Rng(rng.state()) continues where rng stands (checkpoints).
  uint64_t state() const { return state_; }

 private:
  uint64_t state_;
};

// Which use a seed serves. Training and evaluation episodes come from different
// streams, so evaluation never replays a training episode.
enum class SeedStream : uint64_t { Train = 0x747261696E, Eval = 0x6576616C, Policy = 0x706F6C, Learners = 0x6C726E };

// The seed of one episode's world: a function of (stream, seed, episode) only.
constexpr uint64_t episode_seed(SeedStream stream, uint64_t seed, uint64_t episode) {
  return hash_combine(hash_combine(static_cast<uint64_t>(stream), seed), episode);
}

// The seed a run's policies draw from (GreedyPolicy's loop escape, RandomPolicy),
// made one way from the run's evaluation seed. Scouts are given this, never the
// evaluation seed: from that they could compute every episode's world,
// episode_seed(Eval, seed, e), and know the state without a word from the guide.
//
// Why not just hash_combine(tag, eval_seed): mix64 is a bijection with a known
// inverse (undo the xorshifts, multiply by the constants' inverses mod 2^64), and
// hash_combine(tag, x) is mix64(tag ^ mix64(x + kGolden)): undo mix64, xor the
// tag, undo mix64 again, subtract kGolden, and the seed is back. Feeding h forward,
// y = h ^ mix64(h) (Davies-Meyer's construction), is not a bijection, and solving
// it for h has no known method but trying values of h: nothing a scout can run
// turns the policy seed back into the evaluation seed. (It does not hide a seed
// one can guess: a scout that tried policy_seed(1), policy_seed(2), ... would find
// a small one. The scout processes are kept blind by what they link, too: no
// World::reset; see core/CMakeLists.txt.)
constexpr uint64_t policy_seed(uint64_t eval_seed) {
  const uint64_t h = hash_combine(static_cast<uint64_t>(SeedStream::Policy), eval_seed);
  return h ^ mix64(h);
}

// The seed the learners of a training run draw theirs from, one way from the run's
// training seed as policy_seed is from the evaluation seed: a scout process that
// learns is given this (in START), and from it the training worlds,
// episode_seed(Train, train_seed, e), cannot be computed.
constexpr uint64_t learners_seed(uint64_t train_seed) {
  const uint64_t h = hash_combine(static_cast<uint64_t>(SeedStream::Learners), train_seed);
  return h ^ mix64(h);
}
// Learner `index`'s (0-based) own seed: its weights' initialisation, its ε-greedy
// draws and its replay samples.
constexpr uint64_t learner_seed(uint64_t learners, int index) {
  return hash_combine(learners, static_cast<uint64_t>(index + 1));
}

// The noise seed (NoiseKey::seed) of training through the channel: the noise seed
// taken one way into the training stream, so training's noise is never the noise
// an evaluation with the same seed meets on its episode of the same number.
constexpr uint64_t train_noise_seed(uint64_t noise) { return hash_combine(static_cast<uint64_t>(SeedStream::Train), noise); }

}  // namespace gs
