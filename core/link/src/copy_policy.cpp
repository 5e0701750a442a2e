#include "gs/link/copy_policy.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gs/link/vote.h"

namespace gs {

namespace {

void check_copies(int copies, const char* what) {
  if (copies < 1 || copies > kMaxCopies)
    throw std::invalid_argument(std::string(what) + " must be in [1, " + std::to_string(kMaxCopies) + "], got " +
                                std::to_string(copies));
}

}  // namespace

FixedCopies::FixedCopies(int copies) : copies_(copies) { check_copies(copies, "copies"); }

AdaptiveCopies::AdaptiveCopies(const AdaptiveCopiesParams& params) : params_(params), copies_(params.start) {
  check_copies(params.start, "start");
  check_copies(params.cap, "cap");
  if (params.start > params.cap) throw std::invalid_argument("start must not exceed cap");
  if (params.step < 1) throw std::invalid_argument("step must be at least 1");
  if (params.min_frames < 1) throw std::invalid_argument("min_frames must be at least 1");
  if (!(params.threshold > 0.0 && params.threshold <= 1.0)) throw std::invalid_argument("threshold must be in (0, 1]");
}

int AdaptiveCopies::on_voted(bool check_passed) {
  ++frames_;
  if (!check_passed) ++failures_;
  if (frames_ < params_.min_frames || failures_ < params_.threshold * frames_) return 0;
  frames_ = failures_ = 0;
  const int grown = std::min(copies_ + params_.step, params_.cap);
  if (grown == copies_) return 0;
  copies_ = grown;
  return copies_;
}

void AdaptiveCopies::on_adjust(int copies) {
  check_copies(copies, "adjusted copies");
  copies_ = copies;
  frames_ = failures_ = 0;
}

}  // namespace gs
