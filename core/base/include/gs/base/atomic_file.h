#pragma once
// Results people look at are written whole or not at all: into a temporary file
// beside the target, then renamed over it (rename is atomic on POSIX).
#include <string>

namespace gs {

// Throws std::runtime_error naming the path when it cannot write.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace gs
