#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "gs/record/mcap.h"

namespace gs::record {

namespace {

// The fields of one record's body, each read only after its length is checked
// against the body's end; a failure names the file, the record and its offset.
class Fields {
 public:
  Fields(const std::string& b, size_t begin, size_t end, std::string where)
      : b_(b), pos_(begin), end_(end), where_(std::move(where)) {}

  template <class T>
  T get(const char* field) {
    need(sizeof(T), field);
    uint64_t v = 0;
    for (size_t i = 0; i < sizeof(T); ++i) v |= static_cast<uint64_t>(static_cast<uint8_t>(b_[pos_ + i])) << (8 * i);
    pos_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string string(const char* field) { return take(get<uint32_t>(field), field); }
  std::string take(uint64_t n, const char* field) {
    need(n, field);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // The byte range of a u32- (map, array) or u64-prefixed (chunk records) field.
  std::pair<size_t, size_t> span(uint64_t n, const char* field) {
    need(n, field);
    pos_ += n;
    return {pos_ - n, pos_};
  }
  std::string rest() { return take(end_ - pos_, "data"); }
  size_t pos() const { return pos_; }
  size_t end() const { return end_; }
  [[noreturn]] void fail(const std::string& what) const { throw McapError(where_ + ": " + what); }
  const std::string& where() const { return where_; }

 private:
  void need(uint64_t n, const char* field) const {
    if (n > end_ - pos_)
      fail(std::string("field '") + field + "' needs " + std::to_string(n) + " bytes at offset " + std::to_string(pos_) +
           ", the record has " + std::to_string(end_ - pos_) + " left");
  }
  const std::string& b_;
  size_t pos_, end_;
  std::string where_;
};

class Reader {
 public:
  Reader(const std::string& b, const std::string& name, const McapVisitor& v) : b_(b), name_(name), v_(v) {}

  void run() {
    if (b_.size() < kMagicSize || b_.compare(0, kMagicSize, kMagic, kMagicSize) != 0)
      throw McapError(name_ + ": not an MCAP file: no magic at offset 0");
    size_t off = kMagicSize;
    while (true) {
      if (off == b_.size()) throw McapError(name_ + ": truncated at offset " + std::to_string(off) + ": no Footer record");
      const auto [op, begin, end] = record_at(off, b_.size(), "");
      if (!header_seen_ && op != static_cast<uint8_t>(Op::Header))
        throw McapError(where(op, off, "") + ": the first record must be a Header");
      top_level(op, off, Fields(b_, begin, end, where(op, off, "")));
      off = end;
      if (op == static_cast<uint8_t>(Op::Footer)) break;
    }
    if (b_.size() - off != kMagicSize || b_.compare(off, kMagicSize, kMagic, kMagicSize) != 0)
      throw McapError(name_ + ": offset " + std::to_string(off) + ": the closing magic does not follow the Footer (" +
                      std::to_string(b_.size() - off) + " bytes left, 8 expected)");
  }

 private:
  std::string where(uint8_t op, size_t off, const std::string& inside) const {
    return name_ + ": record " + op_name(op) + " at offset " + std::to_string(off) + inside;
  }

  // One record's opcode and body range in [off, limit): its length checked first.
  std::tuple<uint8_t, size_t, size_t> record_at(size_t off, size_t limit, const std::string& inside) const {
    if (limit - off < 9)
      throw McapError(name_ + ": truncated record at offset " + std::to_string(off) + inside + ": " +
                      std::to_string(limit - off) + " bytes, a record header is 9");
    const auto op = static_cast<uint8_t>(b_[off]);
    Fields f(b_, off + 1, limit, where(op, off, inside));
    const auto length = f.get<uint64_t>("length");
    if (length > limit - off - 9)
      throw McapError(where(op, off, inside) + ": length " + std::to_string(length) + " runs past the end of the " +
                      (inside.empty() ? "file" : "chunk") + " (" + std::to_string(limit - off - 9) + " bytes left)");
    return {op, off + 9, off + 9 + static_cast<size_t>(length)};
  }

  void top_level(uint8_t op, size_t off, Fields f) {
    switch (static_cast<Op>(op)) {
      case Op::Header: {
        if (header_seen_) f.fail("a second Header");
        header_seen_ = true;
        Header h;
        h.profile = f.string("profile");
        h.library = f.string("library");
        if (v_.on_header) v_.on_header(h);
        break;
      }
      case Op::Schema:
      case Op::Channel:
      case Op::Message: in_chunk_or_data(op, f); break;
      case Op::Chunk: chunk(off, f); break;
      case Op::MessageIndex:
        f.get<uint16_t>("channel_id");
        if (const auto [b, e] = f.span(f.get<uint32_t>("records"), "records"); (e - b) % 16)
          f.fail("records: not a whole number of (timestamp, offset) pairs");
        break;
      case Op::Statistics: statistics(f); break;
      case Op::DataEnd: {
        const auto crc = f.get<uint32_t>("data_section_crc");
        if (crc && crc32(b_.data(), off) != crc) f.fail("the data section's CRC does not match");
        break;
      }
      case Op::Footer: footer(off, f); break;
      default: break;  // the spec lets readers skip records they do not use
    }
  }

  void in_chunk_or_data(uint8_t op, Fields& f) {
    if (op == static_cast<uint8_t>(Op::Schema)) schema(f);
    else if (op == static_cast<uint8_t>(Op::Channel)) channel(f);
    else message(f);
  }

  // A repeated id must repeat the same record (the summary repeats them all); a new
  // one is kept. True when it is new, to be reported.
  template <class R, class Same>
  static bool first_time(std::map<uint16_t, R>& seen, const R& r, Same same, const char* what, const Fields& f) {
    const auto it = seen.find(r.id);
    if (it == seen.end()) {
      seen[r.id] = r;
      return true;
    }
    if (!same(it->second, r)) f.fail(std::string(what) + " " + std::to_string(r.id) + " redefined differently");
    return false;
  }

  void schema(Fields& f) {
    Schema s;
    s.id = f.get<uint16_t>("id");
    s.name = f.string("name");
    s.encoding = f.string("encoding");
    s.data = f.string("data");
    if (s.id == 0) f.fail("schema id 0 is reserved");
    const auto same = [](const Schema& a, const Schema& b) {
      return a.name == b.name && a.encoding == b.encoding && a.data == b.data;
    };
    if (first_time(schemas_, s, same, "schema", f) && v_.on_schema) v_.on_schema(s);
  }

  void channel(Fields& f) {
    Channel c;
    c.id = f.get<uint16_t>("id");
    c.schema_id = f.get<uint16_t>("schema_id");
    c.topic = f.string("topic");
    c.message_encoding = f.string("message_encoding");
    const auto [begin, end] = f.span(f.get<uint32_t>("metadata"), "metadata");
    Fields m(b_, begin, end, f.where() + ": metadata");
    while (m.pos() < m.end()) {
      std::string key = m.string("key");
      c.metadata[key] = m.string("value");
    }
    if (c.schema_id && !schemas_.count(c.schema_id))
      f.fail("channel " + std::to_string(c.id) + " names schema " + std::to_string(c.schema_id) + ", not defined before");
    const auto same = [](const Channel& a, const Channel& b) {
      return a.schema_id == b.schema_id && a.topic == b.topic && a.message_encoding == b.message_encoding &&
             a.metadata == b.metadata;
    };
    if (first_time(channels_, c, same, "channel", f) && v_.on_channel) v_.on_channel(c);
  }

  void message(Fields& f) {
    Message m;
    m.channel_id = f.get<uint16_t>("channel_id");
    m.sequence = f.get<uint32_t>("sequence");
    m.log_time = f.get<uint64_t>("log_time");
    m.publish_time = f.get<uint64_t>("publish_time");
    m.data = f.rest();
    if (!channels_.count(m.channel_id)) f.fail("channel " + std::to_string(m.channel_id) + " was not defined before");
    if (v_.on_message) v_.on_message(m);
  }

  void chunk(size_t off, Fields& f) {
    f.get<uint64_t>("message_start_time");
    f.get<uint64_t>("message_end_time");
    const auto uncompressed_size = f.get<uint64_t>("uncompressed_size");
    const auto crc = f.get<uint32_t>("uncompressed_crc");
    const std::string compression = f.string("compression");
    const auto [begin, end] = f.span(f.get<uint64_t>("records"), "records");
    if (!compression.empty()) f.fail("compression '" + compression + "' is not supported (only uncompressed chunks)");
    if (end - begin != uncompressed_size)
      f.fail("records hold " + std::to_string(end - begin) + " bytes, uncompressed_size says " + std::to_string(uncompressed_size));
    if (crc && crc32(b_.data() + begin, end - begin) != crc) f.fail("the records' CRC does not match");
    const std::string inside = " inside the Chunk at offset " + std::to_string(off);
    for (size_t at = begin; at < end;) {
      const auto [op, b, e] = record_at(at, end, inside);
      Fields inner(b_, b, e, where(op, at, inside));
      if (op != static_cast<uint8_t>(Op::Schema) && op != static_cast<uint8_t>(Op::Channel) &&
          op != static_cast<uint8_t>(Op::Message))
        inner.fail("not allowed in a chunk (only Schema, Channel and Message)");
      in_chunk_or_data(op, inner);
      at = e;
    }
  }

  void statistics(Fields& f) {
    Statistics s;
    s.message_count = f.get<uint64_t>("message_count");
    s.schema_count = f.get<uint16_t>("schema_count");
    s.channel_count = f.get<uint32_t>("channel_count");
    f.get<uint32_t>("attachment_count");
    f.get<uint32_t>("metadata_count");
    s.chunk_count = f.get<uint32_t>("chunk_count");
    s.message_start_time = f.get<uint64_t>("message_start_time");
    s.message_end_time = f.get<uint64_t>("message_end_time");
    const auto [begin, end] = f.span(f.get<uint32_t>("channel_message_counts"), "channel_message_counts");
    Fields m(b_, begin, end, f.where() + ": channel_message_counts");
    while (m.pos() < m.end()) {
      const auto id = m.get<uint16_t>("channel_id");
      s.channel_message_counts[id] = m.get<uint64_t>("count");
    }
    if (v_.on_statistics) v_.on_statistics(s);
  }

  void footer(size_t off, Fields& f) {
    const auto summary_start = f.get<uint64_t>("summary_start");
    const auto offsets_start = f.get<uint64_t>("summary_offset_start");
    const auto crc = f.get<uint32_t>("summary_crc");
    if (summary_start > off || offsets_start > off)
      f.fail("summary_start " + std::to_string(summary_start) + " or summary_offset_start " + std::to_string(offsets_start) +
             " points past the Footer");
    const size_t covered_end = off + 9 + 16;  // through summary_offset_start
    if (crc && summary_start && crc32(b_.data() + summary_start, covered_end - summary_start) != crc)
      f.fail("the summary's CRC does not match");
  }

  const std::string& b_;
  const std::string& name_;
  const McapVisitor& v_;
  bool header_seen_ = false;
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
};

}  // namespace

void read_mcap(const std::string& bytes, const std::string& name, const McapVisitor& visit) {
  Reader(bytes, name, visit).run();
}

void read_mcap_file(const std::string& path, const McapVisitor& visit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw McapError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream all;
  all << in.rdbuf();
  if (in.bad()) throw McapError(path + ": read failed: " + std::strerror(errno));
  read_mcap(all.str(), path, visit);
}

McapContents read_mcap_contents(const std::string& bytes, const std::string& name) {
  McapContents c;
  McapVisitor v;
  v.on_header = [&](const Header& h) { c.header = h; };
  v.on_schema = [&](const Schema& s) { c.schemas[s.id] = s; };
  v.on_channel = [&](const Channel& ch) { c.channels[ch.id] = ch; };
  v.on_message = [&](const Message& m) { c.messages.push_back(m); };
  v.on_statistics = [&](const Statistics& s) { c.statistics = s; };
  read_mcap(bytes, name, v);
  return c;
}

}  // namespace gs::record
