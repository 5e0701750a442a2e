#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>
#include <tuple>

#include "bytes.h"
#include "gs/record/mcap.h"

namespace gs::record {

using bytes::put;
using bytes::put_record;
using bytes::put_string;

std::string op_name(uint8_t op) {
  static const std::map<uint8_t, const char*> names = {
      {0x01, "Header"},     {0x02, "Footer"},          {0x03, "Schema"},     {0x04, "Channel"},
      {0x05, "Message"},    {0x06, "Chunk"},           {0x07, "MessageIndex"}, {0x08, "ChunkIndex"},
      {0x09, "Attachment"}, {0x0A, "AttachmentIndex"}, {0x0B, "Statistics"}, {0x0C, "Metadata"},
      {0x0D, "MetadataIndex"}, {0x0E, "SummaryOffset"}, {0x0F, "DataEnd"}};
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", op);
  const auto it = names.find(op);
  return std::string(it == names.end() ? "unknown" : it->second) + " (" + hex + ")";
}

uint32_t crc32(const void* data, size_t size, uint32_t crc) {
  static const auto table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  const auto* p = static_cast<const uint8_t*>(data);
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void append_header(std::string& out, const Header& h) {
  std::string body;
  put_string(body, h.profile);
  put_string(body, h.library);
  put_record(out, static_cast<uint8_t>(Op::Header), body);
}

void append_schema(std::string& out, const Schema& s) {
  std::string body;
  put<uint16_t>(body, s.id);
  put_string(body, s.name);
  put_string(body, s.encoding);
  put_string(body, s.data);
  put_record(out, static_cast<uint8_t>(Op::Schema), body);
}

void append_channel(std::string& out, const Channel& c) {
  std::string body;
  put<uint16_t>(body, c.id);
  put<uint16_t>(body, c.schema_id);
  put_string(body, c.topic);
  put_string(body, c.message_encoding);
  bytes::put_map(body, c.metadata, [](std::string& o, const std::string& k, const std::string& v) {
    put_string(o, k);
    put_string(o, v);
  });
  put_record(out, static_cast<uint8_t>(Op::Channel), body);
}

void append_message(std::string& out, const Message& m) {
  out.push_back(static_cast<char>(Op::Message));
  put<uint64_t>(out, 2 + 4 + 8 + 8 + m.data.size());  // no copy of the payload into a body first
  put<uint16_t>(out, m.channel_id);
  put<uint32_t>(out, m.sequence);
  put<uint64_t>(out, m.log_time);
  put<uint64_t>(out, m.publish_time);
  out += m.data;
}

void append_statistics(std::string& out, const Statistics& s) {
  std::string body;
  put<uint64_t>(body, s.message_count);
  put<uint16_t>(body, s.schema_count);
  put<uint32_t>(body, s.channel_count);
  put<uint32_t>(body, 0);  // attachments
  put<uint32_t>(body, 0);  // metadata
  put<uint32_t>(body, s.chunk_count);
  put<uint64_t>(body, s.message_start_time);
  put<uint64_t>(body, s.message_end_time);
  bytes::put_map(body, s.channel_message_counts, [](std::string& o, uint16_t k, uint64_t v) {
    put<uint16_t>(o, k);
    put<uint64_t>(o, v);
  });
  put_record(out, static_cast<uint8_t>(Op::Statistics), body);
}

void append_data_end(std::string& out, uint32_t data_section_crc) {
  std::string body;
  put<uint32_t>(body, data_section_crc);
  put_record(out, static_cast<uint8_t>(Op::DataEnd), body);
}

McapWriter::McapWriter(std::ostream& out, Header header, size_t chunk_bytes) : out_(out), chunk_bytes_(chunk_bytes) {
  std::string start(kMagic, kMagicSize);
  append_header(start, header);
  emit(start);
}

void McapWriter::emit(const std::string& b) {
  out_.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!out_) throw std::runtime_error("MCAP writer: the write failed (disk full?)");
  data_crc_ = crc32(b.data(), b.size(), data_crc_);
  position_ += b.size();
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  flush_chunk();
  Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  std::string rec;
  append_schema(rec, s);
  emit(rec);
  schemas_.push_back(s);
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
  return s.id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) throw std::invalid_argument("MCAP writer: channel " + topic + ": no schema " + std::to_string(schema_id));
  flush_chunk();
  Channel c{static_cast<uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata};
  std::string rec;
  append_channel(rec, c);
  emit(rec);
  channels_.push_back(c);
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  stats_.channel_message_counts[c.id] = 0;
  return c.id;
}

