// The wire types' JSON form: round trips, hex frames, schemas, checked decoding.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gs/record/audit.h"
#include "gs/record/run_topics.h"
#include "gs/record/wire_json.h"

namespace gs::record {
namespace {

TEST(WireJson, LinkFrameBitsAreHex) {
  wire::LinkFrame f{3, 4, 0, 2, 5, 12, {0xAB, 0x01}, {}, 2};
  EXPECT_EQ(to_json(f), R"({"episode":3,"step":4,"sender":0,"receiver":2,"copies":5,"bit_length":12,"bits":"ab01",)"
                        R"("erased":"","ending":2})");
  const auto back = from_json<wire::LinkFrame>(to_json(f));
  EXPECT_EQ(back.bits, f.bits);
  EXPECT_EQ(back.copies, 5);
  EXPECT_EQ(back.receiver, 2);
  EXPECT_EQ(back.ending, 2);
}

TEST(WireJson, EveryTypeRoundTrips) {
  wire::WorldState s{1, 2, -3, 4, {5, 6}, 1};
  EXPECT_EQ(to_json(from_json<wire::WorldState>(to_json(s))), to_json(s));
  EXPECT_EQ(to_json(s), R"({"episode":1,"step":2,"reward":-3,"items_in_play":4,"fields":[5,6],"ending":1})");
  wire::ScoutAction a{1, 2, 3, 4};
  EXPECT_EQ(to_json(from_json<wire::ScoutAction>(to_json(a))), to_json(a));
  wire::CopyAdjust c{1, 2, 3, true, 7, false};
  EXPECT_EQ(to_json(from_json<wire::CopyAdjust>(to_json(c))), to_json(c));
  wire::EpisodeControl e{1, 901, 3, 1ull << 40, 5, true, -6, 7, 0.25};
  EXPECT_EQ(to_json(from_json<wire::EpisodeControl>(to_json(e))), to_json(e));
  wire::ChannelControl n{1, "bsc \"q\"", 0.25, 32, 0.1, 64, 9};
  EXPECT_EQ(to_json(n), R"({"sequence":1,"model":"bsc \"q\"","p":0.25,"burst":32.0,"depth":0.1,"period":64,"seed":9})");
  EXPECT_TRUE(nlohmann::json::accept(to_json(n)));
  EXPECT_EQ(to_json(from_json<wire::ChannelControl>(to_json(n))), to_json(n));
  wire::ChannelStats cs{1, 2, 3, 4, "bsc(p=0.1)"};
  EXPECT_EQ(to_json(from_json<wire::ChannelStats>(to_json(cs))), to_json(cs));
  wire::ScoutStats ss{1, 2, 3, 4};
  EXPECT_EQ(to_json(from_json<wire::ScoutStats>(to_json(ss))), to_json(ss));
}

std::string error_of(const std::string& text) {
  try {
    from_json<wire::ScoutAction>(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WireJson, DecodingNamesTheField) {
  EXPECT_EQ(error_of("{"), "ScoutAction: not valid JSON");
  EXPECT_EQ(error_of("[1]"), "ScoutAction: not a JSON object");
  EXPECT_EQ(error_of(R"({"episode":1,"step":2,"scout":3})"), "ScoutAction.action: missing");
  EXPECT_EQ(error_of(R"({"episode":1,"step":2,"scout":3,"action":256})"), "ScoutAction.action: 256 is out of range");
  EXPECT_EQ(error_of(R"({"episode":-1,"step":2,"scout":3,"action":2})"), "ScoutAction.episode: -1 is out of range");
  EXPECT_EQ(error_of(R"({"episode":1.5,"step":2,"scout":3,"action":2})"), "ScoutAction.episode: not an integer");
  try {
    from_json<wire::LinkFrame>(R"({"episode":1,"step":2,"sender":0,"receiver":1,"copies":1,"bit_length":8,"bits":"zz","erased":"","ending":0})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "LinkFrame.bits: not a hex string of whole bytes");
  }
}

TEST(WireJson, SchemasDescribeEveryField) {
  const auto schema = nlohmann::json::parse(json_schema(transport::WireType::LinkFrame));
  EXPECT_EQ(schema["title"], "gs.wire.LinkFrame");
  EXPECT_EQ(schema["properties"]["copies"]["maximum"], 255);
  EXPECT_EQ(schema["properties"]["bits"]["type"], "string");
  EXPECT_EQ(schema["required"].size(), 9u);
  EXPECT_EQ(schema_name(transport::WireType::ScoutStats), "gs.wire.ScoutStats");
}

TEST(RunTopics, EveryTopicOnceWithItsWriters) {
  const auto t = run_topics(2, false);
  // state, tx, 2 rx, 2 feedback, action, adjust, episode control, run control, channel
  // control, 2 stats, 2 view, run stats
  EXPECT_EQ(t.size(), 16u);
  int writers = 0;
  for (const auto& x : t) writers += x.writers_but({});
  EXPECT_EQ(writers, 1 + 1 + 2 + 2 + 2 + 5 + 1 + 1 + 2 + 1 + 2 + 1);
  int but_scouts = 0;
  for (const auto& x : t) but_scouts += x.writers_but({Party::Scouts});
  EXPECT_EQ(but_scouts, 1 + 1 + 2 + 3 + 1 + 1 + 1 + 1);
  // A replay into scouts: only theirs (feedback none in crc, action, adjust, READY, stats, view).
  int scouts_only = 0;
  for (const auto& x : t) scouts_only += x.writers_but(parse_parties("env_server,guide,channel_proxy"));
  EXPECT_EQ(scouts_only, 2 + 2 + 2 + 2 + 2);
  EXPECT_EQ(party_names(parse_parties("guide,env_server")), "env_server, guide");
  EXPECT_THROW(parse_parties("guide,"), std::invalid_argument);
  EXPECT_EQ(parse_party("channel_proxy"), Party::Proxy);
  EXPECT_THROW(parse_party("proxy"), std::invalid_argument);
  EXPECT_EQ(t[0].name, "gs/world/state");
}

}  // namespace
}  // namespace gs::record

namespace gs::record {
namespace {

TEST(RunAudit, FindsEpisodesShortOfStatesOrActions) {
  RunAudit audit(2);
  for (uint32_t t = 0; t < 3; ++t) {
    audit.state({0, t, 0, 0, {}});
    audit.action({0, t, 1, 0});
    audit.action({0, t, 2, 0});
  }
  audit.control({static_cast<uint8_t>(wire::ControlKind::Next), 901, 0, 1, 3, false, 0, 0});  // ends episode 0
  EXPECT_EQ(audit.gaps(), "");
  EXPECT_EQ(audit.verdict(), "every state and action of the 1 episodes that ended");
  audit.state({1, 1, 0, 0, {}});  // episode 1's first state and a missed action lost
  audit.action({1, 1, 1, 0});
  audit.control({static_cast<uint8_t>(wire::ControlKind::End), 901, 1, 1, 2, false, 0, 1});
  EXPECT_EQ(audit.gaps(), "episode 1: 1 of 2 states, 1 of 3 actions");
  EXPECT_EQ(audit.episodes_ended(), 2);
  EXPECT_EQ(audit.verdict(), "warning: the recording misses samples: episode 1: 1 of 2 states, 1 of 3 actions");
}

TEST(RunAudit, TakesAnySampleAndCountsOnlyStatesActionsAndControl) {
  RunAudit audit(1);
  audit.sample(wire::WorldState{0, 0, 0, 0, {}});
  audit.sample(wire::ScoutAction{0, 0, 1, 0});
  audit.sample(wire::LinkFrame{});  // not audited
  audit.sample(wire::EpisodeControl{static_cast<uint8_t>(wire::ControlKind::End), 901, 0, 1, 2, false, 0, 0});
  EXPECT_EQ(audit.episodes_ended(), 1);
  EXPECT_EQ(audit.gaps(), "episode 0: 1 of 2 states, 1 of 2 actions");
}

TEST(RunAudit, AStreamThatNeverCameIsNotJudged) {
  RunAudit audit(1);  // scouts fed by gs-replay: actions, no states
  audit.action({0, 0, 1, 0});
  audit.control({static_cast<uint8_t>(wire::ControlKind::End), 901, 0, 1, 1, false, 0, 0});
  EXPECT_EQ(audit.gaps(), "");
}

}  // namespace
}  // namespace gs::record
