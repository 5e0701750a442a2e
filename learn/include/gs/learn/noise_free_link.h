#pragma once
// What a scout receives while training: the guide's frame for the world's state
// and the last reward, decoded, over a link with no noise (the codec runs, so the
// observation is exactly the one a deployed scout decodes at p = 0).
#include "gs/guide/guide.h"
#include "gs/link/codec.h"
#include "gs/world/world.h"

namespace gs {

class NoiseFreeLink {
 public:
  explicit NoiseFreeLink(const WorldSpec& spec);

  // Reuses out's storage.
  void receive(const World& world, int reward, Message& out);

 private:
  FrameLayout layout_;
  Guide guide_;
  Fields observation_;
};

}  // namespace gs
