// Any bytes as an MCAP file: the reader must refuse bad input with a McapError (the
// record and its offset), never crash, hang or read out of bounds; and every message
// it hands on goes through the JSON decoder of its channel's wire type, which must
// refuse bad payloads with std::invalid_argument alone.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "gs/record/mcap.h"
#include "gs/record/wire_json.h"
#include "gs/record/wire_type.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gs;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::map<uint16_t, std::string> schema_names;
  std::map<uint16_t, uint16_t> channel_schema;
  record::McapVisitor v;
  v.on_schema = [&](const record::Schema& s) { schema_names[s.id] = s.name; };
  v.on_channel = [&](const record::Channel& c) { channel_schema[c.id] = c.schema_id; };
  v.on_message = [&](const record::Message& m) {
    const std::string& name = schema_names[channel_schema[m.channel_id]];
    for (size_t t = 0; t < transport::kWireTypeCount; ++t) {
      const auto type = static_cast<transport::WireType>(t);
      if (record::schema_name(type) != name) continue;
      try {
        record::with_wire_type(type, [&](auto* p) { return (record::from_json<std::remove_pointer_t<decltype(p)>>(m.data), 0); });
      } catch (const std::invalid_argument&) {
      }
    }
  };
  try {
    record::read_mcap(bytes, "fuzz", v);
  } catch (const record::McapError&) {
  }
  return 0;
}
