#pragma once
// The coded link without belief (mode `coded`): each step's blocks alone are
// gathered and Viterbi-decoded; a frame that passes the CRC-16 is the observation,
// one that does not goes to the paper's Message Recoverer, as a failed frame does
// in the paper's scout. It shows what the code buys before belief tracking.
#include <vector>

#include "gs/link/codec.h"
#include "gs/link/coded_link.h"
#include "gs/link/convolutional.h"
#include "gs/scout/receiver.h"
#include "gs/scout/recoverer.h"

namespace gs {

class CodedReceiver final : public Receiver {
 public:
  CodedReceiver(const WorldSpec& shape, int index, const CodedLink& link, const RecovererParams& recoverer);

  void begin_episode(uint64_t episode) override;
  int frame_bits() const override { return link_.block_bits(); }
  bool receive(const BitFrame* copies, const BitFrame* erased, int count) override;
  void receive_erasure() override;
  const Fields* observation() override;
  void acted(Action taken) override;

 private:
  CodedLink link_;
  ViterbiDecoder decoder_;
  MessageRecoverer recoverer_;
  std::vector<int> soft_;
  BitFrame decoded_;
  CompactState state_;
  Message message_;
  Fields used_;
  bool passed_ = false;
  int fields_;
};

}  // namespace gs
