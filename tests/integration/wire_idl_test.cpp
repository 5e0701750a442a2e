// idl/guidescout.idl against the field tables of gs/transport/wire.h: the same
// structs (GS_WIRE_TYPES), each with the same fields in the same order, of matching
// types and bounds, every one @final in module gs::idl. The vendors' code is
// generated from the IDL and the backends convert by the tables, so a mismatch here
// is a sample that the two sides of the seam would read differently.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "gs/transport/wire_types.h"

namespace {

using namespace gs;

struct IdlField {
  std::string type;  // normalised: "uint32", "sequence<uint8,8192>", "string<16>"
  std::string name;  // without IDL's escaping underscore
};
struct IdlStruct {
  std::string scope;  // "gs::idl"
  std::string name;
  bool final = false;
  std::vector<IdlField> fields;
};

// Identifiers, numbers and single punctuation characters, comments dropped.
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) i = text.size();
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      if (end == std::string::npos) throw std::runtime_error("an unterminated comment");
      i = end + 2;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else if (text.compare(i, 2, "::") == 0) {
      out.push_back("::");
      i += 2;
    } else {
      out.push_back(std::string(1, c));
      ++i;
    }
  }
  return out;
}

// IDL's spellings of one type, as the tables' are written (uint8 for octet, ...).
std::string normalise(const std::string& type) {
  static const std::map<std::string, std::string> synonyms = {
      {"octet", "uint8"},          {"unsignedshort", "uint16"}, {"unsignedlong", "uint32"},
      {"unsignedlonglong", "uint64"}, {"short", "int16"},       {"long", "int32"},
      {"longlong", "int64"},       {"char", "int8"}};
  const auto it = synonyms.find(type);
  return it == synonyms.end() ? type : it->second;
}

// The structs of an IDL text (modules, @annotations, structs, members; nothing else
// guidescout uses). Throws std::runtime_error on what it does not understand.
std::vector<IdlStruct> parse_idl(const std::string& text) {
  const std::vector<std::string> t = tokens(text);
  std::vector<IdlStruct> out;
  std::vector<std::string> scope;
  bool final = false;
  size_t i = 0;
  auto expect = [&](const std::string& what) {
    if (i >= t.size() || t[i] != what)
      throw std::runtime_error("expected '" + what + "' at token " + std::to_string(i) + (i < t.size() ? " ('" + t[i] + "')" : ""));
    ++i;
  };
  auto joined_scope = [&] {
    std::string s;
    for (const auto& m : scope) s += (s.empty() ? "" : "::") + m;
    return s;
  };
  while (i < t.size()) {
    if (t[i] == "@") {  // @final, @annotation(args)
      ++i;
      if (i < t.size() && t[i] == "final") final = true;
      ++i;
      if (i < t.size() && t[i] == "(") {
        while (i < t.size() && t[i] != ")") ++i;
        expect(")");
      }
    } else if (t[i] == "module") {
      scope.push_back(t.at(i + 1));
      i += 2;
      expect("{");
    } else if (t[i] == "}") {  // a module's end
      if (scope.empty()) throw std::runtime_error("an unmatched '}'");
      scope.pop_back();
      ++i;
      expect(";");
    } else if (t[i] == "struct") {
      IdlStruct s{joined_scope(), t.at(i + 1), final, {}};
      final = false;
      i += 2;
      expect("{");
      while (i < t.size() && t[i] != "}") {
        // TYPE declarator [, declarator]* ;   the type is every token before the last
        // identifier of the first declarator.
        std::vector<std::string> decl;
        while (i < t.size() && t[i] != ";") decl.push_back(t[i++]);
        expect(";");
        int depth = 0;
        size_t split = decl.size();
        for (size_t k = 0; k < decl.size(); ++k) {
          if (decl[k] == "<") ++depth;
          if (decl[k] == ">") --depth;
          if (depth == 0 && decl[k] == ",") {
            split = k;
            break;
          }
          if (decl[k] == "[") throw std::runtime_error(s.name + ": arrays are not supported");
        }
        if (split < 2) throw std::runtime_error(s.name + ": a member without a type");
        std::string type;
        for (size_t k = 0; k + 1 < split; ++k) type += decl[k];
        type = normalise(type);
        std::vector<std::string> names = {decl[split - 1]};
        for (size_t k = split; k < decl.size(); k += 2) {
          if (decl[k] != "," || k + 1 >= decl.size()) throw std::runtime_error(s.name + ": a bad declarator list");
          names.push_back(decl[k + 1]);
        }
        for (auto name : names) {
          if (!name.empty() && name[0] == '_') name.erase(0, 1);  // IDL's escaped identifier
          s.fields.push_back({type, name});
        }
      }
      expect("}");
      expect(";");
      out.push_back(s);
    } else {
      throw std::runtime_error("unexpected '" + t[i] + "' at token " + std::to_string(i));
    }
  }
  if (!scope.empty()) throw std::runtime_error("an unclosed module");
  return out;
}

