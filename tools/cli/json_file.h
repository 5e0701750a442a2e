#pragma once
// The JSON files the programs write and read, through nlohmann::json: one layout
// for every file (a key per line at the top, each record of a list of records on a
// line of its own, anything else on one line, ", " and ": " between), written
// atomically; and reading that names the file, and the key, when a file is not
// what it should be. It brings nlohmann/json.hpp: include it only in the .cpp files
// that write or read JSON.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace gs::json {

using Json = nlohmann::ordered_json;  // keys stay in the order they were set

// The file layout, ending in a newline:
//   {
//     "config": "a.yaml",
//     "channel": {"model": "bsc", "burst": 32.0},
//     "rows": [
//       {"mode": "crc", "p": 0.1, "episode_steps": [3,4,2]},
//       {"mode": "norm", "p": 0.0, "episode_steps": [2,2,3]}
//     ]
//   }
// Doubles keep every digit they have (an integral one reads 32.0); NaN and infinity
// are written as null. A string that is not UTF-8 has its bad bytes replaced.
std::string layout(const Json& j);
// j on one line, no newline: {"episode": 0, "steps": 3, "episode_steps": [3,4]}.
std::string line(const Json& j);

// layout(j) into path, whole or not at all (gs::write_file_atomic).
void write_atomic(const std::string& path, const Json& j);

// The file's JSON. Throws std::runtime_error "PATH: cannot open (why)" or
// "PATH: not JSON (parse error at byte N: ...)".
Json read(const std::string& path);
// text's JSON; where names it in the error ("PATH:3" for a line of a file).
Json parse(const std::string& text, const std::string& where);

// Members of an object, checked: each throws std::runtime_error
// `WHERE: "key" is missing` or `WHERE: "key" is a string, not a number` (or out of range).
double number(const Json& object, const char* key, const std::string& where);
int64_t integer(const Json& object, const char* key, const std::string& where, int64_t min, int64_t max);
bool boolean(const Json& object, const char* key, const std::string& where);
std::string string(const Json& object, const char* key, const std::string& where);

}  // namespace gs::json
