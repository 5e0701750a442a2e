#include "journal.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "gs/world/world.h"

namespace gs {

namespace {

std::string line_of(const EpisodeRecord& r) {
  char buf[224];
  std::snprintf(buf, sizeof buf,
                "{\"episode\": %u, \"steps\": %d, \"capped\": %s, \"team_return\": %ld, \"missed\": %d, "
                "\"aborted\": %s, \"play\": \"%s\"}",
                r.episode, r.steps, r.capped ? "true" : "false", r.team_return, r.missed, r.aborted ? "true" : "false",
                digest_hex(r.play_digest).c_str());
  return buf;
}

bool parse(const std::string& line, EpisodeRecord& r) {
  char capped[8] = {}, aborted[8] = {};
  unsigned long long play = 0;
  const int n = std::sscanf(line.c_str(),
                            "{\"episode\": %u, \"steps\": %d, \"capped\": %5[a-z], \"team_return\": %ld, "
                            "\"missed\": %d, \"aborted\": %5[a-z], \"play\": \"%16llx\"}",
                            &r.episode, &r.steps, capped, &r.team_return, &r.missed, aborted, &play);
  r.play_digest = play;
  auto boolean = [](const char* text, bool& out) {
    out = std::strcmp(text, "true") == 0;
    return out || std::strcmp(text, "false") == 0;
  };
  return n == 7 && line.back() == '}' && boolean(capped, r.capped) && boolean(aborted, r.aborted);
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
        EpisodeRecord r;
        if (!complete || !parse(line, r)) {
          if (complete) throw std::runtime_error(path + ":" + std::to_string(number) + ": not an episode record");
          break;  // the torn last line of a crash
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
