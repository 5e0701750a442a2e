#include "gs/base/geometry.h"

namespace gs {

const char* action_name(Action a) {
  switch (a) {
    case Action::Up: return "up";
    case Action::Left: return "left";
    case Action::Right: return "right";
    case Action::Down: return "down";
    case Action::Stay: return "stay";
  }
  return "?";
}

}  // namespace gs
