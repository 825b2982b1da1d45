#include "armtraj/experiment/runs.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/util/parallel.hpp"

namespace armtraj::experiment {

void Options::validate() const {
  if (seeds == 0) throw InputError("seeds: 0, expected at least 1", "seeds");
  if (shard_count == 0 || shard_index == 0 || shard_index > shard_count)
    throw InputError(fmt::format("shard: {}/{}, expected k/n with 1 <= k <= n", shard_index, shard_count), "shard");
  if (jobs == 0) throw InputError("jobs: 0, expected at least 1", "jobs");
}

const std::vector<Config>& configs() {
  static const std::vector<Config> c = {
      {"50x50", 50, 50, {}, false},  {"50x100", 50, 100, {}, false},    {"70x50", 70, 50, {}, false},
      {"it30", 50, 30, {}, false},   {"it60", 50, 60, {}, false},       {"it150", 50, 150, {}, false},
      {"it200", 50, 200, {}, false}, {"budget", 50, 0, kBudget, false}, {"safe30", 50, 30, {}, true},
      {"safe60", 50, 60, {}, true},  {"safe100", 50, 100, {}, true},
  };
  return c;
}

const std::vector<std::pair<std::size_t, std::string>>& sweep() {
  static const std::vector<std::pair<std::size_t, std::string>> s = {{30, "it30"},    {50, "50x50"},  {60, "it60"},
                                                                     {100, "50x100"}, {150, "it150"}, {200, "it200"}};
  return s;
}
const std::vector<std::pair<std::size_t, std::string>>& safe_sweep() {
  static const std::vector<std::pair<std::size_t, std::string>> s = {{30, "safe30"}, {60, "safe60"}, {100, "safe100"}};
  return s;
}

bool key_less(const RunRecord& a, const RunRecord& b) {
  return std::tie(a.mode, a.config, a.algorithm, a.group, a.seed) <
         std::tie(b.mode, b.config, b.algorithm, b.group, b.seed);
}

std::vector<trajectory::JointLimits> limits_for(const plan::Task& t, bool safe) {
  auto L = plan::effective_limits(t);
  if (!safe) return L;
  for (std::size_t j = 0; j < L.size(); ++j) {
    L[j].max_velocity = 0.3 * t.robot.joints[j].max_velocity;
    L[j].max_acceleration = 0.3 * t.robot.joints[j].max_acceleration.value_or(L[j].max_acceleration);
  }
  return L;
}

std::unique_ptr<scheme::Scheme> make_scheme(const plan::Task& t, int group, bool safe) {
  const std::vector<std::size_t> joints =
      group >= 0 ? std::vector<std::size_t>{static_cast<std::size_t>(group)} : std::vector<std::size_t>{};
  return scheme::find_scheme(t.method)->make(plan::scheme_input(t, joints, limits_for(t, safe)));
}

namespace {
struct Work {
  std::string mode, config, algorithm;
  std::size_t seed;
  int group;
};

std::vector<Work> work_list(const plan::Task& t, const Options& o) {
  std::vector<Work> w;
  for (const std::string mode : {"per-joint", "synchronized"})
    for (const auto& c : configs()) {
      if (c.safe && mode != "per-joint") continue;
      for (const auto& a : t.optimizers)
        for (std::size_t s = 1; s <= o.seeds; ++s) {
          if ((s - 1) % o.shard_count != o.shard_index - 1) continue;
          if (mode == "per-joint")
            for (std::size_t j = 0; j < t.joints(); ++j) w.push_back({mode, c.name, a, s, static_cast<int>(j)});
          else
            w.push_back({mode, c.name, a, s, -1});
        }
    }
  return w;
}

const Config& config_named(const std::string& n) {
  for (const auto& c : configs())
    if (c.name == n) return c;
  throw std::runtime_error("unknown experiment config " + n);
}

RunRecord execute(const plan::Task& t, const Work& w) {
  const Config& c = config_named(w.config);
  const auto s = make_scheme(t, w.group, c.safe);
  optim::Settings set;
  set.population = c.population;
  set.iterations = c.iterations;
  set.max_evaluations = c.budget;
  const auto* info = optim::find_optimizer(w.algorithm);
  if (c.budget) {
    // Equal budget: each optimizer's iteration schedule is set to end at the budget (its evaluations per
    // individual and iteration from the registry), and the budget caps the evaluations exactly.
    set.iterations = static_cast<std::size_t>(std::ceil(
        (static_cast<double>(*c.budget) / static_cast<double>(c.population) - 1) / info->evaluations_per_iteration));
  }
  set.seed = w.seed;
  set.init = t.settings.init;
  const auto r = info->make(set)->run(*s->problem());
  RunRecord rec{w.mode,
                w.config,
                w.algorithm,
                w.seed,
                w.group,
                r.best_f,
                r.best_per_iteration.empty() ? r.best_f : r.best_per_iteration.front(),
                r.evaluations,
                r.wall_ms,
                r.best_x,
                {}};
  if (w.config == "50x50") rec.curve = r.best_per_iteration;
  if (w.config == "budget")
    for (std::size_t e = kBudgetStep; e <= kBudget; e += kBudgetStep)
      rec.curve.push_back(r.best_per_evaluation.empty()
                              ? r.best_f
                              : r.best_per_evaluation[std::min(e, r.best_per_evaluation.size()) - 1]);
  return rec;
}

std::string join_doubles(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? ";" : "", v[i]);
  return s;
}
std::vector<double> split_doubles(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ';'))
    if (!item.empty()) {
      std::size_t used = 0;
      const double x = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(x)) throw std::invalid_argument(item);
      v.push_back(x);
    }
  return v;
}

