#pragma once
// The guide's side of the link: it sees the observation and the team reward,
// encodes them into a frame, and says how many copies to send. It never moves.
#include <memory>
#include <vector>

#include "gs/link/bits.h"
#include "gs/link/codec.h"
#include "gs/link/coded_link.h"
#include "gs/link/copy_policy.h"
#include "gs/link/feedback.h"

namespace gs {

// What the guide knows of a step: the observation o_t, the reward r_t of the last
// transition (0 at an episode's first step), and how many items are in play (the
// observation alone cannot say whether its zero-filled tail is a treat at (0, 0)).
struct GuideView {
  const Fields& observation;
  int reward = 0;
  int items_in_play = 0;
};

// Writes a step's V copies (the paper's: one frame V times; the coded link's: V
// blocks of one longer frame), each frame_bits() long. `team_locked`: every scout
// knows the episode's state (the coded link then sends tracking frames).
class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  virtual int frame_bits() const = 0;
  virtual void encode(const GuideView& view, int copies, bool team_locked, BitFrame* out) = 0;
};

// The paper's frame: a byte per coordinate, the reward, the check (codec.h).
class PaperEncoder final : public FrameEncoder {
 public:
  explicit PaperEncoder(const FrameLayout& layout) : layout_(layout) {}
  int frame_bits() const override { return layout_.frame_bits(); }
  void encode(const GuideView& view, int copies, bool team_locked, BitFrame* out) override;

 private:
  FrameLayout layout_;
};

// The coded frame: compact state, convolutional code, spread over V blocks; with a
// tracking link, the scouts' cells only while the whole team is locked.
class CodedEncoder final : public FrameEncoder {
 public:
  CodedEncoder(const CodedLink& link, const CodedLink* tracking);
  int frame_bits() const override { return link_.block_bits(); }
  void encode(const GuideView& view, int copies, bool team_locked, BitFrame* out) override;

 private:
  CodedLink link_;
  std::unique_ptr<CodedLink> tracking_;
  BitFrame coded_;
};

class Guide {
 public:
  Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies);  // the paper's frame
  Guide(std::unique_ptr<FrameEncoder> encoder, std::unique_ptr<CopyPolicy> copies);

  void begin_episode() { copies_->begin_episode(); }
  // This step's copies(), frame_bits() each.
  const BitFrame* frames(const GuideView& view);
  int frame_bits() const { return encoder_->frame_bits(); }
  int copies() const { return copies_->copies(); }
  void on_adjust(int copies) { copies_->on_adjust(copies); }
  // A scout's feedback after a frame: its V broadcast and its lock.
  void on_feedback(int scout, const Feedback& f);

 private:
  std::unique_ptr<FrameEncoder> encoder_;
  std::unique_ptr<CopyPolicy> copies_;
  std::vector<BitFrame> frames_;
};

}  // namespace gs
