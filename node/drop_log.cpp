#include "drop_log.h"

namespace gs::node {

void DropLog::drop(Context& cx, const std::string& topic, const std::string& why) {
  const std::string field = why.substr(0, why.find(':'));
  const long n = ++counts_[topic + " (" + field + ")"];
  ++total_;
  if (n <= 3 || n % 1000 == 0) cx.log("dropped a sample on %s: %s (%ld of this kind)", topic.c_str(), why.c_str(), n);
}

std::string DropLog::summary() const {
  if (counts_.empty()) return "none";
  std::string out;
  for (const auto& [kind, n] : counts_) out += (out.empty() ? "" : ", ") + std::to_string(n) + " on " + kind;
  return out;
}

}  // namespace gs::node
