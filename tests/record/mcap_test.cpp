// The MCAP writer's bytes, pinned from the spec, and the reader's refusals.
#include <gtest/gtest.h>

#include <sstream>

#include "gs/record/mcap.h"

namespace gs::record {
namespace {

std::string u64le(uint64_t v) {
  std::string s;
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  return s;
}

TEST(Mcap, Crc32IsZlibs) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("6789", 4, crc32("12345", 5)), 0xCBF43926u);  // continued
}

TEST(Mcap, HeaderBytes) {
  std::string out;
  append_header(out, {"p", "lib"});
  EXPECT_EQ(out, std::string("\x01", 1) + u64le(12) + std::string("\x01\0\0\0p\x03\0\0\0lib", 12));
}

TEST(Mcap, MessageBytes) {
  std::string out;
  append_message(out, {0x0102, 7, 3, 4, "hi"});
  EXPECT_EQ(out, std::string("\x05", 1) + u64le(24) + std::string("\x02\x01\x07\0\0\0", 6) + u64le(3) + u64le(4) + "hi");
}

TEST(Mcap, SchemaAndChannelBytes) {
  std::string s;
  append_schema(s, {1, "T", "jsonschema", "{}"});
  EXPECT_EQ(s, std::string("\x03", 1) + u64le(2 + 5 + 14 + 6) +
                   std::string("\x01\0\x01\0\0\0T\x0a\0\0\0jsonschema\x02\0\0\0{}", 27));
  std::string c;
  append_channel(c, {2, 1, "a/b", "json", {{"k", "v"}}});
  EXPECT_EQ(c, std::string("\x04", 1) + u64le(2 + 2 + 7 + 8 + 4 + 10) +
                   std::string("\x02\0\x01\0\x03\0\0\0a/b\x04\0\0\0json\x0a\0\0\0\x01\0\0\0k\x01\0\0\0v", 33));
}

TEST(Mcap, DataEndBytes) {
  std::string out;
  append_data_end(out, 0x11223344);
  EXPECT_EQ(out, std::string("\x0f", 1) + u64le(4) + "\x44\x33\x22\x11");
}

std::string sample_file(size_t chunk_bytes = 100) {
  std::ostringstream out;
  McapWriter w(out, {"guidescout", "test"}, chunk_bytes);
  const uint16_t s = w.add_schema("gs.wire.ScoutAction", "jsonschema", "{\"type\":\"object\"}");
  const uint16_t a = w.add_channel(s, "gs/scout/action", "json", {{"depth", "64"}});
  const uint16_t b = w.add_channel(s, "gs/other", "json");
  for (uint64_t i = 0; i < 10; ++i) w.write(i % 3 ? a : b, 1000 + i, 2000 + i, "{\"n\":" + std::to_string(i) + "}");
  w.close();
  return out.str();
}

TEST(Mcap, EmptyFileLayout) {
  std::ostringstream out;
  McapWriter w(out);
  w.close();
  const std::string f = out.str();
  ASSERT_GT(f.size(), 16u);
  EXPECT_EQ(f.substr(0, 8), std::string(kMagic, 8));
  EXPECT_EQ(f.substr(f.size() - 8), std::string(kMagic, 8));
  EXPECT_EQ(f[f.size() - 8 - 29], '\x02');  // the Footer: opcode, u64 length 20, 20 bytes
  const McapContents c = read_mcap_contents(f, "empty");
  EXPECT_EQ(c.header.library, "guidescout");
  EXPECT_TRUE(c.messages.empty());
  ASSERT_TRUE(c.statistics);
  EXPECT_EQ(c.statistics->message_count, 0u);
}

TEST(Mcap, RoundTripOverSeveralChunks) {
  const McapContents c = read_mcap_contents(sample_file(), "sample");
  EXPECT_EQ(c.header.profile, "guidescout");
  ASSERT_EQ(c.schemas.size(), 1u);
  EXPECT_EQ(c.schemas.at(1).name, "gs.wire.ScoutAction");
  ASSERT_EQ(c.channels.size(), 2u);
  EXPECT_EQ(c.channels.at(1).topic, "gs/scout/action");
  EXPECT_EQ(c.channels.at(1).metadata.at("depth"), "64");
  ASSERT_EQ(c.messages.size(), 10u);
  uint32_t seq_a = 0, seq_b = 0;
  for (uint64_t i = 0; i < 10; ++i) {
    const Message& m = c.messages[i];
    EXPECT_EQ(m.channel_id, i % 3 ? 1 : 2);
    EXPECT_EQ(m.sequence, i % 3 ? seq_a++ : seq_b++);
    EXPECT_EQ(m.log_time, 1000 + i);
    EXPECT_EQ(m.publish_time, 2000 + i);
    EXPECT_EQ(m.data, "{\"n\":" + std::to_string(i) + "}");
  }
  ASSERT_TRUE(c.statistics);
  EXPECT_EQ(c.statistics->message_count, 10u);
  EXPECT_GT(c.statistics->chunk_count, 2u);
  EXPECT_EQ(c.statistics->channel_message_counts.at(1), 6u);
  EXPECT_EQ(c.statistics->channel_message_counts.at(2), 4u);
  EXPECT_EQ(c.statistics->message_start_time, 1000u);
  EXPECT_EQ(c.statistics->message_end_time, 1009u);
}

