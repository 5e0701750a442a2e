#include "roll.h"

namespace gs::node {

Roll Roll::of_scouts(int scouts) {
  std::vector<uint16_t> ids;
  for (int id = 1; id <= scouts; ++id) ids.push_back(static_cast<uint16_t>(id));
  return Roll(std::move(ids));
}

bool Roll::waiting(const std::function<bool(uint16_t)>& heard_this_step) const {
  for (uint16_t p : parties_)
    if (!heard_this_step(p) && !silent_.count(p)) return true;
  return false;
}

std::vector<uint16_t> Roll::time_out(const std::function<bool(uint16_t)>& heard_this_step) {
  std::vector<uint16_t> newly;
  for (uint16_t p : parties_)
    if (!heard_this_step(p) && silent_.insert(p).second) newly.push_back(p);
  return newly;
}

}  // namespace gs::node
