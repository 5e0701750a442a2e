// guidescout._core: the C++ core as Python sees it. A thin shell: configs, the
// vector session (N worlds of one mode stepped in C++ with the GIL released) and
// the shipped model's batch policy; the PettingZoo-shaped API is Python on top.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "batch_policy.h"
#include "gs/config/config.h"
#include "gs/sim/vector_session.h"
#include "gs/world/world.h"

namespace py = pybind11;
using namespace gs;

namespace {

template <class T>
py::array_t<T> copied(const T* data, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}

// An int array of the given shape, each value in [0, limit), as bytes; else ValueError naming `what`.
std::vector<uint8_t> small_ints(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& a,
                                const std::vector<py::ssize_t>& shape, int limit, const std::string& what) {
  bool same = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (size_t d = 0; same && d < shape.size(); ++d) same = a.shape(static_cast<py::ssize_t>(d)) == shape[d];
  if (!same) {
    std::string want, got;
    for (auto s : shape) want += (want.empty() ? "" : ", ") + std::to_string(s);
    for (py::ssize_t d = 0; d < a.ndim(); ++d) got += (got.empty() ? "" : ", ") + std::to_string(a.shape(d));
    throw py::value_error(what + ": shape (" + got + ") where (" + want + ") is needed");
  }
  std::vector<uint8_t> out(static_cast<size_t>(a.size()));
  const int64_t* v = a.data();
  for (size_t k = 0; k < out.size(); ++k) {
    if (v[k] < 0 || v[k] >= limit)
      throw py::value_error(what + ": value " + std::to_string(v[k]) + " at flat index " + std::to_string(k) +
                            " is not in [0, " + std::to_string(limit) + ")");
    out[k] = static_cast<uint8_t>(v[k]);
  }
  return out;
}

EvalMode mode_named(const std::string& name) {
  EvalMode mode{};
  if (!parse_mode(name, mode))
    throw py::value_error("mode: '" + name + "' is not a mode (" + mode_names() + ")");
  return mode;
}

ObservationKind observation_named(const std::string& name) {
  if (name == "decoded") return ObservationKind::Decoded;
  if (name == "bits") return ObservationKind::Bits;
  throw py::value_error("obs: '" + name + "' is not an observation kind (decoded, bits)");
}

std::vector<std::shared_ptr<const QNetwork>> model_from(const std::optional<std::string>& dir, int scouts) {
  if (!dir) return {};
  try {
    return load_model(*dir, scouts);
  } catch (const std::exception& e) {
    throw py::value_error(std::string("model: ") + e.what());
  }
}

std::unique_ptr<VectorSession> make_vector(const Config& config, const std::string& mode, double p, const std::optional<std::string>& channel,
                          int envs, int threads, uint64_t seed, uint64_t noise_seed, bool escape, int max_steps,
                          const std::string& obs, bool autoreset, bool own_messages, const std::optional<std::string>& model,
                          const std::string& seed_stream) {
  VectorSpec spec;
  spec.envs = envs;
  spec.threads = threads;
  spec.mode = mode_named(mode);
  spec.p = p;
  spec.channel = config.channel;
  if (channel) spec.channel.model = *channel;
  spec.channel.p = p;
  try {
    make_channel(spec.channel);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("channel: ") + e.what());
  }
  spec.seed = seed;
  if (seed_stream != "eval" && seed_stream != "train")
    throw py::value_error("seed_stream: '" + seed_stream + "' (eval: gs-eval's worlds; train: gs-train's)");
  spec.stream = seed_stream == "train" ? SeedStream::Train : SeedStream::Eval;
  spec.noise_seed = noise_seed;
  spec.escape_loops = escape;
  spec.max_steps = max_steps;
  spec.observation = observation_named(obs);
  spec.autoreset = autoreset;
  spec.own_messages = own_messages;
  return std::make_unique<VectorSession>(config.world, config.link, model_from(model, config.world.scouts), spec);
}

