#include "control_gate.h"

namespace gs::node {

std::string ControlGate::admit(const wire::EpisodeControl& sample, const transport::SampleOrigin& from) {
  const auto kind = static_cast<wire::ControlKind>(sample.kind);
  const bool controls = kind == wire::ControlKind::Start || kind == wire::ControlKind::End ||
                        kind == wire::ControlKind::Next || kind == wire::ControlKind::Shutdown;
  if (!controls || (bound_ && *bound_ == from)) return {};
  if (!bound_ || kind == wire::ControlKind::Start) {
    bound_ = from;
    return {};
  }
  const char* what = kind == wire::ControlKind::End ? "an END" : kind == wire::ControlKind::Next ? "a NEXT" : "a SHUTDOWN";
  return std::string("writer: ") + what +
         " not from the env server's writer (that of the last START)";
}

}  // namespace gs::node
