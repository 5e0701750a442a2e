#include "state_file.h"

#include <fstream>

namespace gs::node {

std::optional<std::string> read_state_line(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);
  return line;
}

std::runtime_error unreadable_state(const std::string& path, const std::string& line, const std::string& what) {
  return std::runtime_error(path + ":1: '" + line + "' is not " + what);
}

}  // namespace gs::node
