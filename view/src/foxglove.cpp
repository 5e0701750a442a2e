#include "gs/view/foxglove.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace gs::view {

namespace {

using Json = nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// An unsigned 32-bit integer field of `object`, named for the error as `where`.
uint32_t id_field(const Json& object, const char* key, const std::string& where) {
  if (!object.is_object()) bad(where, "not an object");
  const auto it = object.find(key);
  if (it == object.end()) bad(where + "." + key, "missing");
  if (!it->is_number_unsigned() || it->get<uint64_t>() > UINT32_MAX) bad(where + "." + key, "not a 32-bit id");
  return it->get<uint32_t>();
}

const Json& array_field(const Json& object, const char* key, const std::string& op) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_array()) bad(op + "." + key, "missing or not an array");
  return *it;
}

void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}

}  // namespace

std::string server_info(const std::string& name, const std::string& session_id,
                        const std::map<std::string, std::string>& metadata) {
  Json j = {{"op", "serverInfo"},
            {"name", name},
            {"capabilities", Json::array({"clientPublish"})},
            {"supportedEncodings", Json::array({"json"})},
            {"metadata", metadata},
            {"sessionId", session_id}};
  return j.dump();
}

std::string advertise(const std::vector<Channel>& channels) {
  Json list = Json::array();
  for (const Channel& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "json"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", "jsonschema"}});
  return Json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status(int level, const std::string& message) {
  return Json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

std::string message_data(uint32_t subscription, uint64_t time_ns, const std::string& payload) {
  std::string out;
  out.reserve(13 + payload.size());
  out.push_back('\x01');
  put_u32(out, subscription);
  put_u32(out, static_cast<uint32_t>(time_ns));
  put_u32(out, static_cast<uint32_t>(time_ns >> 32));
  out += payload;
  return out;
}

void Session::on_text(const std::string& text, const std::vector<Channel>& channels) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) bad("message", "not a JSON object");
  const auto op_it = j.find("op");
  if (op_it == j.end() || !op_it->is_string()) bad("message.op", "missing");
  const std::string op = *op_it;
  if (op == "subscribe") {
    const Json& subs = array_field(j, "subscriptions", op);
    for (size_t i = 0; i < subs.size(); ++i) {
      const std::string where = op + ".subscriptions[" + std::to_string(i) + "]";
      const uint32_t id = id_field(subs[i], "id", where), channel = id_field(subs[i], "channelId", where);
      bool known = false;
      for (const Channel& c : channels) known = known || c.id == channel;
      if (!known) bad(where + ".channelId", std::to_string(channel) + " is not an advertised channel");
      subscriptions_[id] = channel;
    }
  } else if (op == "unsubscribe") {
    const Json& ids = array_field(j, "subscriptionIds", op);
    for (const Json& id : ids) {
      if (!id.is_number_unsigned()) bad(op + ".subscriptionIds", "not an id");
      subscriptions_.erase(id.get<uint32_t>());
    }
  } else if (op == "advertise") {
    const Json& list = array_field(j, "channels", op);
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = op + ".channels[" + std::to_string(i) + "]";
      const uint32_t id = id_field(list[i], "id", where);
      const auto topic = list[i].find("topic");
      if (topic == list[i].end() || !topic->is_string()) bad(where + ".topic", "missing");
      const auto encoding = list[i].find("encoding");
      if (encoding == list[i].end() || *encoding != "json") bad(where + ".encoding", "not json (the only one taken)");
      client_channels_[id] = *topic;
    }
  } else if (op == "unadvertise") {
    const Json& ids = array_field(j, "channelIds", op);
    for (const Json& id : ids)
      if (id.is_number_unsigned()) client_channels_.erase(id.get<uint32_t>());
  } else {
    bad("message.op", "'" + op + "' is not an operation this server takes");
  }
}

ClientPublish Session::on_binary(const std::string& data) {
  if (data.empty() || data[0] != '\x01') bad("binary message", "not client message data (opcode 1)");
  if (data.size() < 5) bad("client message data", "shorter than its channel id");
  uint32_t channel = 0;
  for (int i = 0; i < 4; ++i) channel |= static_cast<uint32_t>(static_cast<uint8_t>(data[1 + i])) << (8 * i);
  const auto it = client_channels_.find(channel);
  if (it == client_channels_.end()) bad("client message data", "channel " + std::to_string(channel) + " was not advertised");
  return {it->second, data.substr(5)};
}

std::vector<uint32_t> Session::subscriptions_to(uint32_t channel) const {
  std::vector<uint32_t> ids;
  for (const auto& [id, c] : subscriptions_)
    if (c == channel) ids.push_back(id);
  return ids;
}

}  // namespace gs::view
