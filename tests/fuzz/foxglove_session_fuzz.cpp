// Any bytes from a WebSocket client of gs-view, as a text message and as a binary
// one: the session must refuse what it cannot take with std::invalid_argument (what
// gs-view answers as a status), never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "gs/view/foxglove.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gs::view;
  static const std::vector<Channel> channels = {{0, "gs/view/world", "gs.wire.WorldState", "{}"},
                                                {1, "gs/channel/stats", "gs.wire.ChannelStats", "{}"}};
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  Session s;
  try {
    s.on_text(bytes, channels);
  } catch (const std::invalid_argument&) {
  }
  s.on_text(R"({"op":"advertise","channels":[{"id":1,"topic":"gs/channel/control","encoding":"json"}]})", channels);
  try {
    s.on_binary(bytes);
  } catch (const std::invalid_argument&) {
  }
  (void)s.subscriptions_to(0);
  return 0;
}
