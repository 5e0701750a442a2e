#include "recording.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "cli/main_guard.h"
#include "gs/record/wire_json.h"
#include "gs/record/wire_type.h"

namespace gs::record_cli {

namespace {

uint64_t now_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

}  // namespace

Recording::Recording(const std::string& path)
    : path_(path), tmp_(path + ".tmp"), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(tmp_ + ": cannot create");
  writer_.emplace(out_, record::Header{"guidescout", cli::version_line("gs-record")});
}

uint16_t Recording::channel(const record::RunTopic& t) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& schema = schemas_[static_cast<int>(t.type)];
  if (!schema) schema = writer_->add_schema(record::schema_name(t.type), "jsonschema", record::json_schema(t.type));
  // The QoS travels with the channel: gs-replay writes with the same.
  return writer_->add_channel(schema, t.name, "json",
                              {{"reliable", t.qos.reliable ? "true" : "false"},
                               {"transient_local", t.qos.transient_local ? "true" : "false"},
                               {"depth", std::to_string(t.qos.depth)}});
}

void Recording::add(uint16_t channel, const std::string& json, uint64_t time) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closed_) return;
  last_ = std::max(last_, time ? time : now_ns());
  writer_->write(channel, last_, last_, json);
}

void Recording::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  writer_->close();
  out_.close();
  if (!out_) throw std::runtime_error(tmp_ + ": cannot write");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw std::runtime_error(tmp_ + ": cannot rename to " + path_);
}

}  // namespace gs::record_cli
