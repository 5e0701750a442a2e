#include "gs/guide/guide.h"

namespace gs {

Guide::Guide(const FrameLayout& layout, std::unique_ptr<CopyPolicy> copies)
    : layout_(layout), copies_(std::move(copies)) {}

const BitFrame& Guide::frame(const Fields& observation, int reward) {
  encode_frame(layout_, observation, reward, frame_);
  return frame_;
}

}  // namespace gs