std::string error_of(const std::string& bytes) {
  try {
    read_mcap(bytes, "f.mcap", {});
  } catch (const McapError& e) {
    return e.what();
  }
  return "";
}

TEST(Mcap, EveryTruncationIsAnError) {
  const std::string f = sample_file();
  for (size_t n = 0; n < f.size(); ++n) {
    const std::string e = error_of(f.substr(0, n));
    ASSERT_FALSE(e.empty()) << "a prefix of " << n << " bytes was read as whole";
    EXPECT_EQ(e.rfind("f.mcap: ", 0), 0u) << e;
  }
  EXPECT_EQ(error_of(f.substr(0, 12)), "f.mcap: truncated record at offset 8: 4 bytes, a record header is 9");
  EXPECT_EQ(error_of(f.substr(0, 20)),
            "f.mcap: record Header (0x01) at offset 8: length 22 runs past the end of the file (3 bytes left)");
  EXPECT_EQ(error_of(f.substr(0, f.size() - 1)).rfind("f.mcap: offset ", 0), 0u) << error_of(f.substr(0, f.size() - 1));
}

TEST(Mcap, NamesTheRecordAndOffset) {
  EXPECT_EQ(error_of("hello"), "f.mcap: not an MCAP file: no magic at offset 0");
  const std::string f = sample_file(1 << 20);  // one chunk
  std::string long_header = f;
  long_header[16] = '\x01';  // the top byte of the Header's length
  EXPECT_EQ(error_of(long_header).rfind("f.mcap: record Header (0x01) at offset 8: length 72057594037927958 runs past", 0), 0u)
      << error_of(long_header);
  std::string flipped = f;
  flipped[f.find("{\"n\":5}") + 5] = '6';
  EXPECT_NE(error_of(flipped).find("record Chunk (0x06) at offset"), std::string::npos) << error_of(flipped);
  EXPECT_NE(error_of(flipped).find("CRC does not match"), std::string::npos);
}

TEST(Mcap, RefusesCompressedChunksByName) {
  std::string f = sample_file(1 << 20);
  // The chunk's compression string is empty: make it say "zstd" and fix the lengths.
  std::ostringstream out;
  McapWriter w(out);
  w.close();
  const size_t at = f.find(std::string("\x06", 1));  // the first 0x06 byte after the channels is the chunk
  ASSERT_NE(at, std::string::npos);
  const size_t compression = at + 9 + 8 + 8 + 8 + 4;
  std::string z = f.substr(0, compression) + std::string("\x04\0\0\0zstd", 8) + f.substr(compression + 4);
  uint64_t len = 0;
  for (int i = 0; i < 8; ++i) len |= static_cast<uint64_t>(static_cast<uint8_t>(z[at + 1 + i])) << (8 * i);
  const std::string fixed = u64le(len + 4);
  z.replace(at + 1, 8, fixed);
  EXPECT_NE(error_of(z).find("compression 'zstd' is not supported"), std::string::npos) << error_of(z);
}

TEST(Mcap, MessageOnAnUnknownChannel) {
  std::string f(kMagic, kMagicSize);
  append_header(f, {});
  append_message(f, {9, 0, 0, 0, "x"});
  EXPECT_EQ(error_of(f), "f.mcap: record Message (0x05) at offset 25: channel 9 was not defined before");
}

TEST(Mcap, MissingFileIsAClearError) {
  try {
    read_mcap_file("/nonexistent/x.mcap", {});
    FAIL();
  } catch (const McapError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/x.mcap: cannot open", 0), 0u);
  }
}

}  // namespace
}  // namespace gs::record

namespace gs::record {
namespace {

TEST(Mcap, ARepeatedIdMustRepeatTheSameRecord) {
  std::string f(kMagic, kMagicSize);
  append_header(f, {});
  append_schema(f, {1, "A", "jsonschema", "{}"});
  append_schema(f, {1, "A", "jsonschema", "{}"});  // as the summary repeats it: fine
  const size_t at = f.size();
  append_schema(f, {1, "B", "jsonschema", "{}"});
  EXPECT_EQ(error_of(f), "f.mcap: record Schema (0x03) at offset " + std::to_string(at) + ": schema 1 redefined differently");
}

}  // namespace
}  // namespace gs::record
