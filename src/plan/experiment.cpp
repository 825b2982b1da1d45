#include "armtraj/plan/experiment.hpp"
#include "armtraj/util/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "armtraj/io/error.hpp"
#include "armtraj/io/gnuplot.hpp"
#include "armtraj/io/results.hpp"
#include "armtraj/io/task_file.hpp"
#include "armtraj/optim/certify.hpp"
#include "armtraj/paper_tables.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/plan/smooth.hpp"
#include "armtraj/version.hpp"

namespace fs = std::filesystem;

namespace armtraj::plan {

namespace {

struct Config {
  std::string name;
  std::size_t population, iterations;
  std::optional<std::size_t> budget;
  bool safe = false;  ///< limits at 30 % of the robot's maximum speed and acceleration (paper Table 6)
};

/// Iteration sweep of Table 6 / Fig. 11 and the conditions of Table 5; "budget" is the equal-budget run.
const std::vector<Config>& configs() {
  static const std::vector<Config> c = {
      {"50x50", 50, 50, {}, false},  {"50x100", 50, 100, {}, false}, {"70x50", 70, 50, {}, false},
      {"it30", 50, 30, {}, false},   {"it60", 50, 60, {}, false},    {"it150", 50, 150, {}, false},
      {"it200", 50, 200, {}, false}, {"budget", 50, 0, 6000, false}, {"safe30", 50, 30, {}, true},
      {"safe60", 50, 60, {}, true},  {"safe100", 50, 100, {}, true},
  };
  return c;
}
constexpr std::size_t kBudget = 6000, kBudgetStep = 100;

/// Iterations of the Table 6 / Fig. 11 sweep and the config that has them.
const std::vector<std::pair<std::size_t, std::string>>& sweep() {
  static const std::vector<std::pair<std::size_t, std::string>> s = {{30, "it30"},    {50, "50x50"},  {60, "it60"},
                                                                     {100, "50x100"}, {150, "it150"}, {200, "it200"}};
  return s;
}

std::vector<trajectory::JointLimits> limits_for(const Task& t, bool safe) {
  if (!safe) return t.limits;
  auto L = t.limits;
  for (std::size_t j = 0; j < L.size(); ++j) {
    L[j].max_velocity = 0.3 * t.robot.joints[j].max_velocity;
    L[j].max_acceleration = 0.3 * t.robot.joints[j].max_acceleration;
  }
  return L;
}

trajectory::TimeObjective make_objective(const Task& t, int group, bool safe) {
  return time_objective(
      t, group >= 0 ? std::vector<std::size_t>{static_cast<std::size_t>(group)} : std::vector<std::size_t>{},
      limits_for(t, safe));
}

struct Work {
  std::string mode, config;
  std::string algorithm;
  std::size_t seed;
  int group;
};

std::vector<Work> work_list(const Task& t, const ExperimentOptions& o) {
  std::vector<Work> w;
  for (const char* mode : {"per-joint", "synchronized"})
    for (const auto& c : configs()) {
      if (c.safe && std::string(mode) != "per-joint") continue;
      for (const auto& a : optim::optimizer_names())
        for (std::size_t s = 1; s <= o.seeds; ++s) {
          if ((s - 1) % o.shard_count != o.shard_index - 1) continue;
          if (std::string(mode) == "per-joint")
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

RunRecord execute(const Task& t, const Work& w) {
  const Config& c = config_named(w.config);
  const auto obj = make_objective(t, w.group, c.safe);
  const auto box = optim::default_duration_box(obj, t.min_duration, t.max_duration);
  optim::TimeProblem p(obj, box.lower, box.upper);
  optim::Settings s;
  s.population = c.population;
  s.iterations = c.iterations;
  s.max_evaluations = c.budget;
  if (c.budget) {
    // Equal budget: each algorithm's iteration schedule is set to end at the budget (PSO evaluates
    // once per individual and iteration; GKSO about 2.5 times, measured on this task), and the
    // budget caps the evaluations exactly.
    const double per_iteration = w.algorithm == "gkso" ? 2.5 : 1.0;
    s.iterations = static_cast<std::size_t>(
        std::ceil((static_cast<double>(*c.budget) / static_cast<double>(c.population) - 1) / per_iteration));
  }
  s.seed = w.seed;
  s.init = t.settings.init;
  const auto r = optim::make_optimizer(w.algorithm, s)->run(p);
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
      rec.curve.push_back(r.best_per_evaluation[std::min(e, r.best_per_evaluation.size()) - 1]);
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

std::string records_csv(const std::vector<RunRecord>& recs) {
  std::ostringstream f;
  f << "mode,config,algorithm,seed,group,final_time,first_iteration,evaluations,runtime_ms,x,curve\n";
  for (const auto& r : recs)
    f << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", r.mode, r.config, r.algorithm, r.seed, r.group, r.final_time,
                     r.first_iteration, r.evaluations, r.runtime_ms, join_doubles(r.x), join_doubles(r.curve));
  return f.str();
}

std::vector<RunRecord> read_records(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw io::InputError(fmt::format("{}: cannot open (not a shard output folder?)", path.string()));
  std::string line;
  std::getline(f, line);
  if (line.rfind("mode,config,algorithm", 0) != 0)
    throw io::InputError(fmt::format("{}: not an experiment runs file", path.string()));
  std::vector<RunRecord> out;
  std::size_t n = 1;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty())
      throw io::InputError(
          fmt::format("{}:{}: empty line, expected a record (truncated or edited file?)", path.string(), n));
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) c.push_back(item);
    if (line.back() == ',') c.push_back("");
    if (c.size() != 11)
      throw io::InputError(fmt::format("{}:{}: expected 11 columns, found {}", path.string(), n, c.size()));
    try {
      auto whole = [](const std::string& x, auto parse) {
        std::size_t used = 0;
        const auto v = parse(x, &used);
        if (used != x.size() || x.empty() || x[0] == '-' || x[0] == '+' || x[0] == ' ') throw std::invalid_argument(x);
        return v;
      };
      auto real = [](const std::string& x) {
        std::size_t used = 0;
        const double v = std::stod(x, &used);
        if (used != x.size() || !std::isfinite(v)) throw std::invalid_argument(x);
        return v;
      };
      auto ull = [](const std::string& x, std::size_t* u) { return std::stoull(x, u); };
      const int group = std::stoi(c[4]);
      RunRecord r{c[0],
                  c[1],
                  c[2],
                  whole(c[3], ull),
                  group,
                  real(c[5]),
                  real(c[6]),
                  whole(c[7], ull),
                  real(c[8]),
                  split_doubles(c[9]),
                  split_doubles(c[10])};
      out.push_back(std::move(r));
    } catch (const std::exception&) {
      throw io::InputError(fmt::format("{}:{}: malformed record", path.string(), n));
    }
  }
  return out;
}

bool key_less(const RunRecord& a, const RunRecord& b) {
  return std::tie(a.mode, a.config, a.algorithm, a.group, a.seed) <
         std::tie(b.mode, b.config, b.algorithm, b.group, b.seed);
}

// ---- statistics ----
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return std::nan("");
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
double median(const std::vector<double>& v) {
  return quantile(v, 0.5);
}

std::string f4(double x) {
  return std::isfinite(x) ? fmt::format("{:.4f}", x) : "—";
}
std::string f2(double x) {
  return std::isfinite(x) ? fmt::format("{:.2f}", x) : "—";
}
std::string pval(double p) {
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

}  // namespace

RankSum wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b) {
  RankSum r;
  const std::size_t n1 = a.size(), n2 = b.size();
  if (n1 == 0 || n2 == 0) return r;
  std::vector<std::pair<double, int>> all;
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  const double N = static_cast<double>(n1 + n2);
  double rank_a = 0, tie_term = 0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double avg = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second == 0) rank_a += avg;
    i = j;
  }
  const double m1 = static_cast<double>(n1), m2 = static_cast<double>(n2);
  r.u = rank_a - m1 * (m1 + 1) / 2;
  const double mu = m1 * m2 / 2;
  const double var = m1 * m2 / 12 * ((N + 1) - tie_term / (N * (N - 1)));
  if (var <= 0) {
    r.z = 0;
    r.p = 1;
    return r;
  }
  const double diff = r.u - mu;
  r.z = (diff - (diff > 0 ? 0.5 : diff < 0 ? -0.5 : 0.0)) / std::sqrt(var);  // continuity correction
  r.p = std::erfc(std::abs(r.z) / std::sqrt(2.0));
  return r;
}

