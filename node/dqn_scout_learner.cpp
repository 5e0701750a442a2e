#include "dqn_scout_learner.h"

#include <ATen/Parallel.h>
#include <sys/stat.h>

#include <stdexcept>

#include "gs/learn/dqn.h"
#include "model_folder/model_folder.h"

namespace gs::node {

namespace {

constexpr const char* kFormat = "guidescout-scout-checkpoint-1";

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

class DqnScoutLearner final : public ScoutLearner {
 public:
  DqnScoutLearner(const Config& config, int id, DqnScoutFiles files, uint64_t seed)
      : config_(config), id_(id), files_(std::move(files)), seed_(seed),
        dqn_(config.world.field_count(), kActionCount, config.train.dqn, seed) {}

  Action act(const Fields& observation, double epsilon) override { return dqn_.act(observation, epsilon); }
  void learn(const Fields& observation, Action action, float reward, const Fields& next, bool done) override {
    dqn_.remember(observation, action, reward, next, done);
    dqn_.optimize();
  }
  void checkpoint(long episodes) override {
    TensorFile file;
    dqn_.save(file, "");
    file.metadata["format"] = kFormat;
    file.metadata["seed"] = std::to_string(seed_);
    file.metadata["scout"] = std::to_string(id_);
    file.metadata["episodes"] = std::to_string(episodes);
    write_tensor_file(files_.checkpoint, file);
  }
  long resumed_at() const override { return resumed_at_; }
  void save_model(long episodes) override {
    write_tensor_file(files_.model, model_folder::scout_file(dqn_.network(), config_, id_, episodes));
  }

  void load_checkpoint() {
    const std::string& path = files_.checkpoint;
    const TensorFile file = read_tensor_file(path);
    const auto meta = [&](const char* key) {
      const auto it = file.metadata.find(key);
      if (it == file.metadata.end()) throw std::runtime_error(path + ": not a scout checkpoint (no " + key + ")");
      return it->second;
    };
    if (meta("format") != kFormat) throw std::runtime_error(path + ": not a scout checkpoint (format " + meta("format") + ")");
    if (meta("seed") != std::to_string(seed_))
      throw std::runtime_error(path + ": checkpoint of another run (learner seed " + meta("seed") + ", this run's " +
                               std::to_string(seed_) + ")");
    try {
      dqn_.load(file, "");
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    resumed_at_ = std::stol(meta("episodes"));
  }

 private:
  Config config_;
  int id_;
  DqnScoutFiles files_;
  uint64_t seed_;
  DqnLearner dqn_;
  long resumed_at_ = 0;
};

}  // namespace

LearnerMaker dqn_scout_learner(const Config& config, int id, DqnScoutFiles files) {
  return [config, id, files](uint64_t seed) -> std::unique_ptr<ScoutLearner> {
    at::set_num_threads(1);  // as gs-train's learners: one thread, the same sums
    auto learner = std::make_unique<DqnScoutLearner>(config, id, files, seed);
    if (files.resume && exists(files.checkpoint)) learner->load_checkpoint();
    return learner;
  };
}

}  // namespace gs::node
