#pragma once
// How a scout turns what crossed the link into the observation it acts on: the
// paper's majority vote and Message Recoverer (VotingReceiver), or a belief over
// the world's state (gs/belief). Like the scout, a receiver sees only bits, the
// broadcasts of its peers and its own actions.
#include <cstdint>

#include "gs/base/geometry.h"
#include "gs/base/spec.h"
#include "gs/link/bits.h"

namespace gs {

class Receiver {
 public:
  virtual ~Receiver() = default;
  virtual void begin_episode(uint64_t episode) = 0;
  virtual int frame_bits() const = 0;  // bits per copy this receiver reads

  // This step's copies, and which of their bits the channel erased (null: none).
  // Returns whether the frame passed its check (true when nothing is checked).
  virtual bool receive(const BitFrame* copies, const BitFrame* erased, int count) = 0;
  // This step's frame never came (the link is down).
  virtual void receive_erasure() = 0;

  // Lock: whether the receiver knows the episode's state, broadcast after every
  // frame on the noise-free feedback the paper's copy adjustments use (a state, not
  // an event, so one lost message is mended by the next). A receiver that never
  // locks (the paper's) is always ready.
  virtual bool locked() const { return true; }
  virtual bool lost_now() const { return false; }  // lost its lock on this step's frame
  virtual void on_peer_lock(int /*scout*/, bool /*locked*/) {}

  // The observation to act on, or nullptr to hold still (STAY) this step.
  virtual const Fields* observation() = 0;
  // The team reward this step's frame carried, as decoded (the voted frame's, before
  // any repair: the recoverer mends coordinates only); 0 where frames carry none.
  virtual int reward() const { return 0; }
  virtual void acted(Action taken) = 0;
};

}  // namespace gs
