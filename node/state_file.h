#pragma once
// A process's kept state (the proxy's last channel command, the guide's V): one line
// in a file the process replaces atomically (write_file_atomic) as the state changes.
#include <optional>
#include <stdexcept>
#include <string>

namespace gs::node {

// The file's first line; none when there is no such file.
std::optional<std::string> read_state_line(const std::string& path);

// "PATH:1: 'LINE' is not WHAT": a kept line that cannot be read.
std::runtime_error unreadable_state(const std::string& path, const std::string& line, const std::string& what);

}  // namespace gs::node
