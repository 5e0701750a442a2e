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
  if (!(params.lower_at >= 0.0 && params.lower_at < params.threshold))
    throw std::invalid_argument("lower_at must be in [0, threshold)");
  if (params.window < 1) throw std::invalid_argument("window must be at least 1");
  check_copies(params.floor, "floor");
  if (params.floor > params.start) throw std::invalid_argument("floor must not exceed start");
}

int AdaptiveCopies::on_voted(bool check_passed) {
  ++frames_;
  if (!check_passed) ++failures_;
  if (frames_ >= params_.min_frames && failures_ >= params_.threshold * frames_) {
    frames_ = failures_ = 0;
    const int grown = std::min(copies_ + params_.step, params_.cap);
    if (grown == copies_) return 0;
    copies_ = grown;
    return copies_;
  }
  if (params_.lower_at > 0 && frames_ >= params_.window) {
    const bool calm = failures_ <= params_.lower_at * frames_;
    frames_ = failures_ = 0;
    const int shrunk = std::max(copies_ - params_.step, params_.floor);
    if (!calm || shrunk == copies_) return 0;
    copies_ = shrunk;
    return copies_;
  }
  return 0;
}

void AdaptiveCopies::on_adjust(int copies) {
  check_copies(copies, "adjusted copies");
  copies_ = copies;
  frames_ = failures_ = 0;
}

LockedCopies::LockedCopies(int scouts, const AdaptiveCopiesParams& tracking)
    : tracking_(tracking), cap_(tracking.cap), locked_(static_cast<size_t>(scouts), false), unlocked_(scouts) {
  if (scouts < 1) throw std::invalid_argument("LockedCopies: at least one scout");
}

void LockedCopies::begin_episode() {
  std::fill(locked_.begin(), locked_.end(), false);
  unlocked_ = static_cast<int>(locked_.size());
}

void LockedCopies::on_lock(int scout, bool locked) {
  if (scout < 0 || scout >= static_cast<int>(locked_.size()) || locked_[static_cast<size_t>(scout)] == locked) return;
  locked_[static_cast<size_t>(scout)] = locked;
  unlocked_ += locked ? -1 : 1;
}

}  // namespace gs
