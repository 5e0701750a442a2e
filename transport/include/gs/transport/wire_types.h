#pragma once
// Everything derived from the one list of wire types (GS_WIRE_TYPES, gs/transport/wire.h)
// and their field tables: the WireType enum and WireTypeOf, wire::Sample (a variant of
// every type, its index the type's WireType), with_wire_type (a WireType value to its
// C++ type, for code written once as a generic lambda), the types' names, and
// for_each_field (a type's table, walked at compile time).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include "gs/transport/wire.h"

namespace gs::wire {

namespace detail {
template <class First, class... T> struct VariantOfRest { using type = std::variant<T...>; };
}  // namespace detail
// One sample of any wire type; index() is its transport::WireType.
#define GS_WIRE_TYPES_LIST_(T) , T
using Sample = typename detail::VariantOfRest<void GS_WIRE_TYPES(GS_WIRE_TYPES_LIST_)>::type;
#undef GS_WIRE_TYPES_LIST_

// S::table(), once per type, a constant.
template <class S> inline constexpr auto kTable = S::table();

// f(field) for each field of S in the IDL's order (see wire::Field).
template <class S, class F> constexpr void for_each_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kTable<S>);
}

namespace detail {
// Sequences and strings carry the IDL's bound, nothing else has one.
template <class S> constexpr bool bounds_given() {
  bool ok = true;
  for_each_field<S>([&](const auto& field) {
    using M = typename std::decay_t<decltype(field)>::type;
    constexpr bool bounded = std::is_same_v<M, std::string> || std::is_same_v<M, std::vector<uint8_t>>;
    if (bounded != (field.bound > 0)) ok = false;
  });
  return ok;
}
}  // namespace detail

}  // namespace gs::wire

namespace gs::transport {

enum class WireType : uint8_t {
#define GS_WIRE_TYPES_ENUM_(T) T,
  GS_WIRE_TYPES(GS_WIRE_TYPES_ENUM_)
#undef GS_WIRE_TYPES_ENUM_
};
constexpr size_t kWireTypeCount = std::variant_size_v<wire::Sample>;

template <class T> struct WireTypeOf;  // only for the wire types
#define GS_WIRE_TYPES_OF_(T)                                                                      \
  template <> struct WireTypeOf<wire::T> { static constexpr WireType value = WireType::T; };      \
  static_assert(std::is_same_v<std::variant_alternative_t<static_cast<size_t>(WireType::T), wire::Sample>, wire::T>); \
  static_assert(wire::detail::bounds_given<wire::T>(), #T ": a sequence or string without its bound, or a bound on a scalar");
GS_WIRE_TYPES(GS_WIRE_TYPES_OF_)
#undef GS_WIRE_TYPES_OF_

// "LinkFrame": the type's name in gs::wire and in the IDL (module gs::idl).
inline const char* wire_type_name(WireType type) {
  switch (type) {
#define GS_WIRE_TYPES_NAME_(T) \
  case WireType::T: return #T;
    GS_WIRE_TYPES(GS_WIRE_TYPES_NAME_)
#undef GS_WIRE_TYPES_NAME_
  }
  throw std::invalid_argument("unknown wire type " + std::to_string(static_cast<int>(type)));
}
template <class T> const char* wire_type_name() { return wire_type_name(WireTypeOf<T>::value); }

// Calls f with a null pointer of the wire type `type` names (f(static_cast<T*>(nullptr)))
// and returns what f returns (the same type for every wire type); throws
// std::invalid_argument for a value no type has.
template <class F> decltype(auto) with_wire_type(WireType type, F&& f) {
  switch (type) {
#define GS_WIRE_TYPES_CASE_(T) \
  case WireType::T: return f(static_cast<wire::T*>(nullptr));
    GS_WIRE_TYPES(GS_WIRE_TYPES_CASE_)
#undef GS_WIRE_TYPES_CASE_
  }
  throw std::invalid_argument("unknown wire type " + std::to_string(static_cast<int>(type)));
}

}  // namespace gs::transport
