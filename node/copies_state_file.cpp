#include "copies_state_file.h"

#include "gs/base/atomic_file.h"
#include "gs/link/vote.h"
#include "state_file.h"

namespace gs::node {

std::optional<int> CopiesStateFile::read() {
  const std::optional<std::string> kept = read_state_line(path_);
  if (!kept) return std::nullopt;
  const std::string& line = *kept;
  size_t used = 0;
  int copies = 0;
  try {
    copies = std::stoi(line, &used);
  } catch (const std::logic_error&) {
    used = 0;  // not a number, or out of int's range
  }
  if (used == 0 || used != line.size() || copies < 1 || copies > kMaxCopies)
    throw unreadable_state(path_, line, "a V (1 to " + std::to_string(kMaxCopies) + ")");
  return kept_ = copies;
}

void CopiesStateFile::keep(int copies) {
  if (kept_ == copies) return;
  write_file_atomic(path_, std::to_string(copies) + "\n");
  kept_ = copies;
}

}  // namespace gs::node
