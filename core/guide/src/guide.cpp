#include "gs/guide/guide.h"

namespace gs {

void CodedEncoder::encode(const GuideView& view, BitFrame& out) {
  link_.codeword(view.observation, view.items_in_play, coded_);
  link_.spread(coded_, out);
}

Guide::Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies)
    : Guide(std::make_unique<PaperEncoder>(layout), std::move(copies)) {}

Guide::Guide(std::unique_ptr<FrameEncoder> encoder, std::unique_ptr<CopyPolicy> copies)
    : encoder_(std::move(encoder)), copies_(std::move(copies)) {}

const BitFrame& Guide::frame(const GuideView& view) {
  encoder_->encode(view, frame_);
  return frame_;
}

}  // namespace gs
