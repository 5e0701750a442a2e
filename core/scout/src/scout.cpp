#include "gs/scout/scout.h"

#include <stdexcept>
#include <string>

namespace gs {

Scout::Scout(const WorldSpec& shape, int index, const ScoutLink& link, std::unique_ptr<CopyPolicy> copies,
             std::unique_ptr<Policy> policy)
    : Scout(index, std::make_unique<VotingReceiver>(shape, index, link), std::move(copies), std::move(policy)) {}

Scout::Scout(int index, std::unique_ptr<Receiver> receiver, std::unique_ptr<CopyPolicy> copies,
             std::unique_ptr<Policy> policy)
    : index_(index), receiver_(std::move(receiver)), copies_(std::move(copies)), policy_(std::move(policy)) {}

void Scout::begin_episode(uint64_t episode) {
  receiver_->begin_episode(episode);
  if (policy_) policy_->begin_episode(episode);
  copies_->begin_episode();
  feedback_ = {};
}

void Scout::receive(const BitFrame* copies, int count, const BitFrame* erased) {
  observed_ = false;
  last_passed_ = receiver_->receive(copies, erased, count);
  ++counters_.frames;
  counters_.failures += last_passed_ ? 0 : 1;
  take_feedback(copies_->on_voted(last_passed_));
}

void Scout::receive_erasure() {
  observed_ = false;
  ++counters_.erasures;
  receiver_->receive_erasure();
  last_passed_ = false;
  take_feedback(0);
}

void Scout::take_feedback(int copies) {
  feedback_ = {copies, receiver_->locked()};
  copies_->on_lock(index_, feedback_.locked);  // as every other party hears it
  counters_.losses += receiver_->lost_now() ? 1 : 0;
}

void Scout::on_peer_feedback(int scout, const Feedback& f) {
  if (f.copies != 0) copies_->on_adjust(f.copies);
  copies_->on_lock(scout, f.locked);
  receiver_->on_peer_lock(scout, f.locked);
}

const Fields* Scout::observation() {
  if (!observed_) {
    observation_ = receiver_->observation();
    observed_ = true;
  }
  return observation_;
}

Action Scout::decide() {
  if (!policy_) throw std::logic_error("scout " + std::to_string(index_ + 1) + " has no policy: its actions must be chosen");
  const Fields* seen = observation();
  return take(seen ? policy_->act(*seen) : Action::Stay);
}

Action Scout::decide(Action chosen) { return take(chosen); }

Action Scout::take(Action chosen) {
  const Action action = observation() ? chosen : Action::Stay;
  counters_.holds += observation() ? 0 : 1;
  receiver_->acted(action);
  observed_ = false;
  return action;
}

}  // namespace gs
