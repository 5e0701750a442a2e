#include "json_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "gs/base/atomic_file.h"

namespace gs::json {

namespace {

std::string scalar(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

bool structured(const Json& j) { return j.is_object() || j.is_array(); }

// A non-empty list whose every element is an object or a list: one element a line.
bool record_list(const Json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const Json& e : j)
    if (!structured(e)) return false;
  return true;
}

void one_line(std::string& out, const Json& j) {
  if (j.is_object()) {
    out += '{';
    const char* sep = "";
    for (const auto& item : j.items()) {
      out += sep;
      out += scalar(Json(item.key()));
      out += ": ";
      one_line(out, item.value());
      sep = ", ";
    }
    out += '}';
  } else if (j.is_array()) {
    bool scalars = true;
    for (const Json& e : j) scalars = scalars && !structured(e);
    const char* between = scalars ? "," : ", ";  // a list of numbers stays short
    out += '[';
    const char* sep = "";
    for (const Json& e : j) {
      out += sep;
      one_line(out, e);
      sep = between;
    }
    out += ']';
  } else {
    out += scalar(j);
  }
}

[[noreturn]] void bad(const std::string& where, const char* key, const std::string& what) {
  throw std::runtime_error(where + ": \"" + key + "\" " + what);
}

const Json& member(const Json& object, const char* key, const std::string& where) {
  if (!object.is_object()) throw std::runtime_error(where + ": not a JSON object");
  const auto it = object.find(key);
  if (it == object.end()) bad(where, key, "is missing");
  return *it;
}

[[noreturn]] void wrong_type(const Json& v, const std::string& where, const char* key, const char* want) {
  const std::string is = v.is_null()                      ? "null"
                         : v.is_object() || v.is_array() ? std::string("an ") + v.type_name()
                                                          : std::string("a ") + v.type_name();
  bad(where, key, "is " + is + ", not " + want);
}

}  // namespace

std::string line(const Json& j) {
  std::string out;
  one_line(out, j);
  return out;
}

std::string layout(const Json& j) {
  if (!j.is_object() || j.empty()) return line(j) + "\n";
  std::string out = "{\n";
  const char* sep = "";
  for (const auto& item : j.items()) {
    out += sep;
    out += "  " + scalar(Json(item.key())) + ": ";
    if (record_list(item.value())) {
      out += "[\n";
      const char* between = "";
      for (const Json& e : item.value()) {
        out += between;
        out += "    ";
        one_line(out, e);
        between = ",\n";
      }
      out += "\n  ]";
    } else {
      one_line(out, item.value());
    }
    sep = ",\n";
  }
  return out + "\n}\n";
}

void write_atomic(const std::string& path, const Json& j) { write_file_atomic(path, layout(j)); }

Json parse(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann's message begins "[json.exception.parse_error.101] parse error at ...".
    const std::string what = e.what();
    const size_t at = what.find("] ");
    throw std::runtime_error(where + ": not JSON (" + (at == std::string::npos ? what : what.substr(at + 2)) + ")");
  }
}

Json read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse(text, path);
}

double number(const Json& object, const char* key, const std::string& where) {
  const Json& v = member(object, key, where);
  if (!v.is_number()) wrong_type(v, where, key, "a number");
  return v.get<double>();
}

int64_t integer(const Json& object, const char* key, const std::string& where, int64_t min, int64_t max) {
  const Json& v = member(object, key, where);
  if (!v.is_number_integer()) wrong_type(v, where, key, "an integer");
  bool fits = false;
  if (v.is_number_unsigned()) {  // what nlohmann reads a non-negative integer as
    const uint64_t u = v.get<uint64_t>();
    fits = max >= 0 && u <= static_cast<uint64_t>(max) && (min <= 0 || u >= static_cast<uint64_t>(min));
  } else {
    const int64_t s = v.get<int64_t>();
    fits = s >= min && s <= max;
  }
  if (!fits) bad(where, key, "is " + scalar(v) + ", out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v.is_number_unsigned() ? static_cast<int64_t>(v.get<uint64_t>()) : v.get<int64_t>();
}

bool boolean(const Json& object, const char* key, const std::string& where) {
  const Json& v = member(object, key, where);
  if (!v.is_boolean()) wrong_type(v, where, key, "true or false");
  return v.get<bool>();
}

std::string string(const Json& object, const char* key, const std::string& where) {
  const Json& v = member(object, key, where);
  if (!v.is_string()) wrong_type(v, where, key, "a string");
  return v.get<std::string>();
}

}  // namespace gs::json
