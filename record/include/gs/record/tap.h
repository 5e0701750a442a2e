#pragma once
// A process's own recording (launch/run --record): every sample it writes, at the
// moment it writes it, appended in a compact binary form (each field by its table,
// little-endian) that costs the process a copy, not an encoding, and costs the run
// no extra DDS reader. gs-record --merge turns the taps of a run's processes into one
// MCAP file, as gs-record would have written it by subscribing, but with every
// sample its writer wrote, stamped when it was written.
//
// File: the magic "GSTAP1\n\0", then records: 1 topic (u16 id, u16 length, name),
// 2 sample (u64 time ns, u16 topic id, u8 wire type, u32 length, fields).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <string>

#include "gs/transport/participant.h"
#include "gs/transport/wire_types.h"

namespace gs::record {

class TapWriter {
 public:
  // Opens `path`, or, if it exists (a restarted process), path.1, path.2, ... so
  // nothing is appended after a torn record. Throws std::runtime_error naming it.
  explicit TapWriter(const std::string& path);
  ~TapWriter();  // flushes
  TapWriter(const TapWriter&) = delete;
  TapWriter& operator=(const TapWriter&) = delete;

  // Any thread. Times never go back within a tap (the wall clock may).
  void add(const std::string& topic, transport::WireType type, const void* sample);
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, uint16_t> topics_;
  std::string buffer_;
  uint64_t last_ = 0;
};

struct TapRecord {
  uint64_t time_ns = 0;
  std::string topic;
  wire::Sample sample;
};

// Reads a tap record by record, streaming (a merge holds one record of each tap). A
// truncated last record (a process killed while it wrote) ends the file; anything
// else wrong is a std::runtime_error naming the file and the offset.
class TapReader {
 public:
  explicit TapReader(const std::string& path);
  bool next(TapRecord& out);  // false at the end
  bool truncated() const { return truncated_; }

 private:
  bool read(size_t n);

  std::string path_;
  std::ifstream in_;
  std::string buffer_;
  uint64_t at_ = 0;  // the offset of the next byte
  std::map<uint16_t, std::string> topics_;
  bool truncated_ = false;
};

}  // namespace gs::record
