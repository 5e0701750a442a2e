#pragma once
// gs-record's output: the MCAP file being written (a JSON Schema per wire type, a
// channel per topic with its QoS), samples from any DDS thread, one at a time;
// written to FILE.tmp and renamed at the end.
#include <cstdint>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "gs/record/mcap.h"
#include "gs/record/run_topics.h"

namespace gs::record_cli {

class Recording {
 public:
  explicit Recording(const std::string& path);
  uint16_t channel(const record::RunTopic& t);
  // At `time` (default: now). Log times never go back, even if the wall clock does:
  // readers expect them ordered.
  void add(uint16_t channel, const std::string& json, uint64_t time = 0);
  // The summary and footer, then the rename: a reader never sees half a file.
  void finish();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  std::mutex mutex_;
  std::optional<record::McapWriter> writer_;
  std::map<int, uint16_t> schemas_;
  uint64_t last_ = 0;
  bool closed_ = false;
};

}  // namespace gs::record_cli
