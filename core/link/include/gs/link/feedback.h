#pragma once
// What a scout broadcasts after each frame, to the guide and its peers, on the
// noise-free feedback the paper's adaptive voting already uses: a new V, and
// whether it knows the episode's state (its lock).

namespace gs {

struct Feedback {
  int copies = 0;      // the new V, or 0 to keep V
  bool locked = true;  // it knows the episode's state (receivers that never lock: always)
};

}  // namespace gs
