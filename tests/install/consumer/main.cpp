// Evaluates a model folder in crc mode at p = 0.1 through the installed library and
// prints the mean steps per episode: what a C++ user of guidescout writes first.
#include <cstdio>
#include <string>

#include "gs/config/config.h"
#include "gs/sim/evaluation.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MODEL_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const gs::Config config = gs::load_config(dir + "/config.yaml");
  gs::EvalSpec spec;
  spec.modes = {gs::EvalMode::Crc};
  spec.ps = {0.1};
  spec.episodes = 50;
  spec.threads = 1;
  const auto nets = gs::load_model(config.model_dir, config.world.scouts);
  const auto rows = gs::evaluate(config.world, config.link, nets, spec, [](const gs::EvalProgress&) {});
  std::printf("crc p=0.1 mean steps %.4f over %d episodes\n", rows.at(0).mean_steps, rows.at(0).episodes);
  return 0;
}
