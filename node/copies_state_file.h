#pragma once
// The guide's CopiesMemory as a file: one line, the team's last V adjust, replaced
// atomically when it changes.
#include <string>

#include "guide_node.h"

namespace gs::node {

class CopiesStateFile : public CopiesMemory {
 public:
  explicit CopiesStateFile(std::string path) : path_(std::move(path)) {}
  std::optional<int> read() override;  // none when absent; throws, naming the file, when not a V (1 to 63)
  void keep(int copies) override;

 private:
  std::string path_;
  std::optional<int> kept_;  // every scout broadcasts the same V: written once
};

}  // namespace gs::node
