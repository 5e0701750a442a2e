#pragma once
// The proxy's ChannelMemory as a file: one line, every field of the last
// ChannelControl, replaced atomically on each command.
#include <string>

#include "proxy_node.h"

namespace gs::node {

class ChannelStateFile : public ChannelMemory {
 public:
  explicit ChannelStateFile(std::string path) : path_(std::move(path)) {}
  // None when absent; throws, naming the file, when its line is not a whole command.
  std::optional<wire::ChannelControl> read() override;
  void keep(const wire::ChannelControl& command) override;

 private:
  std::string path_;
};

}  // namespace gs::node
