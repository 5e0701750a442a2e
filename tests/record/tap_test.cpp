// A process's tap (record/tap.h): every wire type back as it was written, with its
// topic and a time that never goes back; a restarted process writes a new file; a
// torn last record is the end, anything else wrong is an error naming the offset.
#include "gs/record/tap.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace gs::record {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tap_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().string().rfind(p.string(), 0) == 0) fs::remove(e.path());
  return p.string();
}

std::vector<TapRecord> read_all(const std::string& path, bool* truncated = nullptr) {
  TapReader reader(path);
  std::vector<TapRecord> out;
  for (TapRecord r; reader.next(r);) out.push_back(r);
  if (truncated) *truncated = reader.truncated();
  return out;
}

TEST(Tap, EverySampleComesBackWithItsTopicInOrder) {
  const std::string path = temp_path("run.tap");
  const wire::LinkFrame frame{3, 4, 0, 2, 5, 12, {0xAB, 0x01}, {0x01, 0x00}, 2};
  const wire::WorldState state{1, 2, -3, 4, {5, 6}, 1};
  wire::ChannelControl command;
  command.sequence = 9;
  command.model = "gilbert_elliott";
  command.p = 0.25;
  {
    TapWriter tap(path);
    tap.add("gs/link/rx/2", transport::WireType::LinkFrame, &frame);
    tap.add("gs/world/state", transport::WireType::WorldState, &state);
    tap.add("gs/channel/control", transport::WireType::ChannelControl, &command);
    tap.add("gs/world/state", transport::WireType::WorldState, &state);
  }
  const auto got = read_all(path);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].topic, "gs/link/rx/2");
  const auto& f = std::get<wire::LinkFrame>(got[0].sample);
  EXPECT_EQ(f.bits, frame.bits);
  EXPECT_EQ(f.erased, frame.erased);
  EXPECT_EQ(f.bit_length, 12);
  EXPECT_EQ(f.ending, 2);
  EXPECT_EQ(std::get<wire::WorldState>(got[1].sample).reward, -3);
  EXPECT_EQ(std::get<wire::WorldState>(got[1].sample).fields, state.fields);
  EXPECT_EQ(got[2].topic, "gs/channel/control");
  EXPECT_EQ(std::get<wire::ChannelControl>(got[2].sample).model, "gilbert_elliott");
  EXPECT_DOUBLE_EQ(std::get<wire::ChannelControl>(got[2].sample).p, 0.25);
  EXPECT_EQ(got[3].topic, "gs/world/state");
  for (size_t i = 1; i < got.size(); ++i) EXPECT_GE(got[i].time_ns, got[i - 1].time_ns);
}

TEST(Tap, ARestartedProcessWritesANewFile) {
  const std::string path = temp_path("scout.tap");
  const wire::ScoutAction a{1, 2, 1, 3};
  { TapWriter(path).add("gs/scout/action", transport::WireType::ScoutAction, &a); }
  TapWriter again(path);
  EXPECT_EQ(again.path(), path + ".1");
  EXPECT_EQ(read_all(path).size(), 1u);
}

TEST(Tap, ATornLastRecordEndsItAndAnUnknownKindIsNamed) {
  const std::string path = temp_path("torn.tap");
  const wire::ScoutAction a{1, 2, 1, 3};
  {
    TapWriter tap(path);
    tap.add("gs/scout/action", transport::WireType::ScoutAction, &a);
    tap.add("gs/scout/action", transport::WireType::ScoutAction, &a);
  }
  const auto size = fs::file_size(path);
  fs::resize_file(path, size - 3);
  bool truncated = false;
  EXPECT_EQ(read_all(path, &truncated).size(), 1u);
  EXPECT_TRUE(truncated);
  fs::resize_file(path, 8);  // the magic alone: an empty tap
  EXPECT_TRUE(read_all(path).empty());
  std::ofstream(path, std::ios::binary | std::ios::app) << '\x07';
  try {
    read_all(path);
    FAIL() << "an unknown record kind was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": offset 8: unknown record kind 7");
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "not a tap";
  EXPECT_THROW(TapReader{path}, std::runtime_error);
}

}  // namespace
}  // namespace gs::record
