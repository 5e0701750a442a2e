#include "gs/record/wire_json.h"

#include <limits>
#include <stdexcept>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "gs/transport/wire_types.h"

namespace gs::record {

using nlohmann::json;

namespace {

// v(name, member) for each field of the wire type, in the IDL's order, from its table
// (gs/transport/wire.h): the encoder, the decoder and the schema below all walk it.
// `S` is const or not.
template <class S, class V> void each_field(S& s, V&& v) {
  wire::for_each_field<std::remove_const_t<S>>([&](const auto& f) { v(f.name, s.*f.member); });
}

// WorldState.fields are small numbers a reader wants to see as numbers; frame bits
// are a bit string, shorter and clearer in hex.
bool as_hex(const char* name) { return std::string(name) == "bits" || std::string(name) == "erased"; }

std::string hex(const std::vector<uint8_t>& v) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  out.reserve(v.size() * 2);
  for (uint8_t b : v) out += digits[b >> 4], out += digits[b & 15];
  return out;
}

int nibble(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Written straight into a string, in the fields' order: a recorder encodes every
// sample of the run, and building a json object first (a map node per field) cost
// several times as much.
struct Encode {
  std::string& out;
  template <class T> void operator()(const char* name, const T& value) const {
    out += out.size() > 1 ? ",\"" : "\"";
    out += name;
    out += "\":";
    if constexpr (std::is_same_v<T, bool>) {
      out += value ? "true" : "false";
    } else if constexpr (std::is_integral_v<T>) {
      out += std::to_string(value);
    } else if constexpr (std::is_same_v<T, std::vector<uint8_t>>) {
      if (as_hex(name)) {
        out += '"' + hex(value) + '"';
      } else {
        out += '[';
        for (size_t i = 0; i < value.size(); ++i) out += (i ? "," : "") + std::to_string(value[i]);
        out += ']';
      }
    } else {
      out += json(value).dump();  // strings escaped, doubles in their shortest exact form
    }
  }
};

struct Decode {
  const json& j;
  const char* type;
  [[noreturn]] void fail(const char* name, const std::string& what) const {
    throw std::invalid_argument(std::string(type) + "." + name + ": " + what);
  }
  template <class T> void operator()(const char* name, T& out) const {
    const auto it = j.find(name);
    if (it == j.end()) fail(name, "missing");
    const json& v = *it;
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) fail(name, "not true or false");
      out = v.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) fail(name, "not an integer");
      if (v.is_number_unsigned()) {
        if (v.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<T>::max())) fail(name, v.dump() + " is out of range");
        out = static_cast<T>(v.get<uint64_t>());
      } else {  // negative: json keeps non-negative integers unsigned
        if (v.get<int64_t>() < static_cast<int64_t>(std::numeric_limits<T>::min())) fail(name, v.dump() + " is out of range");
        out = static_cast<T>(v.get<int64_t>());
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!v.is_number()) fail(name, "not a number");
      out = v.get<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) fail(name, "not a string");
      out = v.get<std::string>();
    } else {
      static_assert(std::is_same_v<T, std::vector<uint8_t>>);
      out.clear();
      if (as_hex(name)) {
        if (!v.is_string() || v.get_ref<const std::string&>().size() % 2) fail(name, "not a hex string of whole bytes");
        const auto& s = v.get_ref<const std::string&>();
        for (size_t i = 0; i < s.size(); i += 2) {
          const int hi = nibble(s[i]), lo = nibble(s[i + 1]);
          if (hi < 0 || lo < 0) fail(name, "not a hex string of whole bytes");
          out.push_back(static_cast<uint8_t>(hi * 16 + lo));
        }
      } else {
        if (!v.is_array()) fail(name, "not an array");
        for (const auto& e : v) {
          if (!e.is_number_unsigned() || e.get<uint64_t>() > 255) fail(name, "an element is not a byte (0 to 255)");
          out.push_back(static_cast<uint8_t>(e.get<uint64_t>()));
        }
      }
    }
  }
};

struct Describe {
  json& properties;
  json& required;
  template <class T> void operator()(const char* name, const T&) const {
    json p;
    if constexpr (std::is_same_v<T, bool>) {
      p["type"] = "boolean";
    } else if constexpr (std::is_integral_v<T>) {
      p = {{"type", "integer"}, {"minimum", std::numeric_limits<T>::min()}, {"maximum", std::numeric_limits<T>::max()}};
    } else if constexpr (std::is_floating_point_v<T>) {
      p["type"] = "number";
    } else if constexpr (std::is_same_v<T, std::string>) {
      p["type"] = "string";
    } else if (as_hex(name)) {
      p = {{"type", "string"}, {"pattern", "^([0-9a-f]{2})*$"}, {"description", "bytes in hex, MSB first"}};
    } else {
      p = {{"type", "array"}, {"items", {{"type", "integer"}, {"minimum", 0}, {"maximum", 255}}}};
    }
    properties[name] = p;
    required.push_back(name);
  }
};

template <class T> const char* type_name() { return transport::wire_type_name<T>(); }

template <class T> std::string encode(const T& s) {
  std::string out = "{";
  each_field(s, Encode{out});
  return out + "}";
}

template <class T> std::string schema_of() {
  json properties = json::object(), required = json::array();
  const T sample{};
  each_field(sample, Describe{properties, required});
  return json{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
              {"title", std::string("gs.wire.") + type_name<T>()},
              {"type", "object"},
              {"properties", properties},
              {"required", required}}
      .dump();
}

}  // namespace

std::string schema_name(transport::WireType type) {
  return std::string("gs.wire.") + transport::wire_type_name(type);
}

std::string json_schema(transport::WireType type) {
  return transport::with_wire_type(type, [](auto* t) { return schema_of<std::remove_pointer_t<decltype(t)>>(); });
}

template <class T> std::string to_json(const T& s) { return encode(s); }

template <class T>
T from_json(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument(std::string(type_name<T>()) + ": not valid JSON");
  if (!j.is_object()) throw std::invalid_argument(std::string(type_name<T>()) + ": not a JSON object");
  T s{};
  each_field(s, Decode{j, type_name<T>()});
  return s;
}

#define GS_RECORD_INSTANTIATE(T)                                   \
  template std::string to_json<wire::T>(const wire::T&);           \
  template wire::T from_json<wire::T>(const std::string&);
GS_WIRE_TYPES(GS_RECORD_INSTANTIATE)
#undef GS_RECORD_INSTANTIATE

}  // namespace gs::record
