#pragma once
// A small command-line parser shared by the tools: `--name value`, `--name=value`,
// `--flag` and positionals, every option declared up front so that a typo is an
// error ("unknown option --sed"), never silently ignored.
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::cli {

// A bad command line: the tool prints it and exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // value_options take a value; flags do not.
  Args(int argc, char** argv, int first, const std::set<std::string>& value_options,
       const std::set<std::string>& flags);

  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  std::string required(const std::string& name) const;
  long integer(const std::string& name, long fallback, long min, long max) const;
  double real(const std::string& name, double fallback, double min, double max) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positionals_;
};

// Parses a whole string as a number, or throws UsageError naming `what`.
long parse_integer(const std::string& text, const std::string& what, long min, long max);
double parse_real(const std::string& text, const std::string& what, double min, double max);

}  // namespace gs::cli
