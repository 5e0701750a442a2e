#include "map_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>
#include <utility>

#include "gs/config/config.h"

namespace gs::config_detail {

namespace {

// How a scalar reads under YAML 1.2's core schema, restricted to what a config
// needs. A quoted or explicitly tagged scalar is always a string: "5" is not 5.
enum class ScalarKind { Integer, Float, Bool, String };

bool is_integer_text(const std::string& text) {
  const size_t first_digit = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  if (first_digit == text.size()) return false;
  for (size_t i = first_digit; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

// from_chars takes no '+'; YAML does.
const char* skip_plus(const std::string& text) { return text.data() + (text[0] == '+' ? 1 : 0); }

// errc{} on success; result_out_of_range for a number too large for a double.
std::errc parse_double(const std::string& text, double& out) {
  if (text.empty()) return std::errc::invalid_argument;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(skip_plus(text), end, out);
  if (ec == std::errc::invalid_argument || ptr != end) return std::errc::invalid_argument;
  return ec;
}

ScalarKind kind_of(const YAML::Node& scalar) {
  if (scalar.Tag() != "?") return ScalarKind::String;
  const std::string& text = scalar.Scalar();
  if (text == "true" || text == "false") return ScalarKind::Bool;
  if (is_integer_text(text)) return ScalarKind::Integer;
  double ignored = 0.0;
  if (parse_double(text, ignored) != std::errc::invalid_argument) return ScalarKind::Float;
  return ScalarKind::String;
}

template <typename T>
std::string number_text(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// "must be at least 1", "must be in [0, 0.5]": the bounds a caller set, not the type's.
template <typename T>
std::string range_text(T min, T max) {
  const bool no_min = min == std::numeric_limits<T>::lowest();
  const bool no_max = max == std::numeric_limits<T>::max();
  if (no_max && !no_min) return "must be at least " + number_text(min);
  if (no_min && !no_max) return "must be at most " + number_text(max);
  return "must be in [" + number_text(min) + ", " + number_text(max) + "]";
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

void fail_at(const std::string& file, const YAML::Mark& mark, const std::string& key,
             const std::string& message) {
  const bool positioned = !mark.is_null();
  throw ConfigError(file, positioned ? mark.line + 1 : 0, positioned ? mark.column + 1 : 0, key, message);
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Undefined: return "nothing";
    case YAML::NodeType::Scalar: break;
  }
  switch (kind_of(node)) {
    case ScalarKind::Integer: return "integer " + node.Scalar();
    case ScalarKind::Float: return "float " + node.Scalar();
    case ScalarKind::Bool: return "bool " + node.Scalar();
    case ScalarKind::String: break;
  }
  return "string '" + node.Scalar() + "'";
}

bool is_integer(const YAML::Node& node) { return node.IsScalar() && kind_of(node) == ScalarKind::Integer; }

MapReader::MapReader(const YAML::Node& node, std::string path, std::string file, const YAML::Mark& mark)
    : path_(std::move(path)), file_(std::move(file)), mark_(mark) {
  if (node.IsNull()) return;
  if (!node.IsMap()) fail_at(file_, mark_, path_, "expected a map of keys, found " + describe(node));
  for (const auto& key_value : node) {
    const YAML::Node& key = key_value.first;
    if (!key.IsScalar()) fail_at(file_, key.Mark(), path_, "expected a key name, found " + describe(key));
    const std::string& name = key.Scalar();
    // yaml-cpp keeps both entries of a repeated key; node[key] would silently take the first.
    if (const Entry* first = find(name))
      fail_at(file_, key.Mark(), path_of(name),
              "duplicate key '" + name + "' (first given at line " + std::to_string(first->key_node.Mark().line + 1) +
                  ")");
    entries_.push_back({name, key, key_value.second});
  }
}

const MapReader::Entry* MapReader::find(const std::string& key) const {
  for (const Entry& entry : entries_)
    if (entry.key == key) return &entry;
  return nullptr;
}

const MapReader::Entry* MapReader::lookup(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  return find(key);
}

YAML::Mark MapReader::value_mark(const Entry& entry) {
  return entry.value.IsNull() ? entry.key_node.Mark() : entry.value.Mark();
}

void MapReader::fail_type(const Entry& entry, const std::string& expected) const {
  fail_at(file_, value_mark(entry), path_of(entry.key), "expected " + expected + ", found " + describe(entry.value));
}

template <typename T>
T MapReader::integer_at(const YAML::Node& node, const YAML::Mark& mark, const std::string& key_path, T min,
                        T max) const {
  if (!is_integer(node)) fail_at(file_, mark, key_path, "expected an integer, found " + describe(node));
  const std::string& text = node.Scalar();
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(skip_plus(text), text.data() + text.size(), value);
  if (ec != std::errc{} || value < min || value > max)
    fail_at(file_, mark, key_path, range_text(min, max) + ", got " + text);
  return static_cast<T>(value);
}

bool MapReader::get(const std::string& key, int& out, int min, int max) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  out = integer_at(entry->value, value_mark(*entry), path_of(key), min, max);
  return true;
}

bool MapReader::get(const std::string& key, long& out, long min, long max) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  out = integer_at(entry->value, value_mark(*entry), path_of(key), min, max);
  return true;
}

bool MapReader::get(const std::string& key, std::vector<int>& out, int min, int max) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  if (!entry->value.IsSequence() || entry->value.size() == 0) fail_type(*entry, "a list of integers, e.g. [128, 128]");
  std::vector<int> values;
  for (size_t i = 0; i < entry->value.size(); ++i) {
    const YAML::Node element = entry->value[i];
    values.push_back(integer_at(element, element.Mark(), path_of(key) + "[" + std::to_string(i) + "]", min, max));
  }
  out = std::move(values);
  return true;
}

bool MapReader::get(const std::string& key, double& out, double min, double max) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  const YAML::Node& node = entry->value;
  if (!node.IsScalar() || (kind_of(node) != ScalarKind::Float && kind_of(node) != ScalarKind::Integer))
    fail_type(*entry, "a number");
  double value = 0.0;
  if (parse_double(node.Scalar(), value) != std::errc{} || !std::isfinite(value))
    fail(key, "must be a finite number, got " + node.Scalar());
  if (value < min || value > max) fail(key, range_text(min, max) + ", got " + node.Scalar());
  out = value;
  return true;
}

bool MapReader::get(const std::string& key, uint64_t& out) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  const std::string& text = entry->value.Scalar();
  if (!is_integer(entry->value) || text[0] == '-') fail_type(*entry, "an unsigned integer");
  uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(skip_plus(text), text.data() + text.size(), value);
  if (ec != std::errc{}) fail(key, "must be at most " + number_text(std::numeric_limits<uint64_t>::max()) + ", got " + text);
  out = value;
  return true;
}

