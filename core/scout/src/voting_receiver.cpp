#include "gs/scout/voting_receiver.h"

#include "gs/link/vote.h"

namespace gs {

VotingReceiver::VotingReceiver(const WorldSpec& shape, int index, const ScoutLink& link)
    : link_(link), recoverer_(shape, index, link.recoverer) {}

void VotingReceiver::begin_episode(uint64_t /*episode*/) {
  recoverer_.reset();
  message_.fields.clear();
}

bool VotingReceiver::receive(const BitFrame* copies, const BitFrame* erased, int count) {
  if (erased) majority_vote(copies, erased, count, voted_);
  else majority_vote(copies, count, voted_);
  decode_frame(link_.layout, voted_, message_);
  passed_ = message_.verdict != Verdict::Failed;
  return passed_;
}

void VotingReceiver::receive_erasure() {
  if (message_.fields.empty()) message_.fields.assign(static_cast<size_t>(link_.layout.fields), 0);
  message_.verdict = Verdict::Failed;
  passed_ = false;
}

const Fields* VotingReceiver::observation() {
  if (!link_.recover) return &message_.fields;
  recoverer_.recover(message_, used_);  // into a member: no allocation per step
  return &used_;
}

void VotingReceiver::acted(Action taken) {
  if (link_.recover) recoverer_.remember(used_, passed_, taken);
}

}  // namespace gs
