#include "gs/guide/guide.h"

#include "gs/link/vote.h"

namespace gs {

void PaperEncoder::encode(const GuideView& view, int copies, BitFrame* out) {
  encode_frame(layout_, view.observation, view.reward, out[0]);
  for (int c = 1; c < copies; ++c) out[c] = out[0];
}

void CodedEncoder::encode(const GuideView& view, int copies, BitFrame* out) {
  link_.codeword(view.observation, view.items_in_play, coded_);
  link_.spread(coded_, copies, out);
}

Guide::Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies)
    : Guide(std::make_unique<PaperEncoder>(layout), std::move(copies)) {}

Guide::Guide(std::unique_ptr<FrameEncoder> encoder, std::unique_ptr<CopyPolicy> copies)
    : encoder_(std::move(encoder)), copies_(std::move(copies)), frames_(kMaxCopies) {}

const BitFrame* Guide::frames(const GuideView& view) {
  encoder_->encode(view, copies(), frames_.data());
  return frames_.data();
}

void Guide::on_feedback(int scout, const Feedback& f) {
  if (f.copies != 0) copies_->on_adjust(f.copies);
  copies_->on_lock(scout, f.locked);
}

}  // namespace gs
