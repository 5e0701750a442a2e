#pragma once
// The env server's journal: one line per finished episode, appended and flushed as
// it finishes, after a header naming the run. A restarted env server reads it and
// goes on from the next episode, so a crash neither redoes nor loses an episode.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "episode_store.h"

namespace gs {

class Journal {
 public:
  // Opens (or creates) path for a run described by `run` (one line of JSON that must
  // match the header of an existing journal). Returns the episodes already done, in
  // order. A torn last line (a crash mid-write) is discarded. Throws
  // std::runtime_error naming the file and line when it is not this run's journal.
  std::vector<EpisodeRecord> open(const std::string& path, const std::string& run);
  void append(const EpisodeRecord& r);  // written and flushed before it returns
  ~Journal();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// The journal as the env server node's store.
class JournalStore : public EpisodeStore {
 public:
  explicit JournalStore(std::string path) : path_(std::move(path)) {}
  std::vector<EpisodeRecord> open(const std::string& run) override { return journal_.open(path_, run); }
  void append(const EpisodeRecord& r) override { journal_.append(r); }

 private:
  std::string path_;
  Journal journal_;
};

}  // namespace gs