py::tuple outputs(const VectorSession& s) {
  const py::ssize_t n = s.envs(), m = s.scouts();
  py::dict info;
  info["held"] = copied(s.held(), {n, m});
  info["check_failed"] = copied(s.check_failed(), {n, m});
  info["bits_flipped"] = copied(s.bits_flipped(), {n, m});
  info["copies"] = copied(s.copies(), {n});
  info["channel_bits"] = copied(s.channel_bits(), {n});
  info["episode"] = copied(s.episodes(), {n});
  info["step"] = copied(s.steps(), {n});
  info["final_steps"] = copied(s.final_steps(), {n});
  info["final_return"] = copied(s.final_returns(), {n});
  info["final_digest"] = copied(s.final_digests(), {n});
  return py::make_tuple(copied(s.observations(), {n, m, static_cast<py::ssize_t>(s.observation_size())}),
                        copied(s.rewards(), {n}), copied(s.terminated(), {n}).attr("astype")("bool"),
                        copied(s.truncated(), {n}).attr("astype")("bool"), info);
}

void bind_config(py::module_& m) {
  py::class_<Config>(m, "Config", "A run's configuration, read and checked (gs/config/config.h)")
      .def_readonly("source", &Config::source)
      .def_readonly("model_dir", &Config::model_dir)
      .def_property_readonly("scenario", [](const Config& c) { return scenario_name(c.world.scenario); })
      .def_property_readonly("grid", [](const Config& c) { return c.world.grid; })
      .def_property_readonly("scouts", [](const Config& c) { return c.world.scouts; })
      .def_property_readonly("items", [](const Config& c) { return c.world.items; })
      .def_property_readonly("field_count", [](const Config& c) { return c.world.field_count(); })
      .def_property_readonly("eval_seed", [](const Config& c) { return c.seeds.eval; })
      .def_property_readonly("noise_seed", [](const Config& c) { return c.seeds.noise; })
      .def_property_readonly("channel", [](const Config& c) { return c.channel.model; })
      .def_property_readonly("budget_bits", [](const Config& c) { return paper_budget_bits(c.world); })
      .def("to_yaml", &to_yaml);
  m.def("load_config", &load_config, py::arg("path"), "Reads a config file; ValueError says FILE:LINE:COL: KEY: what");
  m.def("parse_config", &parse_config, py::arg("text"), py::arg("source") = "<string>");
}

