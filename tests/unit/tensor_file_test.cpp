#include "gs/agent/tensor_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gs/agent/q_network.h"

namespace gs {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(TensorFile, RoundTripsTensorsAndMetadata) {
  TensorFile f;
  f.tensors["0.weight"] = {{2, 3}, {1, 2, 3, 4, 5, 6}};
  f.tensors["0.bias"] = {{2}, {-1.5f, 0.25f}};
  f.metadata["format"] = "test \"quoted\"";
  const std::string path = temp_path("roundtrip.safetensors");
  write_tensor_file(path, f);
  const TensorFile g = read_tensor_file(path);
  EXPECT_EQ(g.metadata, f.metadata);
  ASSERT_EQ(g.tensors.size(), 2U);
  EXPECT_EQ(g.tensors.at("0.weight").shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(g.tensors.at("0.weight").data, f.tensors["0.weight"].data);
  EXPECT_EQ(g.tensors.at("0.bias").data, f.tensors["0.bias"].data);
}

TEST(TensorFile, WritesTheSafetensorsLayout) {
  // 8-byte little-endian header length, a JSON header padded to 8 bytes, then data.
  TensorFile f;
  f.tensors["x"] = {{1}, {1.0f}};
  const std::string path = temp_path("layout.safetensors");
  write_tensor_file(path, f);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[static_cast<size_t>(i)]);
  EXPECT_EQ(n % 8, 0U);
  EXPECT_EQ(bytes.substr(8, n).find("{\"x\":{\"dtype\":\"F32\",\"shape\":[1],\"data_offsets\":[0,4]}}"), 0U);
  ASSERT_EQ(bytes.size(), 8 + n + 4);
  EXPECT_EQ(bytes.substr(8 + n), std::string("\x00\x00\x80\x3f", 4));  // 1.0f
}

// The shipped models were written by write_tensor_file: read and written again, each
// comes back byte for byte (header keys in the same order, the same padding).
TEST(TensorFile, RewritesEveryShippedModelByteForByte) {
  size_t checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(GS_SOURCE_DIR) + "/models")) {
    if (entry.path().extension() != ".safetensors") continue;
    const std::string model = entry.path().string();
    const std::string copy = temp_path("rewritten.safetensors");
    write_tensor_file(copy, read_tensor_file(model));
    EXPECT_EQ(bytes_of(copy), bytes_of(model)) << model;
    ++checked;
  }
  EXPECT_GE(checked, 10U);
}

TEST(TensorFile, ReadsAHeaderWrittenByPythonsSafetensors) {
  // Python's writer puts spaces after separators and orders keys its own way.
  const std::string header = "{\"__metadata__\": {\"k\": \"v\"}, \"b\": {\"dtype\": \"F32\", \"shape\": [2], "
                             "\"data_offsets\": [0, 8]}}   ";
  std::string bytes(8, '\0');
  bytes[0] = static_cast<char>(header.size());
  bytes += header;
  const float values[2] = {3.0f, -2.0f};
  bytes.append(reinterpret_cast<const char*>(values), 8);
  const std::string path = temp_path("python.safetensors");
  std::ofstream(path, std::ios::binary) << bytes;
  const TensorFile f = read_tensor_file(path);
  EXPECT_EQ(f.metadata.at("k"), "v");
  EXPECT_EQ(f.tensors.at("b").data, (std::vector<float>{3.0f, -2.0f}));
}

TEST(TensorFile, NamesTheFileAndTheProblemWhenCorrupt) {
  const std::string path = temp_path("corrupt.safetensors");
  std::ofstream(path, std::ios::binary) << std::string("\x40\x00\x00\x00\x00\x00\x00\x00{", 9);
  try {
    read_tensor_file(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": header length 64 exceeds the file");
  }
  EXPECT_THROW(read_tensor_file(temp_path("missing.safetensors")), std::runtime_error);
}

// A file with this header (its length in front, unpadded) and 8 bytes of data; the
// message read_tensor_file throws for it, less the path in front.
std::string error_for_header(const std::string& header) {
  std::string bytes(8, '\0');
  for (int i = 0; i < 8; ++i) bytes[static_cast<size_t>(i)] = static_cast<char>(header.size() >> (8 * i));
  bytes += header + std::string(8, '\0');
  const std::string path = temp_path("bad_header.safetensors");
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_tensor_file(path);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0U) << what;
    return what.substr(path.size() + 2);
  }
  ADD_FAILURE() << "no exception for " << header;
  return "";
}