void McapWriter::write(uint16_t channel_id, uint64_t log_time, uint64_t publish_time, const std::string& data) {
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument("MCAP writer: no channel " + std::to_string(channel_id));
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  append_message(chunk_, {channel_id, sequences_[channel_id]++, log_time, publish_time, data});
  stats_.message_start_time = stats_.message_count ? std::min(stats_.message_start_time, log_time) : log_time;
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex index{chunk_start_, chunk_end_, position_, 0, {}, 0, chunk_.size()};
  std::string rec;
  rec.push_back(static_cast<char>(Op::Chunk));
  put<uint64_t>(rec, 8 + 8 + 8 + 4 + 4 + 8 + chunk_.size());
  put<uint64_t>(rec, chunk_start_);
  put<uint64_t>(rec, chunk_end_);
  put<uint64_t>(rec, chunk_.size());  // uncompressed size: chunks are stored as they are
  put<uint32_t>(rec, crc32(chunk_.data(), chunk_.size()));
  put_string(rec, "");  // compression: none
  put<uint64_t>(rec, chunk_.size());
  rec += chunk_;
  index.length = rec.size();
  emit(rec);
  // One Message Index per channel, right after its chunk: (log time, offset in the chunk's records).
  for (const auto& [channel, entries] : chunk_index_) {
    std::string body;
    put<uint16_t>(body, channel);
    put<uint32_t>(body, static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      put<uint64_t>(body, time);
      put<uint64_t>(body, offset);
    }
    std::string mi;
    put_record(mi, static_cast<uint8_t>(Op::MessageIndex), body);
    index.index_offsets[channel] = position_;
    index.index_length += mi.size();
    emit(mi);
  }
  chunks_.push_back(index);
  stats_.chunk_count = static_cast<uint32_t>(chunks_.size());
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::write_summary() {
  // Each group's place, for the Summary Offset records that let a reader jump to it.
  std::string s;
  std::vector<std::tuple<uint8_t, uint64_t, uint64_t>> groups;
  const uint64_t summary_start = position_;
  auto group = [&](Op op, const std::function<void()>& add) {
    const size_t before = s.size();
    add();
    if (s.size() > before) groups.emplace_back(static_cast<uint8_t>(op), summary_start + before, s.size() - before);
  };
  group(Op::Schema, [&] { for (const auto& x : schemas_) append_schema(s, x); });
  group(Op::Channel, [&] { for (const auto& x : channels_) append_channel(s, x); });
  group(Op::Statistics, [&] { append_statistics(s, stats_); });
  group(Op::ChunkIndex, [&] {
    for (const auto& c : chunks_) {
      std::string body;
      put<uint64_t>(body, c.start_time);
      put<uint64_t>(body, c.end_time);
      put<uint64_t>(body, c.offset);
      put<uint64_t>(body, c.length);
      bytes::put_map(body, c.index_offsets, [](std::string& o, uint16_t k, uint64_t v) {
        put<uint16_t>(o, k);
        put<uint64_t>(o, v);
      });
      put<uint64_t>(body, c.index_length);
      put_string(body, "");
      put<uint64_t>(body, c.records_size);  // compressed size: the same, uncompressed
      put<uint64_t>(body, c.records_size);
      put_record(s, static_cast<uint8_t>(Op::ChunkIndex), body);
    }
  });
  const uint64_t offsets_start = summary_start + s.size();
  for (const auto& [op, start, length] : groups) {
    std::string body;
    put<uint8_t>(body, op);
    put<uint64_t>(body, start);
    put<uint64_t>(body, length);
    put_record(s, static_cast<uint8_t>(Op::SummaryOffset), body);
  }
  s.push_back(static_cast<char>(Op::Footer));
  put<uint64_t>(s, 8 + 8 + 4);
  put<uint64_t>(s, summary_start);
  put<uint64_t>(s, offsets_start);
  put<uint32_t>(s, crc32(s.data(), s.size()));  // the summary through the footer's previous field
  s.append(kMagic, kMagicSize);
  emit(s);
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  std::string end;
  append_data_end(end, data_crc_);  // the CRC of every byte before this record
  emit(end);
  write_summary();
  out_.flush();
  if (!out_) throw std::runtime_error("MCAP writer: the final flush failed (disk full?)");
}

}  // namespace gs::record
