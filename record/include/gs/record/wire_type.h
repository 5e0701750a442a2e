#pragma once
// From a WireType value to its C++ type: code written once as a generic lambda
// serves every wire type (subscribing, writing, encoding). The seam's own, under the
// name record/ has always used.
#include "gs/transport/wire_types.h"

namespace gs::record {

// Calls f with a null pointer of the wire type `type` names, returns what f returns.
using transport::with_wire_type;

}  // namespace gs::record
