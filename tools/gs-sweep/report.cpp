// What the sweep writes: sweep.csv (after every run), sweep.json, top3.svg, and the
// table of the top 3 on stdout.
#include <cstdio>

#include "cli/json_file.h"
#include "gs/base/atomic_file.h"
#include "plot/svg_plot.h"
#include "sweep.h"

namespace gs::sweep {

namespace {

json::Json run_json(const Run& r) {
  const TrainSpec& t = r.config.train;
  json::Json j;
  j["name"] = r.name;
  j["lr"] = t.dqn.lr;
  j["batch"] = t.dqn.batch;
  j["decay"] = t.epsilon_decay;
  j["tau"] = t.dqn.tau;
  j["episodes"] = t.episodes;
  j["train_seconds"] = r.train_seconds;
  j["status"] = r.failed ? "failed" : "ok";
  if (!r.failed) {
    j["norm_mean_steps"] = r.norm.mean_steps;
    j["norm_ci95"] = r.norm.ci95;
    j["norm_capped"] = r.norm.capped;
  }
  if (!r.crc.empty()) {
    json::Json crc = json::Json::array();
    for (const EvalRow& row : r.crc)
      crc.push_back({{"p", row.p}, {"mean_steps", row.mean_steps}, {"ci95", row.ci95}, {"capped", row.capped}});
    j["crc"] = std::move(crc);
  }
  return j;
}

}  // namespace

void write_csv(const std::string& path, const std::vector<Run>& runs) {
  std::string csv = "name,lr,batch,decay,tau,episodes,norm_mean_steps,norm_ci95,norm_capped,train_seconds,status\n";
  for (const Run& r : runs) {
    if (!r.done) continue;
    const TrainSpec& t = r.config.train;
    csv += r.name + "," + num(t.dqn.lr) + "," + std::to_string(t.dqn.batch) + "," + num(t.epsilon_decay) + "," +
           num(t.dqn.tau) + "," + std::to_string(t.episodes) + "," +
           (r.failed ? ",,," : num(r.norm.mean_steps) + "," + num(r.norm.ci95) + "," + std::to_string(r.norm.capped) + ",") +
           num(r.train_seconds) + "," + (r.failed ? "failed" : "ok") + "\n";
  }
  write_file_atomic(path, csv);
}

void write_json(const std::string& path, const Config& base, int eval_episodes, const std::vector<Run>& runs,
                const std::vector<Run*>& top) {
  json::Json j;
  j["base"] = base.source;
  j["scenario"] = scenario_name(base.world.scenario);
  j["norm_eval_episodes"] = eval_episodes;
  j["crc_eval_episodes"] = kTopEpisodes;
  j["configs"] = json::Json::array();
  for (const Run& r : runs)
    if (r.done) j["configs"].push_back(run_json(r));
  j["top3"] = json::Json::array();
  for (const Run* r : top) j["top3"].push_back(run_json(*r));
  json::write_atomic(path, j);
}

void write_top_plot(const std::string& path, const std::vector<Run*>& top) {
  plot::Figure fig;
  fig.title = "The sweep's top 3, CRC handling: mean steps per episode against p";
  fig.x_label = "bit-flip probability p";
  fig.y_label = "mean steps per episode (log)";
  fig.log_y = true;
  for (double p : kPs) fig.x_categories.push_back(num(p));
  for (const Run* r : top) {
    plot::Series s{r->name, {}, {}, {}};
    for (size_t i = 0; i < r->crc.size(); ++i) {
      s.x.push_back(static_cast<double>(i));
      s.y.push_back(r->crc[i].mean_steps);
      s.error.push_back(r->crc[i].ci95);
    }
    fig.series.push_back(s);
  }
  plot::write_svg(path, fig);
}

void print_top(const std::vector<Run*>& top) {
  std::printf("\ntop %zu by norm mean steps; CRC handling, mean steps (95%% CI) over %d episodes at each p:\n",
              top.size(), kTopEpisodes);
  std::printf("%-4s %-38s %14s", "rank", "config", "norm");
  for (double p : kPs) std::printf(" %14s", ("p=" + num(p)).c_str());
  std::printf("\n");
  auto cell = [](const EvalRow& r) {
    char text[48];
    std::snprintf(text, sizeof text, "%.2f±%.2f%s", r.mean_steps, r.ci95, r.capped ? "*" : "");
    return std::string(text);
  };
  for (size_t i = 0; i < top.size(); ++i) {
    // %15s: "±" is two bytes, one column
    std::printf("%-4zu %-38s %15s", i + 1, top[i]->name.c_str(), cell(top[i]->norm).c_str());
    for (const EvalRow& r : top[i]->crc) std::printf(" %15s", cell(r).c_str());
    std::printf("\n");
  }
  bool any_capped = false;
  for (const Run* r : top)
    for (const EvalRow& row : r->crc) any_capped = any_capped || row.capped;
  if (any_capped) std::printf("* some episodes hit the 5000-step cap\n");
}

}  // namespace gs::sweep
