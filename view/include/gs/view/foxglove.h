#pragma once
// The Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1), the server's
// side, with no sockets in it: the messages gs-view sends (serverInfo, advertise,
// binary message data) and a session that takes what one client sends (subscribe,
// unsubscribe, client advertise and unadvertise, client message data) and says what
// it means. Channels carry JSON with a JSON Schema (record/'s, one per wire type).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gs::view {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

struct Channel {
  uint32_t id = 0;
  std::string topic;        // the DDS topic's name
  std::string schema_name;  // "gs.wire.WorldState"
  std::string schema;       // its JSON Schema
};

// Text messages (JSON).
std::string server_info(const std::string& name, const std::string& session_id,
                        const std::map<std::string, std::string>& metadata);
std::string advertise(const std::vector<Channel>& channels);
std::string status(int level, const std::string& message);  // 0 info, 1 warning, 2 error
// A binary MESSAGE_DATA frame: opcode 1, subscription id (u32 LE), time (u64 LE, ns), payload.
std::string message_data(uint32_t subscription, uint64_t time_ns, const std::string& payload);

// What one client said, as the session took it.
struct ClientPublish {
  std::string topic;    // the topic of the client channel it was sent on
  std::string payload;  // the message (JSON)
};

class Session {
 public:
  // A text message: subscribe, unsubscribe, advertise (client channels), unadvertise.
  // Throws std::invalid_argument naming what is wrong ("subscribe: subscriptions[0].channelId: missing").
  void on_text(const std::string& text, const std::vector<Channel>& channels);
  // A binary message: only client message data (opcode 1) is known. Returns what was
  // published; throws std::invalid_argument for an unknown opcode or channel.
  ClientPublish on_binary(const std::string& data);

  // The subscription ids on a server channel (a client may subscribe twice).
  std::vector<uint32_t> subscriptions_to(uint32_t channel) const;

 private:
  std::map<uint32_t, uint32_t> subscriptions_;  // subscription id -> channel id
  std::map<uint32_t, std::string> client_channels_;  // client channel id -> topic
};

}  // namespace gs::view
