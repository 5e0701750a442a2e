// Any text as a config file: it loads, or it is refused with a ConfigError. Any
// other exception, a crash, a hang or a sanitizer report is a bug. What it loads,
// it writes back, and that it reads back to the same config: a refused or changed
// round trip aborts (RELIABILITY.md: "what it writes back, it reads").
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gs/config/config.h"

namespace {

[[noreturn]] void round_trip_broken(const std::string& why, const std::string& yaml) {
  std::fprintf(stderr, "config round trip: %s\n--- written ---\n%s\n", why.c_str(), yaml.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gs::Config c;
  try {
    c = gs::parse_config(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const gs::ConfigError&) {
    return 0;
  }
  const std::string written = gs::to_yaml(c);
  gs::Config again;
  try {
    again = gs::parse_config(written, "fuzz-round-trip.yaml");
  } catch (const gs::ConfigError& e) {
    round_trip_broken(std::string("refused what it wrote: ") + e.what(), written);
  }
  if (!gs::says_the_same(c, again)) round_trip_broken("read back as another config:\n" + gs::to_yaml(again), written);
  return 0;
}
