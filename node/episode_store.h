#pragma once
// Where the env server keeps finished episodes so that a restart neither redoes nor
// loses one: a journal file in a process (env_server/journal.h), memory that outlives
// the node in a simulation.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs {

struct EpisodeRecord {
  uint32_t episode = 0;
  int steps = 0;
  bool capped = false;
  long team_return = 0;
  int missed = 0;
  uint64_t play_digest = 0;  // World::play_digest of the episode
  bool aborted = false;  // a scout was missing and the policy is to abort
};

class EpisodeStore {
 public:
  virtual ~EpisodeStore() = default;
  // The episodes already finished by the run `run` describes (one line of JSON), in
  // order. Throws std::runtime_error when the store holds another run's episodes.
  virtual std::vector<EpisodeRecord> open(const std::string& run) = 0;
  // Kept before it returns.
  virtual void append(const EpisodeRecord& r) = 0;
};

// A store in memory: a run without a journal, or a simulation's (it outlives the
// env server nodes that crash and restart on it).
class MemoryEpisodeStore : public EpisodeStore {
 public:
  std::vector<EpisodeRecord> open(const std::string& run) override {
    if (!run_.empty() && run != run_) throw std::runtime_error("the store holds another run's episodes");
    run_ = run;
    return records_;
  }
  void append(const EpisodeRecord& r) override { records_.push_back(r); }
  const std::vector<EpisodeRecord>& records() const { return records_; }

 protected:
  void lose_last() { records_.pop_back(); }  // a simulated journal that did not flush

 private:
  std::string run_;
  std::vector<EpisodeRecord> records_;
};

}  // namespace gs
