#pragma once
// A scout, by construction blind: its only inputs are the copies of the guide's
// frame that crossed the link, its peers' broadcasts, and episode start.
// It cannot reach the world: this library does not link gs_world.
#include <memory>

#include "gs/base/spec.h"
#include "gs/link/bits.h"
#include "gs/link/copy_policy.h"
#include "gs/link/feedback.h"
#include "gs/scout/policy.h"
#include "gs/scout/receiver.h"
#include "gs/scout/voting_receiver.h"

namespace gs {

struct ScoutCounters {
  long frames = 0;    // frames received
  long failures = 0;  // of those, failed the check
  long erasures = 0;  // steps acted on without a frame
  long holds = 0;     // steps held still, waiting for every scout's lock
  long losses = 0;    // locks lost (the team syncs again)
};

class Scout {
 public:
  // The paper's scout: majority vote, check, Message Recoverer.
  Scout(const WorldSpec& shape, int index, const ScoutLink& link, std::unique_ptr<CopyPolicy> copies,
        std::unique_ptr<Policy> policy);
  // policy may be null: the scout's actions are then always chosen (decide(chosen)).
  Scout(int index, std::unique_ptr<Receiver> receiver, std::unique_ptr<CopyPolicy> copies,
        std::unique_ptr<Policy> policy);

  int index() const { return index_; }
  int frame_bits() const { return receiver_->frame_bits(); }
  void begin_episode(uint64_t episode);

  // A step in two halves, so that feedback can cross between them: take the
  // frame (or its absence), then decide.
  void receive(const BitFrame* copies, int count, const BitFrame* erased = nullptr);
  void receive_erasure();
  const Feedback& feedback() const { return feedback_; }
  void on_peer_feedback(int scout, const Feedback& f);
  // What the scout acts on this step, once its frame is in (nullptr: it holds
  // still, waiting for the team's lock). The receiver is asked once per step.
  const Fields* observation();
  // The reward this step's frame carried, as the receiver decoded it (what a scout
  // training through the channel learns from).
  int reward() const { return receiver_->reward(); }
  // The step's action by the scout's own policy, or an outside chooser's (a
  // learner's; STAY while the scout holds either way). The receiver hears it.
  Action decide();
  Action decide(Action chosen);

  // Both halves at once, where peers' feedback arrives between steps (processes).
  Action act(const BitFrame* copies, int count, const BitFrame* erased = nullptr) {
    receive(copies, count, erased);
    return decide();
  }
  Action act_on_erasure() {
    receive_erasure();
    return decide();
  }

  bool last_passed() const { return last_passed_; }  // this step's frame passed its check
  void on_adjust(int copies) { copies_->on_adjust(copies); }
  int copies() const { return copies_->copies(); }  // V as this scout's policy has it
  const ScoutCounters& counters() const { return counters_; }

 private:
  void take_feedback(int copies);  // what this step's broadcast says, after the frame or its absence
  Action take(Action chosen);      // acts (STAY while holding) and tells the receiver

  int index_;
  std::unique_ptr<Receiver> receiver_;
  std::unique_ptr<CopyPolicy> copies_;
  std::unique_ptr<Policy> policy_;
  Feedback feedback_;
  bool last_passed_ = false;
  bool observed_ = false;  // observation_ holds this step's receiver observation
  const Fields* observation_ = nullptr;
  ScoutCounters counters_;
};

}  // namespace gs
