#pragma once
// The wire types (gs/transport/wire.h) as JSON, the encoding a recording stores so
// that Foxglove or any MCAP reader shows them: one JSON Schema per type, encoders,
// and checked decoders (a missing field or a value out of its type's range is an
// std::invalid_argument naming the field). Byte sequences (a frame's bits) are hex
// strings: two characters a byte, MSB first as on the wire.
#include <string>

#include "gs/transport/participant.h"
#include "gs/transport/wire.h"

namespace gs::record {

// "gs.wire.LinkFrame": the schema's name, as the IDL names the struct.
std::string schema_name(transport::WireType type);
// A JSON Schema (draft 2020-12) object describing the type's JSON form.
std::string json_schema(transport::WireType type);

// Any wire type (instantiated for each of GS_WIRE_TYPES).
template <class T>
std::string to_json(const T& s);

// Decodes what to_json wrote; throws std::invalid_argument ("LinkFrame.step: ...").
template <class T>
T from_json(const std::string& text);

}  // namespace gs::record
