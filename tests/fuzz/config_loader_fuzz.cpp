// Any text as a config file: it loads, or it is refused with a ConfigError. Any
// other exception, a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gs/config/config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const gs::Config c = gs::parse_config(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    (void)gs::parse_config(gs::to_yaml(c), "fuzz-round-trip.yaml");  // what it writes, it reads back
  } catch (const gs::ConfigError&) {
  }
  return 0;
}
