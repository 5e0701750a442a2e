#pragma once
// MCAP (https://mcap.dev/spec), written from the spec: a writer that streams one
// file (magic, Header, Schema and Channel records, uncompressed Chunks each
// followed by its Message Index records, DataEnd, a summary of Schema, Channel,
// Statistics and Chunk Index records with a Summary Offset per group, Footer,
// magic) and a reader that checks every length against the input, so truncated or
// corrupt input is a McapError naming the record and its offset, never a crash.
// No DDS and no JSON here: payloads are bytes.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::record {

// Bad or truncated input: "FILE: record Chunk (0x06) at offset 1234: ...".
struct McapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Op : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};
// "Chunk (0x06)", or "unknown (0x42)": how errors name a record.
std::string op_name(uint8_t op);

constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes, at both ends of a file
constexpr size_t kMagicSize = 8;

struct Header {
  std::string profile;
  std::string library;
};
struct Schema {
  uint16_t id = 0;  // 0 is reserved: "no schema"
  std::string name;
  std::string encoding;
  std::string data;
};
struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};
struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;      // nanoseconds
  uint64_t publish_time = 0;  // nanoseconds
  std::string data;
};
struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

// Record encoders (opcode, u64 length, fields; little-endian), exposed so tests can
// pin their bytes. Each appends one whole record to out.
void append_header(std::string& out, const Header& h);
void append_schema(std::string& out, const Schema& s);
void append_channel(std::string& out, const Channel& c);
void append_message(std::string& out, const Message& m);
void append_statistics(std::string& out, const Statistics& s);
void append_data_end(std::string& out, uint32_t data_section_crc);

// The CRC-32 MCAP uses (zlib's: reflected 0xEDB88320), continued from `crc`.
uint32_t crc32(const void* data, size_t size, uint32_t crc = 0);

// Streams a file to `out`. Schemas and channels go straight to the data section
// (a pending chunk is closed first, so every message follows its channel); messages
// collect in a chunk of about chunk_bytes. close() writes the rest; without it the
// file has no footer (readers call that truncated).
class McapWriter {
 public:
  explicit McapWriter(std::ostream& out, Header header = {"", "guidescout"}, size_t chunk_bytes = 512 * 1024);
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata = {});
  // The channel's next sequence number is given to the message.
  void write(uint16_t channel_id, uint64_t log_time, uint64_t publish_time, const std::string& data);
  void close();
  const Statistics& statistics() const { return stats_; }

 private:
  struct ChunkIndex {
    uint64_t start_time, end_time, offset, length;
    std::map<uint16_t, uint64_t> index_offsets;
    uint64_t index_length, records_size;
  };
  void emit(const std::string& bytes);  // to the file, with the data section's CRC
  void flush_chunk();
  void write_summary();

  std::ostream& out_;
  size_t chunk_bytes_;
  uint64_t position_ = 0;
  uint32_t data_crc_ = 0;
  bool closed_ = false;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::map<uint16_t, uint32_t> sequences_;
  Statistics stats_;
  // The open chunk: its records, their time span, and each channel's (time, offset) index.
  std::string chunk_;
  uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunks_;
};

// What a reader sees, in file order (a message inside a chunk comes where the chunk
// is). Schemas and channels the summary repeats are not reported twice.
struct McapVisitor {
  std::function<void(const Header&)> on_header;
  std::function<void(const Schema&)> on_schema;
  std::function<void(const Channel&)> on_channel;
  std::function<void(const Message&)> on_message;
  std::function<void(const Statistics&)> on_statistics;
};

// Reads a whole file held in memory; `name` prefixes every error. Checks the magic
// at both ends, every record's and field's length, chunk sizes and CRCs (where
// written), that messages name a known channel and channels a known schema, and
// that a repeated id means the same record. Compressed chunks are refused by name.
void read_mcap(const std::string& bytes, const std::string& name, const McapVisitor& visit);

// The same for a file on disk (its errors start with the path).
void read_mcap_file(const std::string& path, const McapVisitor& visit);

// A whole file's contents, for tests and small tools.
struct McapContents {
  Header header;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<Message> messages;
  std::optional<Statistics> statistics;
};
McapContents read_mcap_contents(const std::string& bytes, const std::string& name);

}  // namespace gs::record