void bind_vector(py::module_& m) {
  py::class_<VectorSession>(m, "VectorSession", "N worlds of one mode stepped together (gs/sim/vector_session.h)")
      .def(py::init(&make_vector), py::arg("config"), py::arg("mode"), py::arg("p"), py::arg("channel"),
           py::arg("num_envs"), py::arg("threads"), py::arg("seed"), py::arg("noise_seed"), py::arg("escape_loops"),
           py::arg("max_steps"), py::arg("obs"), py::arg("autoreset"), py::arg("own_messages"), py::arg("model"), py::arg("seed_stream"))
      .def_property_readonly("num_envs", &VectorSession::envs)
      .def_property_readonly("scouts", &VectorSession::scouts)
      .def_property_readonly("fields", &VectorSession::fields)
      .def_property_readonly("observation_size", &VectorSession::observation_size)
      .def_property_readonly("max_copies", &VectorSession::max_copies)
      .def_property_readonly("frame_bits", &VectorSession::frame_bits)
      .def_property_readonly("message_bits", &VectorSession::message_bits)
      .def("reset", [](VectorSession& s, uint64_t seed) { py::gil_scoped_release free; s.reset(seed); }, py::arg("seed"))
      .def("begin", [](VectorSession& s, int env, uint64_t episode) { s.begin(env, episode); }, py::arg("env"),
           py::arg("episode"))
      .def("step", [](VectorSession& s, const py::object& actions) {
             if (actions.is_none()) {
               py::gil_scoped_release free;
               s.step(nullptr);
               return;
             }
             const auto bytes = small_ints(py::cast<py::array_t<int64_t, py::array::c_style | py::array::forcecast>>(actions),
                                           {s.envs(), s.scouts()}, kActionCount, "actions");
             py::gil_scoped_release free;
             s.step(bytes.data());
           }, py::arg("actions"))
      .def("transmit_messages", [](VectorSession& s, const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& bits,
                                   const py::array_t<int32_t, py::array::c_style | py::array::forcecast>& lengths) {
             const auto bytes = small_ints(bits, {s.envs(), s.message_bits()}, 2, "message");
             if (lengths.size() != s.envs()) throw py::value_error("message: one length per env is needed");
             py::gil_scoped_release free;
             s.transmit_messages(bytes.data(), lengths.data());
           }, py::arg("bits"), py::arg("lengths"))
      .def("outputs", &outputs, "(observations, rewards, terminated, truncated, info) of the last call")
      .def("states", [](const VectorSession& s) { return copied(s.states(), {s.envs(), s.fields()}); })
      .def("guide_rewards", [](const VectorSession& s) { return copied(s.guide_rewards(), {s.envs()}); })
      .def("render", [](const VectorSession& s, int env) { return s.world(env).render(); }, py::arg("env"))
      .def("scene", [](const VectorSession& s, int env) {
             const World& w = s.world(env);
             auto cell = [](Cell c) { return py::make_tuple(int(c.row), int(c.col)); };
             py::list scouts, items;
             for (Cell c : w.scouts()) scouts.append(cell(c));
             for (Cell c : w.items()) items.append(cell(c));
             py::dict scene;
             scene["scenario"] = scenario_name(w.spec().scenario);
             scene["grid"] = w.spec().grid;
             scene["guide"] = cell(w.guide());
             scene["scouts"] = scouts;
             scene["items"] = items;
             return scene;
           }, py::arg("env"), "where the guide, the scouts and the items in play are (for drawing)");
}

void bind_policy(py::module_& m) {
  py::class_<gs::binding::BatchPolicy>(m, "BatchPolicy", "The shipped model acting as gs-eval's scouts do")
      .def(py::init([](const std::string& dir, int scouts, int envs, uint64_t seed, bool escape) {
             // seed: the run's evaluation seed; the escape draws from policy_seed(seed), as gs-eval's scouts do.
             return std::make_unique<gs::binding::BatchPolicy>(model_from(dir, scouts),
                                                               EscapeRule{escape, policy_seed(seed)}, envs);
           }), py::arg("model_dir"), py::arg("scouts"), py::arg("num_envs"), py::arg("seed"), py::arg("escape_loops"))
      .def_property_readonly("num_envs", &gs::binding::BatchPolicy::envs)
      .def_property_readonly("scouts", &gs::binding::BatchPolicy::scouts)
      .def("act", [](gs::binding::BatchPolicy& p, const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& obs,
                     const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& episodes,
                     const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& held) {
             const py::ssize_t n = p.envs(), count = p.scouts(), f = p.fields();
             if (obs.size() != n * count * f) throw py::value_error("observations: " + std::to_string(obs.size()) +
                                                                " values where num_envs x scouts x fields = " +
                                                                std::to_string(n * count * f) + " are needed (obs='decoded')");
             if (episodes.size() != n) throw py::value_error("episodes: one per env is needed");
             if (held.size() != n * count) throw py::value_error("held: one per env and scout is needed");
             py::array_t<uint8_t> actions({n, count});
             {
               py::gil_scoped_release free;
               p.act(obs.data(), episodes.data(), held.data(), actions.mutable_data());
             }
             return actions;
           }, py::arg("observations"), py::arg("episodes"), py::arg("held"));
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "guidescout's C++ core (the worlds, the noisy link, the receivers and the shipped models)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::list modes;
  for (EvalMode mode : all_modes()) modes.append(mode_name(mode));
  m.attr("MODES") = modes;
  m.attr("ACTIONS") = py::make_tuple("up", "left", "right", "down", "stay");
  m.attr("SOURCE_DIR") = GS_SOURCE_DIR;
  bind_config(m);
  bind_vector(m);
  bind_policy(m);
}
