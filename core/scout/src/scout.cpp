#include "gs/scout/scout.h"

#include "gs/link/vote.h"

namespace gs {

Scout::Scout(const WorldSpec& shape, int index, const ScoutLink& link, std::unique_ptr<CopyPolicy> copies,
             std::unique_ptr<Policy> policy)
    : index_(index),
      link_(link),
      copies_(std::move(copies)),
      policy_(std::move(policy)),
      recoverer_(shape, index, link.recoverer) {}

void Scout::begin_episode(uint64_t episode) {
  recoverer_.reset();
  message_.fields.clear();
  policy_->begin_episode(episode);
  pending_adjust_ = 0;
}

Action Scout::act(const BitFrame* copies, int count) {
  majority_vote(copies, count, voted_);
  decode_frame(link_.layout, voted_, message_);
  const bool passed = message_.verdict != Verdict::Failed;
  ++counters_.frames;
  counters_.failures += passed ? 0 : 1;
  pending_adjust_ = copies_->on_voted(passed);
  return decide(passed);
}

Action Scout::act_on_erasure() {
  ++counters_.erasures;
  pending_adjust_ = 0;
  if (message_.fields.empty()) message_.fields.assign(static_cast<size_t>(link_.layout.fields), 0);
  message_.verdict = Verdict::Failed;
  return decide(false);
}

Action Scout::decide(bool passed) {
  if (!link_.recover) return policy_->act(message_.fields);
  recoverer_.recover(message_, used_);  // into a member: no allocation per step
  const Action action = policy_->act(used_);
  recoverer_.remember(used_, passed, action);
  return action;
}

}  // namespace gs
