#include "gs/base/rng.h"

#include <gtest/gtest.h>

#include <unordered_set>

namespace gs {
namespace {

// The scouts' seed comes from the evaluation seed one way only; it must name none
// of the values the worlds are computed from.
TEST(PolicySeed, IsNeitherTheEvalSeedNorAnyWorldsSeed) {
  static_assert(policy_seed(1) != 1, "policy_seed is usable in constant expressions");
  for (uint64_t seed : {0ULL, 1ULL, 2ULL, 42ULL, 2023ULL, ~0ULL}) {
    const uint64_t p = policy_seed(seed);
    EXPECT_NE(p, seed);
    EXPECT_NE(p, hash_combine(static_cast<uint64_t>(SeedStream::Policy), seed));  // fed forward, not just hashed
    EXPECT_NE(p, hash_combine(static_cast<uint64_t>(SeedStream::Eval), seed));
    for (uint64_t e = 0; e < 100; ++e) EXPECT_NE(p, episode_seed(SeedStream::Eval, seed, e));
  }
}

TEST(PolicySeed, TellsSeedsApart) {
  std::unordered_set<uint64_t> seen;
  for (uint64_t seed = 0; seed < 100000; ++seed) seen.insert(policy_seed(seed));
  EXPECT_EQ(seen.size(), 100000u);
}

// Pinned: the processes (START carries it to the scouts) and gs-eval compute the same.
TEST(PolicySeed, IsPinned) {
  EXPECT_EQ(policy_seed(1), 0xe7d0bcb9441f513fULL);
}

}  // namespace
}  // namespace gs
