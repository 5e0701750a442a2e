#pragma once
// Reading one YAML map of a config file with the checks every section needs, so
// that a section's reader is a list of get() calls and a finish(). yaml-cpp's own
// conversions are lenient (as<int>() takes "0x10", as<bool>() takes "yes") and
// know nothing of positions; these are strict and report FILE:LINE:COL: KEY.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gs::config_detail {

// Throws ConfigError at mark (0-based, as yaml-cpp gives it).
[[noreturn]] void fail_at(const std::string& file, const YAML::Mark& mark, const std::string& key,
                          const std::string& message);

// What a node holds, for "found ...": "a map", "integer 5", "string 'abc'".
std::string describe(const YAML::Node& node);

// Whether node is a plain (unquoted) scalar spelling an integer.
bool is_integer(const YAML::Node& node);

class MapReader {
 public:
  // node must be a map, or null (a section whose keys are all commented out);
  // anything else throws. path is the map's dotted key ("" at the top level);
  // mark is where errors about the map itself go (a missing key, a wrong type).
  MapReader(const YAML::Node& node, std::string path, std::string file, const YAML::Mark& mark);

  // Each get() reads key into out and returns true when the key is present; an
  // absent key leaves out as it is (the default). Wrong types and values outside
  // [min, max] throw.
  bool get(const std::string& key, int& out, int min = std::numeric_limits<int>::min(),
           int max = std::numeric_limits<int>::max());
  bool get(const std::string& key, long& out, long min, long max);
  // A non-empty list of integers, each in [min, max].
  bool get(const std::string& key, std::vector<int>& out, int min, int max);
  bool get(const std::string& key, double& out, double min = std::numeric_limits<double>::lowest(),
           double max = std::numeric_limits<double>::max());
  bool get(const std::string& key, uint64_t& out);
  bool get(const std::string& key, bool& out);     // only true or false
  bool get(const std::string& key, std::string& out);  // any scalar
  // A nested map; an absent key gives an empty one, so every key takes its default.
  MapReader section(const std::string& key);
  // The value of a key with a syntax of its own; nullptr when absent.
  const YAML::Node* value(const std::string& key);

  bool has(const std::string& key) const;
  std::string path_of(const std::string& key) const;  // "link" + "copies" -> "link.copies"

  // Throws about key, at its value when present, else at the map.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // Throws about key at another key's position (a defaulted value that breaks a rule).
  [[noreturn]] void fail_at_key(const std::string& position_key, const std::string& key,
                                const std::string& message) const;

  // Rejects the first key (in file order) that no get(), section() or value() asked
  // for, listing the keys that were asked for. Call it after every get().
  void finish() const;

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };

  // Records key as known and returns its entry, or nullptr when absent.
  const Entry* lookup(const std::string& key);
  const Entry* find(const std::string& key) const;
  // Where an error about a value goes: an empty value has no text, and yaml-cpp
  // gives it the position of the next token, so it goes at its key.
  static YAML::Mark value_mark(const Entry& entry);
  [[noreturn]] void fail_type(const Entry& entry, const std::string& expected) const;
  template <typename T>
  T integer_at(const YAML::Node& node, const YAML::Mark& mark, const std::string& key_path, T min, T max) const;

  std::vector<Entry> entries_;
  std::vector<std::string> known_;  // keys asked for, in the order asked
  std::string path_;
  std::string file_;
  YAML::Mark mark_;
};

}  // namespace gs::config_detail
