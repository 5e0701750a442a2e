// open_participant and choose_vendor: the vendor-neutral entry to the seam.
#include <unistd.h>

#include <cerrno>  // program_invocation_short_name (glibc)
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "backends.h"
#include "gs/transport/participant.h"

namespace gs::transport {
namespace {

bool known_vendor(const std::string& name) { return name == "fastdds" || name == "cyclonedds"; }

std::string unknown_vendor(const std::string& name) {
  return "unknown DDS vendor '" + name + "' (fastdds, cyclonedds)";
}

}  // namespace

std::string participant_name() {
  return std::string(program_invocation_short_name) + " pid " + std::to_string(getpid());
}

std::string hex_bytes(const uint8_t* bytes, size_t n) {
  static const char* const kDigits = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < n; ++i) {
    out += kDigits[bytes[i] >> 4];
    out += kDigits[bytes[i] & 15];
  }
  return out;
}

std::unique_ptr<Participant> open_participant(const std::string& vendor, int domain) {
  // RTPS ports are 7400 + 250 * domain + ...: past 232 they leave the port range (and
  // Cyclone would read -1 as its default domain).
  if (domain < 0 || domain > 232)
    throw std::invalid_argument("DDS domain " + std::to_string(domain) + " out of range (0 to 232)");
  if (vendor == "fastdds") return open_fastdds(domain);
  if (vendor == "cyclonedds") return open_cyclonedds(domain);
  throw std::invalid_argument(unknown_vendor(vendor));
}

std::string choose_vendor(const std::optional<std::string>& flag) {
  if (flag) {
    if (!known_vendor(*flag)) throw std::invalid_argument("--dds=" + *flag + ": " + unknown_vendor(*flag));
    return *flag;
  }
  const char* env = std::getenv("GS_DDS");
  if (env != nullptr && *env != '\0') {
    if (!known_vendor(env)) throw std::invalid_argument(std::string("GS_DDS=") + env + ": " + unknown_vendor(env));
    return env;
  }
  return "cyclonedds";
}

}  // namespace gs::transport
