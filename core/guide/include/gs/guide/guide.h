#pragma once
// The guide's side of the link: it sees the observation and the team reward,
// frames them, and says how many copies to send. It never moves.
#include <memory>

#include "gs/link/bits.h"
#include "gs/link/codec.h"
#include "gs/link/copy_policy.h"

namespace gs {

class Guide {
 public:
  Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies);

  // The frame m_t = (o_t, r_t) for this step; r_t is the reward of the last
  // transition (0 at an episode's first step).
  const BitFrame& frame(const Fields& observation, int reward);
  int copies() const { return copies_->copies(); }
  void on_adjust(int copies) { copies_->on_adjust(copies); }
  const FrameLayout& layout() const { return layout_; }

 private:
  FrameLayout layout_;
  std::unique_ptr<CopyPolicy> copies_;
  BitFrame frame_;
};

}  // namespace gs
