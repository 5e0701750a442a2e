#include "copies_state_file.h"

#include <fstream>

#include "gs/base/atomic_file.h"
#include "gs/link/vote.h"

namespace gs::node {

std::optional<int> CopiesStateFile::read() {
  std::ifstream in(path_);
  int copies = 0;
  if (in >> copies && copies >= 1 && copies <= kMaxCopies) return kept_ = copies;
  return std::nullopt;
}

void CopiesStateFile::keep(int copies) {
  if (kept_ == copies) return;
  write_file_atomic(path_, std::to_string(copies) + "\n");
  kept_ = copies;
}

}  // namespace gs::node
