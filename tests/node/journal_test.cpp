#include "journal.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gs {
namespace {

const std::string kRun = R"({"journal": 2, "config": "c.yaml", "mode": "crc", "p": 0.1, "seed": 1, "episodes": 10})";

std::string temp_path(const char* name) {
  return testing::TempDir() + name + std::to_string(::getpid()) + ".jsonl";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

EpisodeRecord record(uint32_t episode) {
  EpisodeRecord r;
  r.episode = episode;
  r.steps = 3 + static_cast<int>(episode);
  r.capped = episode == 1;
  r.team_return = -7 * static_cast<long>(episode);
  r.missed = static_cast<int>(episode % 2);
  r.aborted = episode == 2;
  r.play_digest = 0xfedcba9876543210ULL ^ episode;
  return r;
}

TEST(Journal, ReadsBackEveryFieldOfWhatItAppended) {
  const std::string path = temp_path("journal_roundtrip");
  std::remove(path.c_str());
  {
    Journal j;
    EXPECT_TRUE(j.open(path, kRun).empty());
    for (uint32_t e = 0; e < 3; ++e) j.append(record(e));
  }
  Journal again;
  const auto done = again.open(path, kRun);
  ASSERT_EQ(done.size(), 3U);
  for (uint32_t e = 0; e < 3; ++e) {
    const EpisodeRecord want = record(e), &got = done[e];
    EXPECT_EQ(got.episode, want.episode);
    EXPECT_EQ(got.steps, want.steps);
    EXPECT_EQ(got.capped, want.capped);
    EXPECT_EQ(got.team_return, want.team_return);
    EXPECT_EQ(got.missed, want.missed);
    EXPECT_EQ(got.aborted, want.aborted);
    EXPECT_EQ(got.play_digest, want.play_digest);
  }
}

TEST(Journal, DiscardsATornLastLineAndGoesOnAfterTheLastWholeOne) {
  const std::string path = temp_path("journal_torn");
  std::remove(path.c_str());
  {
    Journal j;
    j.open(path, kRun);
    j.append(record(0));
    j.append(record(1));
  }
  const std::string whole = read_all(path);
  std::ofstream(path, std::ios::app) << R"({"episode": 2, "steps": 5, "cap)";  // a crash mid-write
  {
    Journal j;
    EXPECT_EQ(j.open(path, kRun).size(), 2U);
    EXPECT_EQ(read_all(path), whole);  // the torn bytes are gone
    j.append(record(2));
  }
  Journal again;
  EXPECT_EQ(again.open(path, kRun).size(), 3U);
}

TEST(Journal, RefusesAnotherRunsJournalNamingTheFileAndLine) {
  const std::string path = temp_path("journal_other");
  std::remove(path.c_str());
  {
    Journal j;
    j.open(path, kRun);
    j.append(record(0));
  }
  std::string other = kRun;
  other.replace(other.find("0.1"), 3, "0.2");
  Journal j;
  try {
    j.open(path, other);
    FAIL() << "another run's journal was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":1: the journal of another run", 0), 0U) << e.what();
  }
  // A whole line that is not an episode record is refused too, with its line.
  std::ofstream(path, std::ios::app) << "not a record\n";
  Journal k;
  try {
    k.open(path, kRun);
    FAIL() << "a broken record was taken";
  } catch (const std::runtime_error& e) {
    // nlohmann's words for what is wrong follow.
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3: not an episode record (not JSON (", 0), 0U) << e.what();
  }
}

TEST(Journal, WritesEachRecordAsOneLineOfJson) {
  const std::string path = temp_path("journal_line");
  std::remove(path.c_str());
  {
    Journal j;
    j.open(path, kRun);
    j.append(record(1));
  }
  EXPECT_EQ(read_all(path), kRun + "\n" +
                                R"({"episode": 1, "steps": 4, "capped": true, "team_return": -7, "missed": 1, )"
                                R"("aborted": false, "play": "fedcba9876543211"})" "\n");
}

TEST(Journal, NamesTheLineAndTheKeyOfABadRecord) {
  const std::string path = temp_path("journal_key");
  std::remove(path.c_str());
  {
    Journal j;
    j.open(path, kRun);
    j.append(record(0));
  }
  const std::string good = read_all(path);
  const std::pair<std::string, std::string> cases[] = {
      {R"({"episode": 1, "capped": false, "team_return": 0, "missed": 0, "aborted": false, "play": "0000000000000001"})",
       R"("steps" is missing)"},
      {R"({"episode": 1, "steps": "4", "capped": false, "team_return": 0, "missed": 0, "aborted": false, "play": "0000000000000001"})",
       R"("steps" is a string, not an integer)"},
      {R"({"episode": 1, "steps": 4, "capped": false, "team_return": 0, "missed": 0, "aborted": false, "play": "xyz"})",
       R"("play" is "xyz", not 16 hex digits)"},
  };
  for (const auto& [line, why] : cases) {
    std::ofstream(path, std::ios::trunc) << good << line << "\n";
    Journal j;
    try {
      j.open(path, kRun);
      FAIL() << "a bad record was taken: " << line;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path + ":3: not an episode record (" + why + ")");
    }
  }
}

}  // namespace
}  // namespace gs