TEST(TensorFile, SaysWhatIsWrongWithABadHeader) {
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\","),
            "safetensors header is not JSON (byte 30 of the file: syntax error while parsing object key - "
            "unexpected end of input; expected string literal)");
  EXPECT_EQ(error_for_header("[1, 2]"), "safetensors header: a JSON array, not an object");
  EXPECT_EQ(error_for_header("{\"__metadata__\": {\"k\": 3}}"),
            "safetensors header: __metadata__ 'k' is a JSON number, not a string");
  EXPECT_EQ(error_for_header("{\"x\": [0, 8]}"), "safetensors header: tensor 'x' is a JSON array, not an object");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F16\", \"shape\": [4], \"data_offsets\": [0, 8]}}"),
            "safetensors header: tensor 'x' has dtype F16; only F32 is supported");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\", \"shape\": [2], \"data_offsets\": [8, 0]}}"),
            "safetensors header: tensor 'x' has bad data_offsets");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\", \"shape\": [-2], \"data_offsets\": [0, 8]}}"),
            "safetensors header: tensor 'x' has shape [-2], not a list of non-negative integers");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\", \"data_offsets\": [0, 8]}}"),
            "safetensors header: tensor 'x' has no shape");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\", \"shape\": [2], \"data_offsets\": [0, 8], \"z\": 1}}"),
            "safetensors header: tensor 'x' has unknown key 'z'");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\", \"shape\": [3], \"data_offsets\": [0, 8]}}"),
            "tensor 'x' data size does not match its shape");
  EXPECT_EQ(error_for_header("{\"x\": {\"dtype\": \"F32\", \"shape\": [4], \"data_offsets\": [0, 16]}}"),
            "tensor 'x' data runs past the end of the file");
}

TEST(TensorFile, EscapesNamesAndMetadataAndRefusesWhatJsonCannotHold) {
  TensorFile f;
  f.tensors["a\"b\\c\nd"] = {{1}, {2.0f}};
  f.metadata["line\tbreak"] = "one\ntwo \u00e9";
  const std::string path = temp_path("escaped.safetensors");
  write_tensor_file(path, f);
  const TensorFile g = read_tensor_file(path);
  EXPECT_EQ(g.metadata, f.metadata);
  ASSERT_EQ(g.tensors.count("a\"b\\c\nd"), 1U);
  EXPECT_EQ(g.tensors.at("a\"b\\c\nd").data, std::vector<float>{2.0f});
  f.metadata["bad"] = "\xff";
  try {
    write_tensor_file(path, f);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": safetensors header: a tensor name or metadata string is not UTF-8 "
                                              "(invalid UTF-8 byte at index 0: 0xFF)");
  }
}

TEST(QNetwork, LoadsSequentialLayersAndActsOnTheLargestQ) {
  // 2 -> 2 -> 3: hidden = relu(I x), q = [h0, h1, h0 + h1 - 10].
  TensorFile f;
  f.tensors["0.weight"] = {{2, 2}, {1, 0, 0, 1}};
  f.tensors["0.bias"] = {{2}, {0, 0}};
  f.tensors["2.weight"] = {{3, 2}, {1, 0, 0, 1, 1, 1}};
  f.tensors["2.bias"] = {{3}, {0, 0, -10}};
  const QNetwork net = QNetwork::from_tensors(f, "test");
  float q[3];
  const float x[2] = {3, -4};
  net.evaluate(x, q);
  EXPECT_FLOAT_EQ(q[0], 3);
  EXPECT_FLOAT_EQ(q[1], 0);  // ReLU
  EXPECT_FLOAT_EQ(q[2], -7);
  EXPECT_EQ(argmax(q, 3), 0);
  const float tie[3] = {1, 1, 0};
  EXPECT_EQ(argmax(tie, 3), 0);  // first on ties
}

