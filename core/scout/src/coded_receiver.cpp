#include "gs/scout/coded_receiver.h"

#include <algorithm>

namespace gs {

CodedReceiver::CodedReceiver(const WorldSpec& shape, int index, const CodedLink& link, const RecovererParams& recoverer)
    : link_(link),
      decoder_(link.layout().frame_bits()),
      recoverer_(shape, index, recoverer),
      soft_(static_cast<size_t>(link.coded_bits())),
      fields_(shape.field_count()) {}

void CodedReceiver::begin_episode(uint64_t /*episode*/) {
  recoverer_.reset();
  message_.fields.assign(static_cast<size_t>(fields_), 0);
}

bool CodedReceiver::receive(const BitFrame* copies, const BitFrame* erased, int count) {
  std::fill(soft_.begin(), soft_.end(), 0);
  link_.gather(copies, erased, count, soft_.data());
  decoder_.decode(soft_.data(), decoded_);
  passed_ = decode_compact(link_.layout(), decoded_, state_);
  // A frame that fails keeps the last good fields: the recoverer replaces what it can.
  if (passed_) message_.fields = state_.fields;
  message_.verdict = passed_ ? Verdict::Passed : Verdict::Failed;
  return passed_;
}

void CodedReceiver::receive_erasure() {
  message_.verdict = Verdict::Failed;
  passed_ = false;
}

const Fields* CodedReceiver::observation() {
  recoverer_.recover(message_, used_);
  return &used_;
}

void CodedReceiver::acted(Action taken) { recoverer_.remember(used_, passed_, taken); }

}  // namespace gs
