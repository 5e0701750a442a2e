#include "cli/json_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace gs {
namespace {

using json::Json;

std::string temp_path(const char* name) { return testing::TempDir() + name + std::to_string(::getpid()) + ".json"; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonFile, LaysOutAKeyALineAndARecordALine) {
  Json j;
  j["config"] = "a \"quoted\" path\\x.yaml";
  j["channel"] = {{"model", "bsc"}, {"burst", 32.0}, {"period", 64}};
  j["seed"] = uint64_t{18446744073709551615ULL};
  j["escape"] = true;
  j["rows"] = Json::array({{{"p", 0.1}, {"steps", {3, 4, 2}}, {"digests", {"00ff"}}}, {{"p", 0.0}, {"mean", NAN}}});
  j["empty"] = Json::array();
  EXPECT_EQ(json::layout(j),
            "{\n"
            "  \"config\": \"a \\\"quoted\\\" path\\\\x.yaml\",\n"
            "  \"channel\": {\"model\": \"bsc\", \"burst\": 32.0, \"period\": 64},\n"
            "  \"seed\": 18446744073709551615,\n"
            "  \"escape\": true,\n"
            "  \"rows\": [\n"
            "    {\"p\": 0.1, \"steps\": [3,4,2], \"digests\": [\"00ff\"]},\n"
            "    {\"p\": 0.0, \"mean\": null}\n"
            "  ],\n"
            "  \"empty\": []\n"
            "}\n");
  // What it writes reads back as it was (NaN as null).
  const Json back = json::parse(json::layout(j), "here");
  EXPECT_EQ(back["config"], j["config"]);
  EXPECT_EQ(back["seed"].get<uint64_t>(), 18446744073709551615ULL);
  EXPECT_TRUE(back["rows"][1]["mean"].is_null());
  EXPECT_TRUE(back["channel"]["burst"].is_number_float());
}

TEST(JsonFile, ALineIsOneLine) {
  EXPECT_EQ(json::line({{"episode", 0}, {"capped", false}, {"play", "fedc"}}),
            R"({"episode": 0, "capped": false, "play": "fedc"})");
}

TEST(JsonFile, WritesAtomicallyAndReadsBack) {
  const std::string path = temp_path("json_file_roundtrip");
  json::write_atomic(path, {{"seconds_this_run", 181.391}, {"episodes", 100000}});
  const Json j = json::read(path);
  EXPECT_EQ(json::number(j, "seconds_this_run", path), 181.391);
  EXPECT_EQ(json::integer(j, "episodes", path, 0, 1000000), 100000);
  std::remove(path.c_str());
}

TEST(JsonFile, NamesTheFileAndTheKeyOfWhatIsWrong) {
  const std::string path = temp_path("json_file_bad");
  EXPECT_EQ(error_of([&] { json::read(path + ".absent"); }).rfind(path + ".absent: cannot open (", 0), 0U);
  std::ofstream(path) << "{\"seconds_this_run\": 1.5,";
  EXPECT_EQ(error_of([&] { json::read(path); }).rfind(path + ": not JSON (", 0), 0U);
  const Json j = {{"n", "4"}, {"b", 1}, {"i", 2.5}, {"big", 300}, {"list", {1}}, {"none", nullptr}};
  EXPECT_EQ(error_of([&] { json::number(j, "seconds", "f.json"); }), "f.json: \"seconds\" is missing");
  EXPECT_EQ(error_of([&] { json::number(j, "n", "f.json"); }), "f.json: \"n\" is a string, not a number");
  EXPECT_EQ(error_of([&] { json::boolean(j, "b", "f.json"); }), "f.json: \"b\" is a number, not true or false");
  EXPECT_EQ(error_of([&] { json::integer(j, "i", "f.json", 0, 9); }), "f.json: \"i\" is a number, not an integer");
  EXPECT_EQ(error_of([&] { json::integer(j, "big", "f.json", 0, 255); }),
            "f.json: \"big\" is 300, out of range [0, 255]");
  EXPECT_EQ(error_of([&] { json::string(j, "list", "f.json"); }), "f.json: \"list\" is an array, not a string");
  EXPECT_EQ(error_of([&] { json::string(j, "none", "f.json"); }), "f.json: \"none\" is null, not a string");
  EXPECT_EQ(error_of([&] { json::number(Json::array(), "x", "f.json"); }), "f.json: not a JSON object");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gs