// The IDL type a table's field must have.
template <class M> std::string idl_type(size_t bound) {
  if constexpr (std::is_same_v<M, bool>) return "boolean";
  else if constexpr (std::is_same_v<M, double>) return "double";
  else if constexpr (std::is_same_v<M, float>) return "float";
  else if constexpr (std::is_same_v<M, std::string>) return "string<" + std::to_string(bound) + ">";
  else if constexpr (std::is_same_v<M, std::vector<uint8_t>>) return "sequence<uint8," + std::to_string(bound) + ">";
  else {
    static_assert(std::is_integral_v<M>, "a wire field of a type this test does not know");
    return std::string(std::is_signed_v<M> ? "int" : "uint") + std::to_string(8 * sizeof(M));
  }
}

// Every way the IDL and the tables disagree, one line each; empty when they agree.
std::vector<std::string> mismatches(const std::vector<IdlStruct>& idl) {
  std::vector<std::string> out;
  std::map<std::string, const IdlStruct*> by_name;
  for (const auto& s : idl) {
    if (!by_name.emplace(s.name, &s).second) out.push_back("the IDL has two structs " + s.name);
  }
  for (size_t k = 0; k < transport::kWireTypeCount; ++k) {
    const auto type = static_cast<transport::WireType>(k);
    const std::string name = transport::wire_type_name(type);
    const auto it = by_name.find(name);
    if (it == by_name.end()) {
      out.push_back("the IDL has no struct " + name);
      continue;
    }
    const IdlStruct& s = *it->second;
    by_name.erase(it);
    if (s.scope != "gs::idl") out.push_back(name + ": in module " + s.scope + ", not gs::idl");
    if (!s.final) out.push_back(name + ": not @final");
    std::vector<IdlField> table;
    transport::with_wire_type(type, [&](auto* p) {
      using S = std::remove_pointer_t<decltype(p)>;
      wire::for_each_field<S>([&](const auto& f) {
        table.push_back({idl_type<typename std::decay_t<decltype(f)>::type>(f.bound), f.name});
      });
    });
    for (size_t i = 0; i < std::max(table.size(), s.fields.size()); ++i) {
      if (i >= s.fields.size()) {
        out.push_back(name + "." + table[i].name + ": in wire.h, not in the IDL");
      } else if (i >= table.size()) {
        out.push_back(name + "." + s.fields[i].name + ": in the IDL, not in wire.h");
      } else if (table[i].name != s.fields[i].name) {
        out.push_back(name + ": field " + std::to_string(i) + " is " + s.fields[i].name + " in the IDL, " +
                      table[i].name + " in wire.h");
      } else if (table[i].type != s.fields[i].type) {
        out.push_back(name + "." + table[i].name + ": " + s.fields[i].type + " in the IDL, " + table[i].type +
                      " in wire.h");
      }
    }
  }
  for (const auto& [name, s] : by_name) out.push_back("the IDL's struct " + name + " is not in GS_WIRE_TYPES");
  return out;
}

std::string idl_text() {
  std::ifstream in(GS_IDL_FILE);
  if (!in) throw std::runtime_error(std::string("cannot read ") + GS_IDL_FILE);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// `text` with its one occurrence of `from` replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
    throw std::runtime_error("'" + from + "' is not in the IDL exactly once");
  return text.replace(at, from.size(), to);
}

TEST(WireIdl, TheIdlMatchesTheFieldTables) {
  const auto idl = parse_idl(idl_text());
  EXPECT_EQ(idl.size(), transport::kWireTypeCount);
  const auto problems = mismatches(idl);
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

TEST(WireIdl, AMismatchIsFound) {
  const std::string text = idl_text();
  auto problems = [&](const std::string& from, const std::string& to) {
    return joined(mismatches(parse_idl(edited(text, from, to))));
  };
  EXPECT_EQ(problems("uint8 action;   // 0 up", "uint16 action;   // 0 up"), "ScoutAction.action: uint16 in the IDL, uint8 in wire.h\n");
  EXPECT_EQ(problems("sequence<uint8, 64> fields;     // o_t", "sequence<uint8, 65> fields;     // o_t"),
            "WorldState.fields: sequence<uint8,65> in the IDL, sequence<uint8,64> in wire.h\n");
  EXPECT_EQ(problems("string<16> model;", "string model;"), "ChannelControl.model: string in the IDL, string<16> in wire.h\n");
  EXPECT_EQ(problems("boolean locked; // the scout", "boolean locked; uint8 extra; // the scout"), "CopyAdjust.extra: in the IDL, not in wire.h\n");
  EXPECT_EQ(problems("uint64 check_failures;", ""), "ScoutStats: field 2 is copies in the IDL, check_failures in wire.h\n"
                                                     "ScoutStats.copies: in wire.h, not in the IDL\n");
  EXPECT_EQ(problems("struct ScoutStats", "struct ScoutStatistics"),
            "the IDL has no struct ScoutStats\nthe IDL's struct ScoutStatistics is not in GS_WIRE_TYPES\n");
  EXPECT_EQ(problems("@final struct ScoutAction", "struct ScoutAction"), "ScoutAction: not @final\n");
  // IDL's other spellings of the same types, and several declarators, are the same.
  EXPECT_EQ(problems("uint32 episode;\n      uint32 step;\n      uint16 scout;   // 1..M\n      uint8 action;",
                     "unsigned long episode, step; unsigned short scout; octet action;"),
            "");
}

}  // namespace
