#include "learner_plugin.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "cli/main_guard.h"

namespace gs::node {

namespace {

using MakerEntry = void (*)(const Config&, int, const DqnScoutFiles&, LearnerMaker&);

std::string program_folder() {
  const std::string p = cli::program_path();
  return p.substr(0, p.rfind('/'));
}

}  // namespace

LearnerMaker load_dqn_scout_learner(const Config& config, int id, const DqnScoutFiles& files) {
  const std::string here = program_folder();
  std::string tried;
  for (const std::string& path : {here + "/libgs_scout_learner.so",
                                  here + "/" GS_INSTALLED_PLUGIN_DIR "/libgs_scout_learner.so"}) {
    void* plugin = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept loaded for the process's life
    if (!plugin) {
      tried += (tried.empty() ? "" : "; ") + std::string(::dlerror());
      continue;
    }
    auto entry = reinterpret_cast<MakerEntry>(::dlsym(plugin, "gs_scout_learner_maker"));
    if (!entry) throw std::runtime_error(path + ": no gs_scout_learner_maker in it");
    LearnerMaker maker;
    entry(config, id, files, maker);
    return maker;
  }
  throw std::runtime_error("--train: cannot load the learner plugin (" + tried + ")");
}

}  // namespace gs::node