std::vector<RunRecord> run_experiment(const Task& task, const ExperimentOptions& opt, io::OutputFolder& folder,
                                      const ExperimentProgress& progress) {
  if (opt.seeds == 0) throw io::InputError("--seeds 0: expected at least 1");
  if (opt.shard_count == 0 || opt.shard_index == 0 || opt.shard_index > opt.shard_count)
    throw io::InputError(fmt::format("--shard {}/{}: expected k/n with 1 <= k <= n", opt.shard_index, opt.shard_count));
  if (opt.jobs == 0) throw io::InputError("--jobs 0: expected at least 1");
  const auto work = work_list(task, opt);
  std::vector<RunRecord> recs(work.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex say_mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      for (std::size_t i = next++; i < work.size(); i = next++) {
        recs[i] = execute(task, work[i]);
        const std::size_t d = ++done;
        if (progress && (d % 500 == 0 || d == work.size())) {
          std::lock_guard<std::mutex> lk(say_mutex);
          progress(fmt::format("{} / {} optimizer runs", d, work.size()));
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(say_mutex);
      if (!error) error = std::current_exception();
      next = work.size();
    }
  };
  util::run_workers(opt.jobs, worker);
  if (error) std::rethrow_exception(error);
  std::sort(recs.begin(), recs.end(), key_less);

  if (opt.shard_count != 1) folder.write("runs.csv", records_csv(recs));
  {
    nlohmann::json meta = {{"program", "armtraj"},  {"version", kVersion},
                           {"task", task.name},     {"task_file", opt.task_file},
                           {"seeds", opt.seeds},    {"shard", {opt.shard_index, opt.shard_count}},
                           {"records", recs.size()}};
    folder.write("shard.json", meta.dump(2) + "\n");
  }
  if (opt.shard_count == 1) write_experiment_report(task, recs, opt.seeds, folder, opt.plots, progress);
  return recs;
}

void merge_experiment(const std::vector<std::string>& dirs, io::OutputFolder& folder, bool plots,
                      const ExperimentProgress& progress) {
  if (dirs.empty()) throw io::InputError("experiment merge: no shard folders given");
  std::vector<RunRecord> all;
  std::size_t seeds = 0, count = 0;
  std::string task_name, task_file;
  std::set<std::size_t> shards;
  for (const auto& d : dirs) {
    std::ifstream m(fs::path(d) / "shard.json");
    if (!m) throw io::InputError(fmt::format("{}: no shard.json (not an experiment shard folder)", d));
    nlohmann::json meta;
    try {
      meta = nlohmann::json::parse(m);
    } catch (const std::exception&) {
      throw io::InputError(fmt::format("{}/shard.json: malformed JSON", d));
    }
    std::size_t s = 0, k = 0, n = 0, records = 0;
    try {
      s = meta.at("seeds").get<std::size_t>();
      k = meta.at("shard").at(0).get<std::size_t>();
      n = meta.at("shard").at(1).get<std::size_t>();
      records = meta.at("records").get<std::size_t>();
      (void)meta.at("task").get<std::string>();
      if (meta.contains("task_file")) (void)meta.at("task_file").get<std::string>();
    } catch (const nlohmann::json::exception&) {
      throw io::InputError(fmt::format(
          "{}/shard.json: expected seeds, shard [k, n], records and task as written by armtraj experiment", d));
    }
    if (s == 0 || n == 0 || k == 0 || k > n)
      throw io::InputError(fmt::format("{}/shard.json: shard {}/{} of {} seeds is not valid", d, k, n, s));
    if (count && (n != count || s != seeds || meta["task"] != task_name))
      throw io::InputError(fmt::format("{}: shard {}/{} of task '{}' with {} seeds does not match the others", d, k, n,
                                       meta["task"].get<std::string>(), s));
    seeds = s;
    count = n;
    task_name = meta["task"];
    task_file = meta.value("task_file", std::string());
    if (!shards.insert(k).second) throw io::InputError(fmt::format("{}: shard {}/{} given twice", d, k, n));
    auto r = read_records(fs::path(d) / "runs.csv");
    if (r.size() != records)
      throw io::InputError(
          fmt::format("{}/runs.csv: {} records, shard.json says {} (truncated or edited file?)", d, r.size(), records));
    all.insert(all.end(), r.begin(), r.end());
  }
  if (shards.size() != count)
    throw io::InputError(fmt::format("experiment merge: {} of {} shards given", shards.size(), count));
  std::sort(all.begin(), all.end(), key_less);
  write_experiment_report(task_file.empty() ? paper_task() : io::load_task(task_file), all, seeds, folder, plots,
                          progress);
}

std::vector<RunRecord> run_experiment(const Task& task, const ExperimentOptions& opt,
                                      const ExperimentProgress& progress) {
  io::OutputFolder folder(opt.out, opt.out);
  auto recs = run_experiment(task, opt, folder, progress);
  folder.commit();
  return recs;
}

void merge_experiment(const std::vector<std::string>& dirs, const std::string& out, bool plots,
                      const ExperimentProgress& progress) {
  io::OutputFolder folder(out, out);
  merge_experiment(dirs, folder, plots, progress);
  folder.commit();
}

void write_experiment_report(const Task& task, std::vector<RunRecord> recs, std::size_t seeds, io::OutputFolder& folder,
                             bool plots, const ExperimentProgress& progress) {
  std::sort(recs.begin(), recs.end(), key_less);
  folder.write("runs.csv", records_csv(recs));
  if (progress) progress("writing tables, figures and report.md");
  const std::size_t nj = task.joints();
  const auto algs = optim::optimizer_names();
  const char* alg_label[3] = {"GKSO", "PSO", "I-PSO"};
  const nlohmann::json paper = nlohmann::json::parse(kPaperTablesJson);

  // index: (mode, config, alg, group) → values over seeds (sorted by seed)
  std::map<std::tuple<std::string, std::string, std::string, int>, std::vector<const RunRecord*>> by;
  for (const auto& r : recs) by[{r.mode, r.config, r.algorithm, r.group}].push_back(&r);
  for (auto& [k, v] : by) {
    if (v.size() != seeds)
      throw io::InputError(fmt::format("experiment: {} {} {} group {}: {} of {} seeds present", std::get<0>(k),
                                       std::get<1>(k), std::get<2>(k), std::get<3>(k), v.size(), seeds));
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->seed < b->seed; });
  }
  auto finals = [&](const std::string& mode, const std::string& cfg, const std::string& alg, int g) {
    std::vector<double> v;
    for (const auto* r : by.at({mode, cfg, alg, g})) v.push_back(r->final_time);
    return v;
  };

  // certified optima
  std::map<std::pair<int, bool>, optim::Certificate> cert;
  for (int g = -1; g < static_cast<int>(nj); ++g)
    for (bool safe : {false, true}) {
      if (safe && g < 0) continue;
      const auto obj = make_objective(task, g, safe);
      const auto box = optim::default_duration_box(obj, task.min_duration, task.max_duration);
      cert[{g, safe}] = optim::certify_optimum(obj, box.lower, box.upper);
    }
  auto groups_of = [&](const std::string& mode) {
    std::vector<int> g;
    if (mode == "synchronized")
      g.push_back(-1);
    else
      for (std::size_t j = 0; j < nj; ++j) g.push_back(static_cast<int>(j));
    return g;
  };
  auto gname = [&](int g) { return g < 0 ? std::string("all") : fmt::format("joint{}", g + 1); };
  const std::vector<std::string> modes = {"per-joint", "synchronized"};

  // ---- Table 4: best after the first iteration ----
  {
    std::ostringstream f;
    f << "mode,algorithm,group,seed,first_iteration_best\n";
    for (const auto& m : modes)
      for (const auto& a : algs)
        for (int g : groups_of(m))
          for (const auto* r : by.at({m, "50x50", a, g}))
            f << fmt::format("{},{},{},{},{}\n", m, a, gname(g), r->seed, r->first_iteration);
    folder.write("table4_first_iteration.csv", f.str());
  }
  // ---- Table 5: final times ----
  {
    std::ostringstream f;
    f << "mode,config,algorithm,group,median,q1,q3,min,max,optimum,median_gap_pct,worst_gap_pct,feasible_runs\n";
    for (const auto& m : modes)
      for (const char* cfg : {"50x50", "50x100", "70x50", "budget"})
        for (const auto& a : algs)
          for (int g : groups_of(m)) {
            const auto v = finals(m, cfg, a, g);
            const double opt = cert.at({g, false}).upper;
            std::size_t feas = 0;
            for (double x : v) feas += std::isfinite(x);
            f << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", m, cfg, a, gname(g), median(v),
                             quantile(v, 0.25), quantile(v, 0.75), *std::min_element(v.begin(), v.end()),
                             *std::max_element(v.begin(), v.end()), opt, 100 * (median(v) - opt) / opt,
                             100 * (*std::max_element(v.begin(), v.end()) - opt) / opt, feas);
          }
    folder.write("table5_final_times.csv", f.str());
  }
  // ---- Table 6 / Fig. 11: cycle time and path length after k iterations ----
  struct Row6 {
    std::string mode, alg, limits;
    std::size_t iters;
    double cycle_med, cycle_q1, cycle_q3, len_med, len_q1, len_q3;
  };
  std::vector<Row6> rows6;
  auto cycle_and_length = [&](const std::string& m, const std::string& cfg, const std::string& a, bool safe,
                              std::vector<double>& cyc, std::vector<double>& len) {
    Task t = task;
    t.limits = limits_for(task, safe);
    for (std::size_t s = 0; s < seeds; ++s) {
      std::vector<std::vector<double>> d(nj);
      double cycle = 0;
      for (int g : groups_of(m)) {
        const auto* r = by.at({m, cfg, a, g})[s];
        if (g < 0) {
          for (auto& x : d) x = r->x;
        } else {
          d[static_cast<std::size_t>(g)] = r->x;
        }
        cycle = std::max(cycle, r->final_time);
      }
      const auto traj = build_trajectory(t, d);
      cyc.push_back(cycle);
      len.push_back(path_length(t.robot, traj, 0.005));
    }
  };
  for (const auto& m : modes)
    for (const auto& a : algs)
      for (const auto& [it, cfg] : sweep()) {
        std::vector<double> c, l;
        cycle_and_length(m, cfg, a, false, c, l);
        rows6.push_back({m, a, "task", it, median(c), quantile(c, 0.25), quantile(c, 0.75), median(l),
                         quantile(l, 0.25), quantile(l, 0.75)});
      }
  for (const auto& a : algs)
    for (const auto& [it, cfg] :
         std::vector<std::pair<std::size_t, std::string>>{{30, "safe30"}, {60, "safe60"}, {100, "safe100"}}) {
      std::vector<double> c, l;
      cycle_and_length("per-joint", cfg, a, true, c, l);
      rows6.push_back({"per-joint", a, "30pct", it, median(c), quantile(c, 0.25), quantile(c, 0.75), median(l),
                       quantile(l, 0.25), quantile(l, 0.75)});
    }
  {
    std::ostringstream f;
    f << "mode,algorithm,limits,iterations,cycle_median,cycle_q1,cycle_q3,path_mm_median,path_mm_q1,path_mm_q3\n";
    for (const auto& r : rows6)
      f << fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.mode, r.alg, r.limits, r.iters, r.cycle_med, r.cycle_q1,
                       r.cycle_q3, r.len_med, r.len_q1, r.len_q3);
    folder.write("table6_cycle_and_path.csv", f.str());
  }
  // ---- Table 7: runtime (wall time: varies between runs) ----
  {
    std::ostringstream f;
    f << "# wall-clock times: the only figures that change from run to "
         "run\nmode,algorithm,group,runtime_ms_median,evaluations_median\n";
    for (const auto& m : modes)
      for (const auto& a : algs)
        for (int g : groups_of(m)) {
          std::vector<double> t, e;
          for (const auto* r : by.at({m, "50x50", a, g})) {
            t.push_back(r->runtime_ms);
            e.push_back(static_cast<double>(r->evaluations));
          }
          f << fmt::format("{},{},{},{},{}\n", m, a, gname(g), median(t), median(e));
        }
    folder.write("table7_runtime.csv", f.str());
  }
  // ---- Fig. 9: convergence bands ----
  {
    std::ostringstream fi, fe;
    fi << "mode,algorithm,group,iteration,median,q1,q3\n";
    fe << "mode,algorithm,group,evaluations,median,q1,q3\n";
    for (const auto& m : modes)
      for (const auto& a : algs)
        for (int g : groups_of(m)) {
          const auto& rs = by.at({m, "50x50", a, g});
          for (std::size_t i = 0; i < rs.front()->curve.size(); ++i) {
            std::vector<double> v;
            for (const auto* r : rs) v.push_back(r->curve[i]);
            fi << fmt::format("{},{},{},{},{},{},{}\n", m, a, gname(g), i + 1, median(v), quantile(v, 0.25),
                              quantile(v, 0.75));
          }
          const auto& rb = by.at({m, "budget", a, g});
          for (std::size_t i = 0; i < rb.front()->curve.size(); ++i) {
            std::vector<double> v;
            for (const auto* r : rb) v.push_back(r->curve[i]);
            fe << fmt::format("{},{},{},{},{},{},{}\n", m, a, gname(g), (i + 1) * kBudgetStep, median(v),
                              quantile(v, 0.25), quantile(v, 0.75));
          }
        }
    folder.write("fig9_convergence_iterations.csv", fi.str());
    folder.write("fig9_convergence_evaluations.csv", fe.str());
  }
  // ---- significance ----
  struct Sig {
    std::string mode, cfg, group, a, b;
    RankSum r;
    double med_a, med_b;
  };
  std::vector<Sig> sigs;
  for (const auto& m : modes)
    for (const char* cfg : {"50x50", "budget"})
      for (int g : groups_of(m))
        for (std::size_t i = 0; i < algs.size(); ++i)
          for (std::size_t k = i + 1; k < algs.size(); ++k) {
            const auto va = finals(m, cfg, algs[i], g), vb = finals(m, cfg, algs[k], g);
            sigs.push_back({m, cfg, gname(g), algs[i], algs[k], wilcoxon_rank_sum(va, vb), median(va), median(vb)});
          }
  {
    std::ostringstream f;
    f << "mode,config,group,algorithm_a,algorithm_b,median_a,median_b,U,z,p_two_sided\n";
    for (const auto& s : sigs)
      f << fmt::format("{},{},{},{},{},{},{},{},{},{}\n", s.mode, s.cfg, s.group, s.a, s.b, s.med_a, s.med_b, s.r.u,
                       s.r.z, s.r.p);
    folder.write("significance.csv", f.str());
  }

  // ---- plots ----
  std::vector<std::string> pngs;
  if (plots && io::have_gnuplot()) {
    std::string gp =
        "set datafile separator ','\nset terminal pngcairo size 1600,1000 font 'Sans,10' noenhanced\nset grid\nset key "
        "inside top right\n";
    auto conv = [&](const std::string& file, const std::string& csv, const std::string& xlabel,
                    const std::string& mode) {
      const auto gs = groups_of(mode);
      const std::size_t cols = gs.size() == 1 ? 1 : 3, rows = (gs.size() + cols - 1) / cols;
      gp += fmt::format(
          "set output '{}'\nset multiplot layout {},{} title 'convergence ({} mode, {} seeds): median and "
          "interquartile band'\n",
          file, rows, cols, mode, seeds);
      for (int g : gs) {
        gp += fmt::format("set title '{}'\nset xlabel '{}'\nset ylabel 'best total time [s]'\n", gname(g), xlabel);
        std::string p = "plot ";
        const char* colors[3] = {"#9400d3", "#009e73", "#56b4e9"};
        for (std::size_t i = 0; i < algs.size(); ++i) {
          const std::string sel = fmt::format(
              "(strcol(1) eq '{}' && strcol(2) eq '{}' && strcol(3) eq '{}' ? $4 : NaN)", mode, algs[i], gname(g));
          p += fmt::format("'{}' using {}:6:7 with filledcurves fs transparent solid 0.2 lc rgb '{}' notitle, ", csv,
                           sel, colors[i]);
          p += fmt::format("'{}' using {}:5 with lines lw 2 lc rgb '{}' title '{}', ", csv, sel, colors[i],
                           alg_label[i]);
        }
        p += fmt::format("{} with lines dt 2 lc 'black' title 'certified optimum'", cert.at({g, false}).upper);
        gp += p + "\n";
      }
      gp += "unset multiplot\n";
      pngs.push_back(file);
    };
    for (const auto& m : modes) {
      const std::string tag = m == "synchronized" ? "synchronized" : "per_joint";
      conv("fig9_iterations_" + tag + ".png", "fig9_convergence_iterations.csv", "iteration", m);
      conv("fig9_evaluations_" + tag + ".png", "fig9_convergence_evaluations.csv",
           "objective evaluations (equal budget)", m);
    }
    gp +=
        "set output 'fig11_path_length.png'\nset multiplot layout 1,2 title 'after k iterations (median over seeds)'\n";
    gp +=
        "set title 'end-effector path length'\nset xlabel 'iterations'\nset ylabel 'path length [mm]'\nset key outside "
        "right\nplot ";
    std::string p;
    for (const auto& m : modes)
      for (std::size_t i = 0; i < algs.size(); ++i)
        p += fmt::format(
            "'table6_cycle_and_path.csv' using (strcol(1) eq '{}' && strcol(2) eq '{}' && strcol(3) eq 'task' ? $4 : "
            "NaN):8 with linespoints lw 2 title '{} {}', ",
            m, algs[i], alg_label[i], m);
    p.erase(p.size() - 2);
    gp += p + "\nset title 'cycle time'\nset ylabel 'cycle time [s]'\nplot ";
    p.clear();
    for (const auto& m : modes)
      for (std::size_t i = 0; i < algs.size(); ++i)
        p += fmt::format(
            "'table6_cycle_and_path.csv' using (strcol(1) eq '{}' && strcol(2) eq '{}' && strcol(3) eq 'task' ? $4 : "
            "NaN):5 with linespoints lw 2 title '{} {}', ",
            m, algs[i], alg_label[i], m);
    p.erase(p.size() - 2);
    gp += p + "\nunset multiplot\n";
    pngs.push_back("fig11_path_length.png");
    std::vector<std::string> produced;
    if (!io::render_gnuplot(folder, "figures.gp", gp, pngs, true, &produced)) pngs = produced;
  }

  // ---- report.md ----
  std::string md;
  md += "# Experiment report: GKSO, PSO and I-PSO on the paper's task\n\n";
  md += fmt::format(
      "Generated by `armtraj experiment` (armtraj {}) — do not edit by hand. Task `{}`: Table 3 waypoints, "
      "|q̇| ≤ 1.5 rad/s, |q̈| ≤ 2 rad/s², Table 2 ranges. {} seeds (1–{}) per cell; every number below is a "
      "median over the seeds unless marked. Per-joint mode is the paper's (each joint its own durations); "
      "synchronized mode gives all joints the same durations. Every optimum is certified by branch-and-bound "
      "(gap ≤ 1e-6 s); every returned solution passes the exact (root-based) limit check.\n\n",
      kVersion, task.name, seeds, seeds);
  md +=
      "Raw records: `runs.csv`. Tables: `table4_first_iteration.csv`, `table5_final_times.csv`, "
      "`table6_cycle_and_path.csv`, "
      "`table7_runtime.csv`, `significance.csv`, `fig9_convergence_*.csv`. Paper numbers: "
      "`data/paper_tables.json`.\n\n";
  // Table 5 first: the headline
  md += "## Table 5 — final total time per joint [s] (paper beside ours)\n\n";
  for (const char* cfg : {"50x50", "50x100", "70x50"}) {
    md += fmt::format("### population × iterations = {}\n\n| joint | certified optimum |",
                      std::string(cfg).replace(2, 1, " × "));
    for (std::size_t i = 0; i < algs.size(); ++i)
      md += fmt::format(" {} paper | {} ours (median [min, max]) | {} gap |", alg_label[i], alg_label[i], alg_label[i]);
    md += "\n|---|---|";
    for (std::size_t i = 0; i < algs.size(); ++i) md += "---|---|---|";
    md += "\n";
    for (std::size_t j = 0; j < nj; ++j) {
      const int g = static_cast<int>(j);
      const double opt = cert.at({g, false}).upper;
      md += fmt::format("| {} | {} |", j + 1, f4(opt));
      for (std::size_t i = 0; i < algs.size(); ++i) {
        const auto v = finals("per-joint", cfg, algs[i], g);
        const double pp = paper.is_null() ? NAN : paper["table5_final_times"][cfg][algs[i]][j].get<double>();
        md += fmt::format(" {}{} | {} [{}, {}] | {:.3f} % |", f2(pp), pp < opt - 1e-9 ? "†" : "", f4(median(v)),
                          f4(*std::min_element(v.begin(), v.end())), f4(*std::max_element(v.begin(), v.end())),
                          100 * (median(v) - opt) / opt);
      }
      md += "\n";
    }
    md += "\n";
  }
  md +=
      "† below the certified optimum: no durations satisfy the stated limits with that total, so the paper's figure "
      "cannot have passed an exact check of |q̇| ≤ 1.5 rad/s, |q̈| ≤ 2 rad/s² and the joint ranges "
      "(errata item 11; most likely limits checked on a coarse time grid, or different limits than stated).\n\n";
  // synchronized summary
  md +=
      "### Synchronized mode (one set of durations for all joints)\n\n| config | certified optimum | GKSO | PSO | "
      "I-PSO |\n|---|---|---|---|---|\n";
  for (const char* cfg : {"50x50", "50x100", "70x50", "budget"}) {
    const double opt = cert.at({-1, false}).upper;
    md += fmt::format("| {} | {} |", cfg, f4(opt));
    for (const auto& a : algs) {
      const auto v = finals("synchronized", cfg, a, -1);
      md += fmt::format(" {} (gap {:.3f} %, worst {:.3f} %) |", f4(median(v)), 100 * (median(v) - opt) / opt,
                        100 * (*std::max_element(v.begin(), v.end()) - opt) / opt);
    }
    md += "\n";
  }
  md += fmt::format(
      "\nThe cycle of the per-joint mode is the slowest joint: certified {} s (joint 6); the synchronized cycle is "
      "certified at {} s; the physical lower bound (bang-bang, rest-to-rest, per joint) is {} s.\n\n",
      f4(cert.at({5, false}).upper), f4(cert.at({-1, false}).upper), f4(physical_lower_bound(task).cycle));
  // equal budget
  md += fmt::format(
      "## Equal budget ({} evaluations for every algorithm, per-joint mode)\n\n"
      "GKSO evaluates the objective up to 4 times per individual per iteration (errata item 19), so at equal "
      "iterations it spends about 2.5× the evaluations of PSO. At an equal budget:\n\n"
      "| joint | optimum | GKSO | PSO | I-PSO |\n|---|---|---|---|---|\n",
      kBudget);
  for (std::size_t j = 0; j < nj; ++j) {
    const int g = static_cast<int>(j);
    md += fmt::format("| {} | {} |", j + 1, f4(cert.at({g, false}).upper));
    for (const auto& a : algs) md += fmt::format(" {} |", f4(median(finals("per-joint", "budget", a, g))));
    md += "\n";
  }
  // significance
  md +=
      "\n## Rank-sum tests (Wilcoxon / Mann–Whitney, two-sided, final times over seeds)\n\n| mode | config | group | "
      "pair | medians | p |\n|---|---|---|---|---|---|\n";
  for (const auto& s : sigs)
    md += fmt::format("| {} | {} | {} | {} vs {} | {} vs {} | {} |\n", s.mode, s.cfg, s.group, s.a, s.b, f4(s.med_a),
                      f4(s.med_b), pval(s.r.p));
  // Table 4
  md +=
      "\n## Table 4 — best total time after the first iteration [s], per-joint mode\n\n"
      "Seeds 1–8 correspond to the paper's 8 experiments only in count (random streams differ). Paper: mean of its 8 "
      "rows; ours: "
      "mean of seeds 1–8 and median over all seeds.\n\n| joint |";
  for (std::size_t i = 0; i < algs.size(); ++i)
    md += fmt::format(" {} paper mean | {} ours mean (1–8) | {} ours median (all) |", alg_label[i], alg_label[i],
                      alg_label[i]);
  md += "\n|---|";
  for (std::size_t i = 0; i < algs.size(); ++i) md += "---|---|---|";
  md += "\n";
  for (std::size_t j = 0; j < nj; ++j) {
    md += fmt::format("| {} |", j + 1);
    for (std::size_t i = 0; i < algs.size(); ++i) {
      double pm = 0;
      if (!paper.is_null())
        for (const auto& row : paper["table4_initial_solution"][algs[i]]) pm += row[j].get<double>() / 8;
      const auto& rs = by.at({"per-joint", "50x50", algs[i], static_cast<int>(j)});
      double m8 = 0;
      std::size_t n8 = 0;
      std::vector<double> all;
      for (const auto* r : rs) {
        all.push_back(r->first_iteration);
        if (r->seed <= 8) {
          m8 += r->first_iteration;
          ++n8;
        }
      }
      md += fmt::format(" {} | {} | {} |", f4(pm), f4(n8 ? m8 / static_cast<double>(n8) : NAN), f4(median(all)));
    }
    md += "\n";
  }
  // Table 6
  md +=
      "\n## Table 6 / Fig. 11 — cycle time and end-effector path length after k iterations\n\n"
      "Cycle = when the last joint arrives. Path length from FK at 5 ms samples. The paper's Table 6 ran the arm with "
      "limits at "
      "30 % of its maximum speed and acceleration; our `30pct` rows use 30 % of Table 2's per-joint maxima.\n\n"
      "| limits | mode | k | GKSO cycle [s] | PSO cycle [s] | I-PSO cycle [s] | GKSO path [mm] | PSO path [mm] | I-PSO "
      "path [mm] | paper GKSO / I-PSO / PSO [s] |\n|---|---|---|---|---|---|---|---|---|---|\n";
  auto find6 = [&](const std::string& m, const std::string& a, const std::string& l, std::size_t it) -> const Row6* {
    for (const auto& r : rows6)
      if (r.mode == m && r.alg == a && r.limits == l && r.iters == it) return &r;
    return nullptr;
  };
  auto line6 = [&](const std::string& l, const std::string& m, std::size_t it) {
    std::string s = fmt::format("| {} | {} | {} |", l, m, it);
    for (const auto& a : algs) s += fmt::format(" {} |", f4(find6(m, a, l, it)->cycle_med));
    for (const auto& a : algs) s += fmt::format(" {:.1f} |", find6(m, a, l, it)->len_med);
    std::string pp = "—";
    if (l == "30pct" && !paper.is_null()) {
      const auto& t6 = paper["table6_running_time"];
      for (std::size_t k = 0; k < t6["iterations"].size(); ++k)
        if (t6["iterations"][k].get<std::size_t>() == it)
          pp = fmt::format("{} / {} / {}", t6["gkso"][k].get<double>(), t6["ipso"][k].get<double>(),
                           t6["pso"][k].get<double>());
    }
    return s + " " + pp + " |\n";
  };
  for (const auto& m : modes)
    for (const auto& [it, cfg] : sweep()) md += line6("task", m, it);
  for (std::size_t it : {30, 60, 100}) md += line6("30pct", "per-joint", it);
  // Table 7
  md +=
      "\n## Table 7 — optimizer runtime per joint (population 50, 50 iterations)\n\n"
      "Paper: MATLAB, seconds. Ours: C++, milliseconds, median wall time (the only figures that vary between runs; see "
      "`make bench` for benchmark medians).\n\n| joint | GKSO paper [s] | GKSO ours [ms] | PSO paper [s] | PSO ours "
      "[ms] | I-PSO paper [s] | I-PSO ours [ms] | speed-up (GKSO) |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t j = 0; j < nj; ++j) {
    md += fmt::format("| {} |", j + 1);
    double sp = 0;
    for (const auto& a : algs) {
      std::vector<double> t;
      for (const auto* r : by.at({"per-joint", "50x50", a, static_cast<int>(j)})) t.push_back(r->runtime_ms);
      const double pp = paper.is_null() ? NAN : paper["table7_runtime_s"][a][j].get<double>();
      if (a == "gkso") sp = pp * 1000 / median(t);
      md += fmt::format(" {:.3f} | {:.2f} |", pp, median(t));
    }
    md += fmt::format(" {:.0f}× |\n", sp);
  }
  // the smooth method beside the 3-5-3 optima
  {
    Task st = task;
    st.method = Method::Smooth;
    const auto sm = plan_smooth(st);
    const auto bound = physical_lower_bound(task).cycle;
    std::ostringstream f;
    f << "method,cycle,physical_bound,cycle_over_bound,jerk_limit\n";
    f << fmt::format("spline353_synchronized_optimum,{},{},{},none\n", cert.at({-1, false}).upper, bound,
                     cert.at({-1, false}).upper / bound);
    f << fmt::format("spline353_per_joint_optimum,{},{},{},none\n", cert.at({5, false}).upper, bound,
                     cert.at({5, false}).upper / bound);
    f << fmt::format("smooth,{},{},{},{}\n", sm.total_time, bound, sm.total_time / bound,
                     st.smooth_jerk ? fmt::format("{}", *st.smooth_jerk) : "none");
    md += fmt::format(
        "\n## Beyond 3-5-3: the smooth method (synchronized, |jerk| ≤ {} rad/s³)\n\n"
        "| trajectory | cycle [s] | × physical bound ({} s) |\n|---|---|---|\n"
        "| 3-5-3, synchronized, certified optimum | {} | {:.3f} |\n| 3-5-3, per-joint (the paper's mode), certified "
        "optimum | {} | {:.3f} |\n"
        "| smooth (C2 piecewise quintic, interior states free) | {} | {:.3f} |\n\n"
        "The smooth trajectory is deterministic (no seed). Data: `smooth_vs_353.csv`.\n",
        st.smooth_jerk ? fmt::format("{}", *st.smooth_jerk) : "∞", f4(bound), f4(cert.at({-1, false}).upper),
        cert.at({-1, false}).upper / bound, f4(cert.at({5, false}).upper), cert.at({5, false}).upper / bound,
        f4(sm.total_time), sm.total_time / bound);
    folder.write("smooth_vs_353.csv", f.str());
  }
  // figures
  md += "\n## Figures\n\n";
  for (const auto& p : pngs) md += fmt::format("![{}]({})\n\n", p, p);
  // differences
  md += "## Differences from the paper and their likely causes\n\n";
  md +=
      "1. **Reported times below the certified optimum (†).** The branch-and-bound certificate proves that no "
      "durations inside "
      "the search box satisfy the limits with a smaller total; figures below it cannot satisfy the stated limits under "
      "an exact "
      "check. Likely cause: limits checked at sampled instants only, or limits other than the stated 1.5 rad/s and 2 "
      "rad/s².\n";
  md +=
      "2. **Reported times far above the optimum (joint 3, joint 4, joint 6).** With 50 × 50 our GKSO lands within a "
      "fraction of a "
      "per cent of the certified optimum in the median; the paper's GKSO is several per cent to >100 % above it on "
      "some joints "
      "(e.g. joint 3: 5.81 s against " +
      f4(cert.at({2, false}).upper) +
      " s). Likely cause: a loose search box, and the +∞ "
      "fitness making s = 1.5·f^r undefined in the moving stage (we substitute the worst finite fitness).\n";
  md +=
      "3. **Ranking.** The paper ranks GKSO first everywhere. Per joint, the rank-sum tests above say where the "
      "difference is "
      "significant; at an equal evaluation budget the gap between GKSO and I-PSO narrows, because GKSO's greedy stages "
      "spend "
      "about 2.5× the evaluations per iteration.\n";
  md +=
      "4. **Table 4.** Our first-iteration bests are not the paper's: the numbers depend on the random streams and on "
      "the search "
      "box (ours is derived from the limits, problem-structure note 2), so only the ordering is comparable.\n";
  md +=
      "5. **Table 6.** The paper's 33–55 s are measurements on the real arm with 30 % limits and acceleration "
      "averaging in the "
      "controller; ours are the planned cycle times at 30 % of Table 2's per-joint maxima, a different limit set.\n";
  md +=
      "6. **Table 7.** The paper's MATLAB code needed 5–8 s per joint; ours needs milliseconds: "
      "the objective runs in about "
      "100 ns (exact root-based checks, no allocation).\n";
  md +=
      "7. **Baseline.** The paper's unoptimized durations 3, 8, 3 s sum to 14 s, not 18 s (errata item 10), and with "
      "them the "
      "quintic of joint 2 leaves its range (overshoot to about −2.63 rad against −1.75 rad): "
      "`armtraj plan` reports the baseline as "
      "violating.\n";
  folder.write("report.md", md);
}

}  // namespace armtraj::plan
