#pragma once
// Whom a process waits for before it goes on with a step (the guide: every scout's
// copy-adjust signal; a belief scout: every peer's feedback). A party that misses a
// step's deadline goes silent: it is not waited for again until it is heard from,
// so one dead process costs one timeout, not one per step.
#include <functional>
#include <set>
#include <vector>

#include <cstdint>

namespace gs::node {

class Roll {
 public:
  explicit Roll(std::vector<uint16_t> parties) : parties_(std::move(parties)) {}
  static Roll of_scouts(int scouts);  // scouts 1..scouts

  // Heard from, for any step: it is waited for again.
  void heard(uint16_t party) { silent_.erase(party); }
  // Whether a party that is not silent has not been heard for this step.
  bool waiting(const std::function<bool(uint16_t)>& heard_this_step) const;
  // The step's deadline passed: those not heard go silent. Returns the newly silent.
  std::vector<uint16_t> time_out(const std::function<bool(uint16_t)>& heard_this_step);
  bool silent(uint16_t party) const { return silent_.count(party) > 0; }
  bool all_silent() const { return silent_.size() == parties_.size(); }

 private:
  std::vector<uint16_t> parties_;
  std::set<uint16_t> silent_;
};

}  // namespace gs::node
