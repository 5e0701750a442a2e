#include "machine.h"

#include <cstdio>

namespace gs::node {

void Context::log(const char* format, ...) {
  char message[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(message, sizeof message, format, args);
  va_end(args);
  log_line(message);
}

}  // namespace gs::node
