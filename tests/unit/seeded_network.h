#pragma once
// Untrained Q-networks of a world's shape, seeded: the peers' models in tests of
// worlds that have no shipped model (their play is poor: collisions, loops,
// scouts that never finish, which the link and the receivers must survive).
#include <memory>
#include <vector>

#include "gs/agent/q_network.h"
#include "gs/base/rng.h"

namespace gs {

inline std::shared_ptr<const QNetwork> seeded_network(const WorldSpec& spec, uint64_t seed) {
  Rng rng(seed);
  std::vector<DenseLayer> layers;
  int inputs = spec.field_count();
  for (int outputs : {32, kActionCount}) {
    DenseLayer l{inputs, outputs, {}, {}};
    for (int i = 0; i < inputs * outputs; ++i) l.weight.push_back(static_cast<float>(rng.uniform01() - 0.5));
    for (int i = 0; i < outputs; ++i) l.bias.push_back(static_cast<float>(rng.uniform01() - 0.5));
    layers.push_back(std::move(l));
    inputs = outputs;
  }
  return std::make_shared<const QNetwork>(std::move(layers));
}

inline std::vector<std::shared_ptr<const QNetwork>> seeded_team(const WorldSpec& spec) {
  std::vector<std::shared_ptr<const QNetwork>> nets;
  for (int i = 0; i < spec.scouts; ++i) nets.push_back(seeded_network(spec, 100 + static_cast<uint64_t>(i)));
  return nets;
}

}  // namespace gs
