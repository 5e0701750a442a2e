#pragma once
// What a node refused from the wire, counted by topic and field, so a rogue or
// broken peer shows in the log ("dropped 12 on gs/link/copy_adjust: copies") without
// flooding it: the first three of each kind are logged, then every thousandth.
#include <map>
#include <string>

#include "machine.h"

namespace gs::node {

class DropLog {
 public:
  // why: "field: what is wrong", e.g. "copies: 200, at most 63".
  void drop(Context& cx, const std::string& topic, const std::string& why);
  long total() const { return total_; }
  std::string summary() const;  // "3 on gs/scout/action (scout), ..." or "none"

 private:
  std::map<std::string, long> counts_;  // "topic (field)" -> count
  long total_ = 0;
};

}  // namespace gs::node
