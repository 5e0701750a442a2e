#pragma once
// The scouts' Message Recoverer (§6.2.2, Algorithm 3), for M scouts and T items.
// A scout sees only what crossed the link (the voted, decoded message and its
// check), its own actions and the episode's start: from those it repairs a
// message whose check failed before acting on it.
//
// Per received message (seed-facts.md, "Message Recoverer"):
//  - Anchors, always: the guide cell (2 fields) and the item tuple (all 2T item
//    fields as one key) are counted, by valid_weight if the check passed (or the
//    link has no check), by 1 if it failed. The anchor is the most counted key,
//    the first seen on ties. Guide and items never move, so the anchor is the best
//    guess of the true value.
//  - Only when the check failed: guide and items become their anchors; the recall
//    entry r is the most recent remembered step whose check passed, among the last
//    `history` steps.
//      Own cell: r's own cell, replayed through the own actions taken at steps
//      r, r+1, ..., t-1 (walls only: the recoverer cannot know of agent
//      collisions). With no r, one-step recall: the most recent entry's own cell
//      moved by that entry's action. With no history at all, as received.
//      Every other scout j: with r, r's cell of j, walked greedily for t - r steps
//      toward the anchored item nearest to that cell (Euclidean; first item on
//      ties); each step takes, of Up, Left, Right, Down, Stay in that order, the
//      first whose cell is nearest the target. With no r, as received.
//  - Every field not named above stays as received.
//
// Step counts. Entry r's fields are the state at step r and its action moved the
// scout to step r+1; the message being recovered is for step t, and the history
// holds steps t-k..t-1 (k <= history). So the own replay applies t - r actions
// (every entry from r to the newest), and the other scouts walk the same t - r
// steps, the report's "t-r". This is the seed's rule as seed-facts.md states it.
// Ambiguities resolved: the seed's code (which also sends the next state) counts
// the others' steps its own way and aims them at the treat farther from the own
// scout, hard-coded for 2 scouts and 2 treats; we follow the report (t - r steps,
// each scout toward the item nearest to it). Algorithm 3 counts
// each item separately (L_j); the seed's code and seed-facts.md count the whole
// tuple, which is what we do. In FindingTreat an eaten treat leaves the tuple
// (its slot is zero-filled), so the item anchor lags until the new tuple
// outweighs the old one, as in the seed.
//
// Received bytes may be garbage (off the grid). They are never clamped: distances
// use them as they are, and a cell off the grid has no moves (it stays put).
#include <cstdint>
#include <vector>

#include "gs/base/geometry.h"
#include "gs/base/spec.h"
#include "gs/link/codec.h"

namespace gs {

struct RecovererParams {
  int history = 20;      // H: steps remembered for recall (>= 0)
  int valid_weight = 3;  // C: anchor weight of a message whose check passed (>= 1)
};

// Counts of fixed-width byte keys, in first-seen order. An episode sees few
// distinct keys (at most one per message), so a flat scan beats a map, and only
// a new key allocates (and not even then once the storage has grown).
class AnchorTally {
 public:
  explicit AnchorTally(int key_bytes);

  void clear();  // keeps the storage
  void add(const uint8_t* key, int weight);
  // The most counted key, the first seen on ties; nullptr before the first add.
  const uint8_t* anchor() const;

 private:
  int key_bytes_;
  std::vector<uint8_t> keys_;  // key i at [i * key_bytes_, (i + 1) * key_bytes_)
  std::vector<int> counts_;
  int anchor_ = -1;  // index of the anchor key
};

class MessageRecoverer {
 public:
  // self_index is 0-based (the scout with id self_index + 1 on the link). Throws
  // std::invalid_argument for an invalid shape, index or params.
  MessageRecoverer(const WorldSpec& shape, int self_index, RecovererParams params);

  void reset();  // episode start: forget anchors and history

  // The voted, decoded message of this step -> the fields to act on (same size).
  // Always updates the anchors first; rewrites fields only when the check failed.
  // Throws std::invalid_argument if the message has the wrong number of fields.
  Fields recover(const Message& received);
  // The same, into out's storage (no allocation once out has grown).
  void recover(const Message& received, Fields& out);

  // After acting: remember the fields acted on, whether this step's check passed,
  // and the action taken. The oldest entry goes once `history` are held.
  void remember(const Fields& used, bool check_passed, Action taken);

 private:
  // Entry k of the history, oldest first (0 <= k < history_size_).
  int slot(int k) const;
  Cell cell_at(int k, int field) const;

  WorldSpec shape_;
  int self_index_;
  RecovererParams params_;
  int field_count_;
  AnchorTally guide_anchor_;
  AnchorTally item_anchor_;
  // A ring of params_.history entries; history_next_ is the slot written next.
  std::vector<uint8_t> history_fields_;  // field_count_ bytes per slot
  std::vector<uint8_t> history_passed_;
  std::vector<Action> history_actions_;
  int history_size_ = 0;
  int history_next_ = 0;
};

}  // namespace gs
