#include "gs/guide/guide.h"

#include "gs/link/vote.h"

namespace gs {

void PaperEncoder::encode(const GuideView& view, int copies, bool, BitFrame* out) {
  encode_frame(layout_, view.observation, view.reward, out[0]);
  for (int c = 1; c < copies; ++c) out[c] = out[0];
}

CodedEncoder::CodedEncoder(const CodedLink& link, const CodedLink* tracking)
    : link_(link), tracking_(tracking ? std::make_unique<CodedLink>(*tracking) : nullptr) {}

void CodedEncoder::encode(const GuideView& view, int copies, bool team_locked, BitFrame* out) {
  CodedLink& link = team_locked && tracking_ ? *tracking_ : link_;
  link.codeword(view.observation, view.items_in_play, coded_);
  link.spread(coded_, copies, out);
}

Guide::Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies)
    : Guide(std::make_unique<PaperEncoder>(layout), std::move(copies)) {}

Guide::Guide(std::unique_ptr<FrameEncoder> encoder, std::unique_ptr<CopyPolicy> copies)
    : encoder_(std::move(encoder)), copies_(std::move(copies)), frames_(kMaxCopies) {}

const BitFrame* Guide::frames(const GuideView& view) {
  encoder_->encode(view, copies(), copies_->team_locked(), frames_.data());
  return frames_.data();
}

void Guide::on_feedback(int scout, const Feedback& f) {
  if (f.copies != 0) copies_->on_adjust(f.copies);
  copies_->on_lock(scout, f.locked);
}

}  // namespace gs
