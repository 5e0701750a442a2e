#include "roll.h"

#include <gtest/gtest.h>

#include <set>

namespace gs::node {
namespace {

TEST(Roll, WaitsForEveryPartyUntilOneMissesADeadline) {
  Roll roll({1, 2, 3});
  std::set<uint16_t> step;
  auto heard = [&](uint16_t p) { return step.count(p) > 0; };
  step = {1, 3};
  EXPECT_TRUE(roll.waiting(heard));
  EXPECT_EQ(roll.time_out(heard), (std::vector<uint16_t>{2}));  // 2 goes silent
  step = {1, 3};
  EXPECT_FALSE(roll.waiting(heard));  // the next step does not wait for it
  EXPECT_TRUE(roll.time_out(heard).empty());  // nor names it again
  roll.heard(2);  // it speaks: waited for again
  EXPECT_TRUE(roll.waiting(heard));
  step = {1, 2, 3};
  EXPECT_FALSE(roll.waiting(heard));
}

}  // namespace
}  // namespace gs::node
