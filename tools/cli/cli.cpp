#include "cli.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace gs::cli {

Args::Args(int argc, char** argv, int first, const std::set<std::string>& value_options,
           const std::set<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positionals_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (flags.count(name)) {
      if (inline_value) throw UsageError("option --" + name + " takes no value");
      flags_.insert(name);
    } else if (value_options.count(name)) {
      if (inline_value) {
        values_[name] = *inline_value;
      } else if (i + 1 < argc) {
        values_[name] = argv[++i];
      } else {
        throw UsageError("option --" + name + " needs a value");
      }
    } else {
      throw UsageError("unknown option --" + name);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::string Args::required(const std::string& name) const {
  const auto v = value(name);
  if (!v) throw UsageError("option --" + name + " is required");
  return *v;
}

long Args::integer(const std::string& name, long fallback, long min, long max) const {
  const auto v = value(name);
  return v ? parse_integer(*v, "--" + name, min, max) : fallback;
}

double Args::real(const std::string& name, double fallback, double min, double max) const {
  const auto v = value(name);
  return v ? parse_real(*v, "--" + name, min, max) : fallback;
}

long parse_integer(const std::string& text, const std::string& what, long min, long max) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError(what + ": '" + text + "' is not an integer");
  if (v < min || v > max)
    throw UsageError(what + ": " + text + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v;
}

double parse_real(const std::string& text, const std::string& what, double min, double max) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || v != v)
    throw UsageError(what + ": '" + text + "' is not a number");
  if (v < min || v > max) {
    std::ostringstream s;
    s << what << ": " << text << " is outside [" << min << ", " << max << "]";
    throw UsageError(s.str());
  }
  return v;
}

}  // namespace gs::cli
