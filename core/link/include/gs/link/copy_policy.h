#pragma once
// How many copies of each frame the guide sends (V), and when to change it.
// The guide and every scout hold one; a scout that decides to change V broadcasts
// the new value and every other holder adopts it (effective from the next step).
#include <memory>
#include <vector>

namespace gs {

class CopyPolicy {
 public:
  virtual ~CopyPolicy() = default;
  virtual int copies() const = 0;
  // A scout voted a frame. Returns the new V to broadcast, or 0 to keep V.
  virtual int on_voted(bool check_passed) = 0;
  // Another party broadcast a new V.
  virtual void on_adjust(int copies) = 0;
  // Episode start, and each scout's lock after each frame (feedback.h): policies
  // that follow the team's lock (LockedCopies) hear them; the rest ignore them.
  virtual void begin_episode() {}
  virtual void on_lock(int /*scout*/, bool /*locked*/) {}
  // Whether every scout is locked, as this policy has heard (LockedCopies only).
  virtual bool team_locked() const { return false; }
  virtual std::unique_ptr<CopyPolicy> clone() const = 0;
};

// V stays as it is (the paper's Norm and Norm_Noised send one copy).
class FixedCopies final : public CopyPolicy {
 public:
  explicit FixedCopies(int copies);
  int copies() const override { return copies_; }
  int on_voted(bool) override { return 0; }
  void on_adjust(int) override {}
  std::unique_ptr<CopyPolicy> clone() const override { return std::make_unique<FixedCopies>(*this); }

 private:
  int copies_;
};

// The seed's rule: start at 5; after each voted frame count it (and its failure);
// once at least min_frames are counted and failures/frames >= threshold, V grows
// by `step` up to `cap` and the counts restart. With lower_at = 0 (the seed's) V
// never shrinks; with lower_at > 0, a window of `window` frames with
// failures/frames <= lower_at shrinks V by `step` down to `floor`, so a channel
// that clears stops paying for its worst moment.
struct AdaptiveCopiesParams {
  int start = 5;
  int step = 2;
  int cap = 10;
  int min_frames = 3;
  double threshold = 0.3;
  double lower_at = 0;  // 0: never shrink
  int window = 50;      // frames judged together before V may shrink
  int floor = 1;        // V never shrinks below this
};

class AdaptiveCopies final : public CopyPolicy {
 public:
  explicit AdaptiveCopies(const AdaptiveCopiesParams& params);
  int copies() const override { return copies_; }
  int on_voted(bool check_passed) override;
  void on_adjust(int copies) override;
  std::unique_ptr<CopyPolicy> clone() const override { return std::make_unique<AdaptiveCopies>(*this); }

 private:
  AdaptiveCopiesParams params_;
  int copies_;
  int frames_ = 0;
  int failures_ = 0;
};

// The coded link's V (blocks of its frame, feedback.h): the cap while any scout is
// still syncing, so an episode's state crosses in as few frames as the channel
// allows; while the whole team is locked, the V of an AdaptiveCopies of its own,
// judged on tracking frames only, which shrinks after calm frames and grows again
// on frames the scouts cannot explain. Every party holds one and hears the same
// locks, so all agree on V without another message.
class LockedCopies final : public CopyPolicy {
 public:
  LockedCopies(int scouts, const AdaptiveCopiesParams& tracking);
  int copies() const override { return team_locked() ? tracking_.copies() : cap_; }
  int on_voted(bool check_passed) override { return team_locked() ? tracking_.on_voted(check_passed) : 0; }
  void on_adjust(int copies) override { tracking_.on_adjust(copies); }
  void begin_episode() override;
  void on_lock(int scout, bool locked) override;
  bool team_locked() const override { return unlocked_ == 0; }
  std::unique_ptr<CopyPolicy> clone() const override { return std::make_unique<LockedCopies>(*this); }

 private:
  AdaptiveCopies tracking_;
  int cap_;
  std::vector<bool> locked_;
  int unlocked_;
};

}  // namespace gs
