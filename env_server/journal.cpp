#include "journal.h"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "cli/json_file.h"
#include "gs/world/world.h"

namespace gs {

namespace {

std::string line_of(const EpisodeRecord& r) {
  return json::line({{"episode", r.episode},
                     {"steps", r.steps},
                     {"capped", r.capped},
                     {"team_return", r.team_return},
                     {"missed", r.missed},
                     {"aborted", r.aborted},
                     {"play", digest_hex(r.play_digest)}});
}

// 16 hex digits, as digest_hex writes them.
uint64_t digest_of(const std::string& hex, const std::string& where) {
  const bool ok = hex.size() == 16 && hex.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
  if (!ok) throw std::runtime_error(where + ": \"play\" is \"" + hex + "\", not 16 hex digits");
  return std::strtoull(hex.c_str(), nullptr, 16);
}

// Throws std::runtime_error naming where and the key that is wrong.
EpisodeRecord parse(const std::string& line, const std::string& where) {
  const json::Json j = json::parse(line, where);
  EpisodeRecord r;
  r.episode = static_cast<uint32_t>(json::integer(j, "episode", where, 0, UINT32_MAX));
  r.steps = static_cast<int>(json::integer(j, "steps", where, 0, INT32_MAX));
  r.capped = json::boolean(j, "capped", where);
  r.team_return = static_cast<long>(json::integer(j, "team_return", where, LONG_MIN, LONG_MAX));
  r.missed = static_cast<int>(json::integer(j, "missed", where, 0, INT32_MAX));
  r.aborted = json::boolean(j, "aborted", where);
  r.play_digest = digest_of(json::string(j, "play", where), where);
  return r;
}

}  // namespace

std::vector<EpisodeRecord> Journal::open(const std::string& path, const std::string& run) {
  path_ = path;
  std::vector<EpisodeRecord> done;
  long keep = 0;  // bytes of complete, valid lines
  {
    std::ifstream in(path);
    std::string line;
    int number = 0;
    while (in && std::getline(in, line)) {
      ++number;
      const bool complete = !in.eof();  // getline stopped at a newline
      if (number == 1) {
        if (!complete) break;  // a torn header: start afresh
        if (line != run)
          throw std::runtime_error(path + ":1: the journal of another run:\n  " + line + "\nthis run is\n  " + run);
      } else {
        if (!complete) break;  // the torn last line of a crash
        const std::string where = path + ":" + std::to_string(number);
        EpisodeRecord r;
        try {
          r = parse(line, where);
        } catch (const std::runtime_error& e) {
          std::string why = e.what();  // "PATH:N: what is wrong"
          if (why.rfind(where + ": ", 0) == 0) why.erase(0, where.size() + 2);
          throw std::runtime_error(where + ": not an episode record (" + why + ")");
        }
        if (r.episode != done.size())
          throw std::runtime_error(path + ":" + std::to_string(number) + ": episode " + std::to_string(r.episode) +
                                   " where " + std::to_string(done.size()) + " was due");
        done.push_back(r);
      }
      keep += static_cast<long>(line.size()) + 1;
    }
  }
  if (keep > 0 && ::truncate(path.c_str(), keep) != 0)
    throw std::runtime_error(path + ": cannot truncate its torn last line (" + std::strerror(errno) + ")");
  file_ = std::fopen(path.c_str(), keep > 0 ? "a" : "w");
  if (!file_) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  if (keep == 0) std::fprintf(file_, "%s\n", run.c_str());
  std::fflush(file_);
  return done;
}

void Journal::append(const EpisodeRecord& r) {
  if (!file_) return;
  if (std::fprintf(file_, "%s\n", line_of(r).c_str()) < 0 || std::fflush(file_) != 0)
    throw std::runtime_error(path_ + ": cannot append (" + std::strerror(errno) + ")");
}

Journal::~Journal() {
  if (file_) std::fclose(file_);
}

}  // namespace gs
