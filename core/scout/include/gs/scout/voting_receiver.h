#pragma once
// The paper's receiver (§6.2.2): bitwise majority over the copies, the frame's
// check, and the Message Recoverer for frames that fail it.
#include "gs/link/codec.h"
#include "gs/scout/receiver.h"
#include "gs/scout/recoverer.h"

namespace gs {

struct ScoutLink {
  FrameLayout layout;
  bool recover = true;  // run the Message Recoverer on frames that fail the check
  RecovererParams recoverer;
};

class VotingReceiver final : public Receiver {
 public:
  VotingReceiver(const WorldSpec& shape, int index, const ScoutLink& link);

  void begin_episode(uint64_t episode) override;
  int frame_bits() const override { return link_.layout.frame_bits(); }
  bool receive(const BitFrame* copies, const BitFrame* erased, int count) override;
  // Acts on what the recoverer makes of the last message, as on a failed frame.
  void receive_erasure() override;
  const Fields* observation() override;
  int reward() const override { return message_.reward; }
  void acted(Action taken) override;

  const Message& last_message() const { return message_; }

 private:
  ScoutLink link_;
  MessageRecoverer recoverer_;
  BitFrame voted_;
  Message message_;
  bool passed_ = false;
  Fields used_;  // the fields acted on: the message, recovered
};

}  // namespace gs
