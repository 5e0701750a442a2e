#pragma once
// A scout, by construction blind: its only inputs are the copies of the guide's
// frame that crossed the link, broadcast copy adjustments, and episode start.
// It cannot reach the world: this library does not link gs_world.
#include <memory>

#include "gs/base/spec.h"
#include "gs/link/bits.h"
#include "gs/link/codec.h"
#include "gs/link/copy_policy.h"
#include "gs/scout/policy.h"
#include "gs/scout/recoverer.h"

namespace gs {

struct ScoutLink {
  FrameLayout layout;
  bool recover = true;  // run the Message Recoverer on frames that fail the check
  RecovererParams recoverer;
};

struct ScoutCounters {
  long frames = 0;    // voted frames
  long failures = 0;  // of those, failed the check
  long erasures = 0;  // steps acted on without a frame
};

class Scout {
 public:
  Scout(const WorldSpec& shape, int index, const ScoutLink& link, std::unique_ptr<CopyPolicy> copies,
        std::unique_ptr<Policy> policy);

  int index() const { return index_; }
  void begin_episode(uint64_t episode);

  // One step: vote over the copies received, check, recover, act. Returns the
  // action and sets pending_adjust() when this scout wants V changed.
  Action act(const BitFrame* copies, int count);

  // One step whose frame never came (the link is down): act on what the recoverer
  // makes of the last message, as on a frame that failed its check.
  Action act_on_erasure();

  // The V this scout broadcasts after its last act(), or 0.
  int pending_adjust() const { return pending_adjust_; }
  void on_adjust(int copies) { copies_->on_adjust(copies); }
  int copies() const { return copies_->copies(); }  // V as this scout's policy has it

  const Message& last_message() const { return message_; }
  const ScoutCounters& counters() const { return counters_; }

 private:
  Action decide(bool passed);  // recover (if on), then ask the policy

  int index_;
  ScoutLink link_;
  std::unique_ptr<CopyPolicy> copies_;
  std::unique_ptr<Policy> policy_;
  MessageRecoverer recoverer_;
  BitFrame voted_;
  Message message_;
  Fields used_;  // the fields acted on: the message, recovered
  int pending_adjust_ = 0;
  ScoutCounters counters_;
};

}  // namespace gs