std::size_t whole(const std::string& x) {
  std::size_t used = 0;
  const auto v = std::stoull(x, &used);
  if (used != x.size() || x.empty() || x[0] == '-' || x[0] == '+' || x[0] == ' ') throw std::invalid_argument(x);
  return v;
}
double real(const std::string& x) {
  std::size_t used = 0;
  const double v = std::stod(x, &used);
  if (used != x.size() || !std::isfinite(v)) throw std::invalid_argument(x);
  return v;
}

RunRecord parse_record(const std::vector<std::string>& c) {
  return {c[0],       c[1],        c[2],       whole(c[3]),         std::stoi(c[4]),     real(c[5]),
          real(c[6]), whole(c[7]), real(c[8]), split_doubles(c[9]), split_doubles(c[10])};
}
}  // namespace

std::vector<RunRecord> run(const plan::Task& task, const Options& o, const Progress& progress) {
  o.validate();
  task.validate();
  const auto* s = scheme::find_scheme(task.method);
  if (s->own_solver)
    throw InputError(fmt::format("method: '{}' plans without optimizers; the experiment compares optimizers on a "
                                 "scheme they search (expected one of the others of {})",
                                 task.method, scheme::scheme_list()),
                     "method");
  const auto work = work_list(task, o);
  std::vector<RunRecord> recs(work.size());
  util::parallel_for(
      work.size(), o.jobs, [&](std::size_t i) { recs[i] = execute(task, work[i]); },
      [&](std::size_t d) {
        if (progress && (d % 500 == 0 || d == work.size()))
          progress(fmt::format("{} / {} optimizer runs", d, work.size()));
      });
  std::sort(recs.begin(), recs.end(), key_less);
  return recs;
}

std::string records_csv(const std::vector<RunRecord>& recs) {
  std::ostringstream f;
  f << "mode,config,algorithm,seed,group,final_time,first_iteration,evaluations,runtime_ms,x,curve\n";
  for (const auto& r : recs)
    f << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", r.mode, r.config, r.algorithm, r.seed, r.group, r.final_time,
                     r.first_iteration, r.evaluations, r.runtime_ms, join_doubles(r.x), join_doubles(r.curve));
  return f.str();
}

std::vector<RunRecord> parse_records(const std::string& text, const std::string& name) {
  std::istringstream f(text);
  std::string line;
  std::getline(f, line);
  if (line.rfind("mode,config,algorithm", 0) != 0)
    throw InputError(fmt::format("{}: not an experiment runs file", name));
  std::vector<RunRecord> out;
  std::size_t n = 1;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty())
      throw InputError(fmt::format("{}:{}: empty line, expected a record (truncated or edited file?)", name, n));
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) c.push_back(item);
    if (line.back() == ',') c.push_back("");
    if (c.size() != 11) throw InputError(fmt::format("{}:{}: expected 11 columns, found {}", name, n, c.size()));
    try {
      out.push_back(parse_record(c));
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}:{}: malformed record", name, n));
    }
  }
  return out;
}

}  // namespace armtraj::experiment
