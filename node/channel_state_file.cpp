#include "channel_state_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "gs/base/atomic_file.h"

namespace gs::node {

std::optional<wire::ChannelControl> ChannelStateFile::read() {
  std::ifstream in(path_);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);
  std::istringstream fields(line);
  wire::ChannelControl c;
  std::string rest;
  if (fields >> c.sequence >> c.model >> c.p >> c.burst >> c.depth >> c.period >> c.seed && !(fields >> rest))
    return c;
  throw std::runtime_error(path_ + ":1: '" + line +
                           "' is not a channel command (sequence model p burst depth period seed)");
}

void ChannelStateFile::keep(const wire::ChannelControl& c) {
  std::ostringstream s;
  s.precision(17);
  s << c.sequence << ' ' << c.model << ' ' << c.p << ' ' << c.burst << ' ' << c.depth << ' ' << c.period << ' ' << c.seed
    << '\n';
  write_file_atomic(path_, s.str());
}

}  // namespace gs::node
