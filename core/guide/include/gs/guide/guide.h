#pragma once
// The guide's side of the link: it sees the observation and the team reward,
// encodes them into a frame, and says how many copies to send. It never moves.
#include <memory>

#include "gs/link/bits.h"
#include "gs/link/codec.h"
#include "gs/link/coded_link.h"
#include "gs/link/copy_policy.h"

namespace gs {

// What the guide knows of a step: the observation o_t, the reward r_t of the last
// transition (0 at an episode's first step), and how many items are in play (the
// observation alone cannot say whether its zero-filled tail is a treat at (0, 0)).
struct GuideView {
  const Fields& observation;
  int reward = 0;
  int items_in_play = 0;
};

class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  virtual int frame_bits() const = 0;
  virtual void encode(const GuideView& view, BitFrame& out) = 0;
};

// The paper's frame: a byte per coordinate, the reward, the check (codec.h).
class PaperEncoder final : public FrameEncoder {
 public:
  explicit PaperEncoder(const FrameLayout& layout) : layout_(layout) {}
  int frame_bits() const override { return layout_.frame_bits(); }
  void encode(const GuideView& view, BitFrame& out) override { encode_frame(layout_, view.observation, view.reward, out); }

 private:
  FrameLayout layout_;
};

// The coded frame: compact state, convolutional code, spread over the channel frame.
class CodedEncoder final : public FrameEncoder {
 public:
  explicit CodedEncoder(const CodedLink& link) : link_(link) {}
  int frame_bits() const override { return link_.channel_bits(); }
  void encode(const GuideView& view, BitFrame& out) override;

 private:
  CodedLink link_;
  BitFrame coded_;
};

class Guide {
 public:
  Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies);  // the paper's frame
  Guide(std::unique_ptr<FrameEncoder> encoder, std::unique_ptr<CopyPolicy> copies);

  // The frame for this step.
  const BitFrame& frame(const GuideView& view);
  int frame_bits() const { return encoder_->frame_bits(); }
  int copies() const { return copies_->copies(); }
  void on_adjust(int copies) { copies_->on_adjust(copies); }

 private:
  std::unique_ptr<FrameEncoder> encoder_;
  std::unique_ptr<CopyPolicy> copies_;
  BitFrame frame_;
};

}  // namespace gs
