#include "channel_state_file.h"

#include <fstream>
#include <sstream>

#include "gs/base/atomic_file.h"

namespace gs::node {

std::optional<wire::ChannelControl> ChannelStateFile::read() {
  std::ifstream in(path_);
  wire::ChannelControl c;
  if (in >> c.sequence >> c.model >> c.p >> c.burst >> c.depth >> c.period >> c.seed) return c;
  return std::nullopt;
}

void ChannelStateFile::keep(const wire::ChannelControl& c) {
  std::ostringstream s;
  s.precision(17);
  s << c.sequence << ' ' << c.model << ' ' << c.p << ' ' << c.burst << ' ' << c.depth << ' ' << c.period << ' ' << c.seed
    << '\n';
  write_file_atomic(path_, s.str());
}

}  // namespace gs::node