bool MapReader::get(const std::string& key, bool& out) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  if (!entry->value.IsScalar() || kind_of(entry->value) != ScalarKind::Bool) fail_type(*entry, "true or false");
  out = entry->value.Scalar() == "true";
  return true;
}

bool MapReader::get(const std::string& key, std::string& out) {
  const Entry* entry = lookup(key);
  if (!entry) return false;
  if (!entry->value.IsScalar()) fail_type(*entry, "a string");
  out = entry->value.Scalar();
  return true;
}

MapReader MapReader::section(const std::string& key) {
  const Entry* entry = lookup(key);
  if (!entry) return MapReader(YAML::Node(YAML::NodeType::Null), path_of(key), file_, mark_);
  return MapReader(entry->value, path_of(key), file_, value_mark(*entry));
}

const YAML::Node* MapReader::value(const std::string& key) {
  const Entry* entry = lookup(key);
  return entry ? &entry->value : nullptr;
}

bool MapReader::has(const std::string& key) const { return find(key) != nullptr; }

std::string MapReader::path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void MapReader::fail(const std::string& key, const std::string& message) const { fail_at_key(key, key, message); }

void MapReader::fail_at_key(const std::string& position_key, const std::string& key,
                            const std::string& message) const {
  const Entry* entry = find(position_key);
  fail_at(file_, entry ? value_mark(*entry) : mark_, path_of(key), message);
}

void MapReader::finish() const {
  for (const Entry& entry : entries_)
    if (std::find(known_.begin(), known_.end(), entry.key) == known_.end())
      fail_at(file_, entry.key_node.Mark(), path_of(entry.key),
              "unknown key '" + entry.key + "' (expected one of: " + join(known_) + ")");
}

}  // namespace gs::config_detail