// What loading `f` as a network throws ("" when it loads).
std::string load_error(const TensorFile& f, const std::string& where) {
  try {
    QNetwork::from_tensors(f, where);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(QNetwork, RejectsLayersThatDoNotChain) {
  TensorFile f;
  f.tensors["0.weight"] = {{2, 2}, {1, 0, 0, 1}};
  f.tensors["0.bias"] = {{2}, {0, 0}};
  f.tensors["2.weight"] = {{3, 4}, std::vector<float>(12, 0)};
  f.tensors["2.bias"] = {{3}, {0, 0, 0}};
  EXPECT_EQ(load_error(f, "model.safetensors"), "model.safetensors: QNetwork: layer 1 takes 4 inputs but layer 0 gives 2");
  f.tensors.erase("2.bias");
  EXPECT_THROW(QNetwork::from_tensors(f, "m"), std::runtime_error);
}

// 1 input -> 25 joint actions of 2 scouts; q = bias, largest at joint action 13
// (scout 1: 13 % 5 = 3, down; scout 2: 13 / 5 = 2, right).
TensorFile joint_file(int scout) {
  TensorFile f;
  f.tensors["0.weight"] = {{25, 1}, std::vector<float>(25, 0)};
  std::vector<float> bias(25, 0);
  bias[13] = 1;
  f.tensors["0.bias"] = {{25}, bias};
  f.metadata["joint_scouts"] = "2";
  f.metadata["joint_scout"] = std::to_string(scout);
  return f;
}

TEST(QNetwork, AJointNetworkGivesEachScoutItsDigitOfTheBestJointAction) {
  EXPECT_EQ(joint_action_count(2), 25);
  EXPECT_EQ(joint_action_count(4), 625);
  EXPECT_EQ(joint_action_count(5), 0);  // 3,125 outputs: wider than a layer may be
  EXPECT_EQ(max_joint_scouts(), 4);
  EXPECT_EQ(joint_part(13, 0), Action::Down);  // 13 = 3 + 5 x 2
  EXPECT_EQ(joint_part(13, 1), Action::Right);
  const QNetwork scout1 = QNetwork::from_tensors(joint_file(1), "s1"), scout2 = QNetwork::from_tensors(joint_file(2), "s2");
  EXPECT_EQ(scout1.greedy({0}), Action::Down);
  EXPECT_EQ(scout2.greedy({0}), Action::Right);
  const TensorFile back = scout2.to_tensors();
  EXPECT_EQ(back.metadata.at("joint_scouts"), "2");
  EXPECT_EQ(back.metadata.at("joint_scout"), "2");
  EXPECT_EQ(QNetwork::from_tensors(back, "again").joint().scout_index, 1);
}

// q = bias: joint action 13 best, then 7 (scout 1 left, scout 2 right... 7 = 2 + 5 x 1),
// then 0; a repeated observation is met with the next rank, every scout alike.
TEST(QNetwork, AJointTeamEscapesALoopByItsNextBestJointAction) {
  TensorFile f = joint_file(1);
  auto& bias = f.tensors["0.bias"].data;
  bias[7] = 0.5f;
  const auto scout1 = std::make_shared<const QNetwork>(QNetwork::from_tensors(f, "s1"));
  f.metadata["joint_scout"] = "2";
  const auto scout2 = std::make_shared<const QNetwork>(QNetwork::from_tensors(f, "s2"));
  EXPECT_EQ(scout1->greedy({0}, 1), Action::Right);  // 7 % 5 = 2
  EXPECT_EQ(scout2->greedy({0}, 1), Action::Left);   // 7 / 5 = 1
  EXPECT_EQ(scout1->greedy({0}, 2), Action::Up);     // 0: the first of the tied rest
  const EscapeRule escape{true, 3};
  GreedyPolicy p1(scout1, escape, 0), p2(scout2, escape, 1);
  p1.begin_episode(0);
  p2.begin_episode(0);
  const std::vector<Action> first = {p1.act({0}), p2.act({0})}, again = {p1.act({0}), p2.act({0})};
  EXPECT_EQ(first, (std::vector<Action>{Action::Down, Action::Right}));   // 13
  EXPECT_EQ(again, (std::vector<Action>{Action::Right, Action::Left}));  // 7
  EXPECT_EQ(p1.escapes(), 1);
  for (int k = 2; k <= EscapeRule::kRankedEscapes; ++k) EXPECT_TRUE(EscapeRule::ranked(*scout1, k));
  EXPECT_FALSE(EscapeRule::ranked(*scout1, EscapeRule::kRankedEscapes + 1));  // then random draws
}

TEST(QNetwork, AJointRoleThatDoesNotFitIsRefused) {
  TensorFile f = joint_file(3);
  EXPECT_EQ(load_error(f, "m.safetensors"), "m.safetensors: QNetwork: a joint network of 25 outputs for scout 3 of 2 "
                                            "(it needs 5^scouts outputs and a scout among them)");
  f.metadata["joint_scouts"] = "3";
  f.metadata["joint_scout"] = "1";
  EXPECT_THROW(QNetwork::from_tensors(f, "m"), std::runtime_error);  // 25 outputs, not 125
  f.metadata["joint_scouts"] = "two";
  EXPECT_EQ(load_error(f, "m.safetensors"), "m.safetensors: metadata joint_scouts 'two' is not a number");
  f.metadata.erase("joint_scouts");
  EXPECT_THROW(QNetwork::from_tensors(f, "m"), std::runtime_error);  // one without the other
}

}  // namespace
}  // namespace gs
