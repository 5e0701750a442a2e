#include "channel_state_file.h"

#include <sstream>

#include "gs/base/atomic_file.h"
#include "state_file.h"

namespace gs::node {

std::optional<wire::ChannelControl> ChannelStateFile::read() {
  const std::optional<std::string> line = read_state_line(path_);
  if (!line) return std::nullopt;
  std::istringstream fields(*line);
  wire::ChannelControl c;
  std::string rest;
  if (fields >> c.sequence >> c.model >> c.p >> c.burst >> c.depth >> c.period >> c.seed && !(fields >> rest))
    return c;
  throw unreadable_state(path_, *line, "a channel command (sequence model p burst depth period seed)");
}

void ChannelStateFile::keep(const wire::ChannelControl& c) {
  std::ostringstream s;
  s.precision(17);
  s << c.sequence << ' ' << c.model << ' ' << c.p << ' ' << c.burst << ' ' << c.depth << ' ' << c.period << ' ' << c.seed
    << '\n';
  write_file_atomic(path_, s.str());
}

}  // namespace gs::node
