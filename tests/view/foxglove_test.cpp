// The Foxglove WebSocket protocol's server side, exact: serverInfo and advertise as
// JSON, MESSAGE_DATA bytes, and a session taking subscribe, unsubscribe, a client's
// channel and its message data, with bad messages refused by name.
#include "gs/view/foxglove.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace gs::view {
namespace {

using Json = nlohmann::json;

const std::vector<Channel> kChannels = {{0, "gs/view/world", "gs.wire.WorldState", "{}"},
                                        {1, "gs/channel/stats", "gs.wire.ChannelStats", "{\"type\":\"object\"}"}};

TEST(Foxglove, ServerInfoSaysClientPublishAndJson) {
  const Json j = Json::parse(server_info("gs-view", "7", {{"grid", "5"}}));
  EXPECT_EQ(j["op"], "serverInfo");
  EXPECT_EQ(j["name"], "gs-view");
  EXPECT_EQ(j["capabilities"], Json::array({"clientPublish"}));
  EXPECT_EQ(j["supportedEncodings"], Json::array({"json"}));
  EXPECT_EQ(j["metadata"]["grid"], "5");
  EXPECT_EQ(j["sessionId"], "7");
}

TEST(Foxglove, AdvertiseNamesEachChannelsSchema) {
  const Json j = Json::parse(advertise(kChannels));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][1], (Json{{"id", 1}, {"topic", "gs/channel/stats"}, {"encoding", "json"},
                                    {"schemaName", "gs.wire.ChannelStats"}, {"schema", "{\"type\":\"object\"}"},
                                    {"schemaEncoding", "jsonschema"}}));
}

TEST(Foxglove, MessageDataIsOpcodeSubscriptionTimeThenPayload) {
  const std::string m = message_data(0x01020304u, 0x1122334455667788ull, "{}");
  const std::string want("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11{}", 15);
  EXPECT_EQ(m, want);
}

TEST(Foxglove, ASessionSubscribesAndUnsubscribes) {
  Session s;
  s.on_text(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":1},{"id":8,"channelId":1},{"id":9,"channelId":0}]})",
            kChannels);
  EXPECT_EQ(s.subscriptions_to(1), (std::vector<uint32_t>{7, 8}));
  EXPECT_EQ(s.subscriptions_to(0), (std::vector<uint32_t>{9}));
  s.on_text(R"({"op":"unsubscribe","subscriptionIds":[7,9]})", kChannels);
  EXPECT_EQ(s.subscriptions_to(1), (std::vector<uint32_t>{8}));
  EXPECT_TRUE(s.subscriptions_to(0).empty());
}

TEST(Foxglove, AClientsMessageDataComesWithItsChannelsTopic) {
  Session s;
  s.on_text(R"({"op":"advertise","channels":[{"id":3,"topic":"gs/channel/control","encoding":"json","schemaName":"x"}]})",
            kChannels);
  const ClientPublish p = s.on_binary(std::string("\x01\x03\x00\x00\x00{\"p\":0.3}", 14));
  EXPECT_EQ(p.topic, "gs/channel/control");
  EXPECT_EQ(p.payload, "{\"p\":0.3}");
  s.on_text(R"({"op":"unadvertise","channelIds":[3]})", kChannels);
  EXPECT_THROW(s.on_binary(std::string("\x01\x03\x00\x00\x00{}", 7)), std::invalid_argument);
}

std::string error_of(const std::string& text) {
  Session s;
  try {
    s.on_text(text, kChannels);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Foxglove, BadMessagesAreRefusedByName) {
  EXPECT_EQ(error_of("not json"), "message: not a JSON object");
  EXPECT_EQ(error_of(R"({"x":1})"), "message.op: missing");
  EXPECT_EQ(error_of(R"({"op":"fly"})"), "message.op: 'fly' is not an operation this server takes");
  EXPECT_EQ(error_of(R"({"op":"subscribe"})"), "subscribe.subscriptions: missing or not an array");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":1}]})"), "subscribe.subscriptions[0].channelId: missing");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":5}]})"),
            "subscribe.subscriptions[0].channelId: 5 is not an advertised channel");
  EXPECT_EQ(error_of(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":0}]})"),
            "subscribe.subscriptions[0].id: not a 32-bit id");
  EXPECT_EQ(error_of(R"({"op":"advertise","channels":[{"id":1,"topic":"t","encoding":"cdr"}]})"),
            "advertise.channels[0].encoding: not json (the only one taken)");
  Session s;
  try {
    s.on_binary(std::string("\x02\x00", 2));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "binary message: not client message data (opcode 1)");
  }
}

}  // namespace
}  // namespace gs::view
