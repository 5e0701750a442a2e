#pragma once
// Whose episode control a process obeys. START, END, NEXT and SHUTDOWN are the env
// server's alone, but without --secure any participant can write them: an outside one
// writing SHUTDOWN once stopped every process but the env server. The gate binds to
// the writer of the first such sample and refuses END, NEXT and SHUTDOWN from any other; a
// START from another writer binds to that one instead (a restarted env server goes on
// with a new writer, and its START comes first). READY and unknown kinds pass, for the
// process's own checks. This stops an outsider that only stops runs; one that forges a
// START first gets through, as any writer can without --secure, which is the defence.
#include <optional>
#include <string>

#include "gs/transport/participant.h"
#include "gs/transport/wire.h"

namespace gs::node {

class ControlGate {
 public:
  // Empty: hand the sample on. Otherwise why it is refused ("writer: ...").
  std::string admit(const wire::EpisodeControl& sample, const transport::SampleOrigin& from);

 private:
  std::optional<transport::SampleOrigin> bound_;
};

// A control sample the gate refused, as the process's handler hears of it (to count it).
struct RefusedControl {
  std::string why;
};

}  // namespace gs::node
