#include "armtraj/experiment/tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "armtraj/error.hpp"
#include "armtraj/plan/bound.hpp"
#include "armtraj/plan/planner.hpp"

namespace armtraj::experiment {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> algorithms_of(const std::vector<RunRecord>& recs) {
  std::vector<std::string> a;
  for (const auto& r : recs)
    if (std::find(a.begin(), a.end(), r.algorithm) == a.end()) a.push_back(r.algorithm);
  const auto reg = optim::optimizer_names();
  auto rank = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(reg.begin(), reg.end(), n) - reg.begin());
  };
  std::sort(a.begin(), a.end(),
            [&](const auto& x, const auto& y) { return std::pair(rank(x), x) < std::pair(rank(y), y); });
  return a;
}
}  // namespace

std::string csv_number(double x) {
  return std::isfinite(x) ? fmt::format("{}", x) : std::string();
}

Tables::Tables(plan::Task task, std::vector<RunRecord> records, std::size_t seeds)
    : task_(std::move(task)), records_(std::move(records)), seeds_(seeds) {
  std::sort(records_.begin(), records_.end(), key_less);
  algorithms_ = algorithms_of(records_);
  index();
  bound_ = plan::physical_lower_bound(task_).cycle;
  certify();
  cycles();
  tests();
  other_schemes();
}

std::string Tables::label(const std::string& algorithm) const {
  const auto* o = optim::find_optimizer(algorithm);
  return o ? o->label : algorithm;
}

std::vector<int> Tables::groups(const std::string& mode) const {
  std::vector<int> g;
  if (mode == "synchronized") return {-1};
  for (std::size_t j = 0; j < task_.joints(); ++j) g.push_back(static_cast<int>(j));
  return g;
}

std::string Tables::group_name(int g) const {
  return g < 0 ? std::string("all") : fmt::format("joint{}", g + 1);
}

void Tables::index() {
  for (const auto& r : records_) by_[{r.mode, r.config, r.algorithm, r.group}].push_back(&r);
  if (algorithms_.empty()) throw InputError("experiment: no run records");
  for (const auto& m : modes_)
    for (const auto& c : configs()) {
      if (c.safe && m != "per-joint") continue;
      for (const auto& a : algorithms_)
        for (int g : groups(m)) {
          const auto it = by_.find({m, c.name, a, g});
          const std::size_t n = it == by_.end() ? 0 : it->second.size();
          if (n != seeds_)
            throw InputError(
                fmt::format("experiment: {} {} {} group {}: {} of {} seeds present", m, c.name, a, g, n, seeds_));
          std::sort(it->second.begin(), it->second.end(), [](auto* x, auto* y) { return x->seed < y->seed; });
        }
    }
}

const std::vector<const RunRecord*>& Tables::runs(const std::string& mode, const std::string& config,
                                                  const std::string& algorithm, int group) const {
  return by_.at({mode, config, algorithm, group});
}

std::vector<double> Tables::finals(const std::string& mode, const std::string& config, const std::string& algorithm,
                                   int group) const {
  std::vector<double> v;
  for (const auto* r : runs(mode, config, algorithm, group)) v.push_back(r->final_time);
  return v;
}

std::vector<util::Summary> Tables::convergence(const std::string& mode, const std::string& config,
                                               const std::string& algorithm, int group) const {
  const auto& rs = runs(mode, config, algorithm, group);
  std::vector<util::Summary> band;
  for (std::size_t i = 0; !rs.empty() && i < rs.front()->curve.size(); ++i) {
    std::vector<double> v;
    for (const auto* r : rs) v.push_back(r->curve[i]);
    band.push_back(util::summarize(v));
  }
  return band;
}

void Tables::certify() {
  for (int g = -1; g < static_cast<int>(task_.joints()); ++g) {
    const auto s = make_scheme(task_, g, false);
    if (s->certifiable()) certificates_[g] = s->certify(optim::CertifyOptions{});
  }
}

double Tables::optimum(int group) const {
  const auto it = certificates_.find(group);
  if (it == certificates_.end()) return kNaN;
  const auto st = it->second.status;
  return st == optim::Certificate::Status::Certified || st == optim::Certificate::Status::Budget ? it->second.upper
                                                                                                 : kNaN;
}

int Tables::slowest_joint() const {
  int best = 0;
  for (int j = 1; j < static_cast<int>(task_.joints()); ++j)
    if (optimum(j) > optimum(best)) best = j;
  return best;
}

double Tables::per_joint_cycle_optimum() const {
  double c = 0;
  for (int j = 0; j < static_cast<int>(task_.joints()); ++j) {
    if (!std::isfinite(optimum(j))) return kNaN;
    c = std::max(c, optimum(j));
  }
  return c;
}

void Tables::cycles() {
  auto row = [&](const std::string& m, const std::string& cfg, const std::string& a, bool safe,
                 const std::string& limits, std::size_t it) {
    std::map<int, std::unique_ptr<scheme::Scheme>> schemes;
    for (int g : groups(m)) schemes[g] = make_scheme(task_, g, safe);
    std::vector<double> cyc, len;
    for (std::size_t s = 0; s < seeds_; ++s) {
      std::vector<trajectory::JointTrack> tracks(task_.joints());
      double cycle = 0;
      for (int g : groups(m)) {
        const auto* r = runs(m, cfg, a, g)[s];
        const auto traj = schemes[g]->build(r->x.data());
        if (g < 0)
          for (std::size_t j = 0; j < tracks.size(); ++j) tracks[j] = traj.joint(j);
        else
          tracks[static_cast<std::size_t>(g)] = traj.joint(0);
        cycle = std::max(cycle, r->final_time);
      }
      cyc.push_back(cycle);
      len.push_back(plan::path_length(task_.robot, trajectory::Trajectory(std::move(tracks)), 0.005));
    }
    cycle_rows_.push_back({m, a, limits, it, util::summarize(cyc), util::summarize(len)});
  };
  for (const auto& m : modes_)
    for (const auto& a : algorithms_)
      for (const auto& [it, cfg] : sweep()) row(m, cfg, a, false, "task", it);
  for (const auto& a : algorithms_)
    for (const auto& [it, cfg] : safe_sweep()) row("per-joint", cfg, a, true, "30pct", it);
}

const CycleRow* Tables::cycle_row(const std::string& mode, const std::string& algorithm, const std::string& limits,
                                  std::size_t iterations) const {
  for (const auto& r : cycle_rows_)
    if (r.mode == mode && r.algorithm == algorithm && r.limits == limits && r.iterations == iterations) return &r;
  return nullptr;
}

void Tables::tests() {
  for (const auto& m : modes_)
    for (const char* cfg : {"50x50", "budget"})
      for (int g : groups(m))
        for (std::size_t i = 0; i < algorithms_.size(); ++i)
          for (std::size_t k = i + 1; k < algorithms_.size(); ++k) {
            const auto va = finals(m, cfg, algorithms_[i], g), vb = finals(m, cfg, algorithms_[k], g);
            significance_.push_back({m, cfg, group_name(g), algorithms_[i], algorithms_[k],
                                     util::wilcoxon_rank_sum(va, vb), util::median(va), util::median(vb)});
          }
}

void Tables::other_schemes() {
  for (const auto& e : scheme::schemes()) {
    if (e.name == task_.method) continue;
    plan::Task t = task_;
    t.method = e.name;
    t.mode = plan::Mode::Synchronized;
    t.optimizers = {algorithms_.front()};
    t.baseline_durations.clear();
    t.certify = false;
    SchemeRow row{e.name, e.label, kNaN, {}};
    try {
      row.cycle = plan::run_plan(t).results.front().total_time;
    } catch (const InputError& err) {
      row.outcome = err.what();
    }
    schemes_.push_back(row);
  }
}

std::vector<std::pair<std::string, std::string>> Tables::csv_files() const {
  std::vector<std::pair<std::string, std::string>> files;
  const auto& algs = algorithms_;
  {  // Table 4: best after the first iteration
    std::ostringstream f;
    f << "mode,algorithm,group,seed,first_iteration_best\n";
    for (const auto& m : modes_)
      for (const auto& a : algs)
        for (int g : groups(m))
          for (const auto* r : runs(m, "50x50", a, g))
            f << fmt::format("{},{},{},{},{}\n", m, a, group_name(g), r->seed, csv_number(r->first_iteration));
    files.emplace_back("table4_first_iteration.csv", f.str());
  }
  {  // Table 5: final times
    std::ostringstream f;
    f << "mode,config,algorithm,group,median,q1,q3,min,max,optimum,median_gap_pct,worst_gap_pct,feasible_runs\n";
    for (const auto& m : modes_)
      for (const char* cfg : {"50x50", "50x100", "70x50", "budget"})
        for (const auto& a : algs)
          for (int g : groups(m)) {
            const auto v = finals(m, cfg, a, g);
            const auto s = util::summarize(v);
            const double opt = optimum(g);
            std::size_t feas = 0;
            for (double x : v) feas += std::isfinite(x);
            f << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", m, cfg, a, group_name(g), csv_number(s.median),
                             csv_number(s.q1), csv_number(s.q3), csv_number(s.min), csv_number(s.max), csv_number(opt),
                             csv_number(100 * (s.median - opt) / opt), csv_number(100 * (s.max - opt) / opt), feas);
          }
    files.emplace_back("table5_final_times.csv", f.str());
  }
  {  // Table 6 / Fig. 11
    std::ostringstream f;
    f << "mode,algorithm,limits,iterations,cycle_median,cycle_q1,cycle_q3,path_m_median,path_m_q1,path_m_q3\n";
    for (const auto& r : cycle_rows_)
      f << fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.mode, r.algorithm, r.limits, r.iterations,
                       csv_number(r.cycle.median), csv_number(r.cycle.q1), csv_number(r.cycle.q3),
                       csv_number(r.path.median), csv_number(r.path.q1), csv_number(r.path.q3));
    files.emplace_back("table6_cycle_and_path.csv", f.str());
  }
  {  // Table 7: runtime (wall time: varies between runs)
    std::ostringstream f;
    f << "# wall-clock times: the only figures that change from run to "
         "run\nmode,algorithm,group,runtime_ms_median,evaluations_median\n";
    for (const auto& m : modes_)
      for (const auto& a : algs)
        for (int g : groups(m)) {
          std::vector<double> t, e;
          for (const auto* r : runs(m, "50x50", a, g)) {
            t.push_back(r->runtime_ms);
            e.push_back(static_cast<double>(r->evaluations));
          }
          f << fmt::format("{},{},{},{},{}\n", m, a, group_name(g), util::median(t), util::median(e));
        }
    files.emplace_back("table7_runtime.csv", f.str());
  }
  {  // Fig. 9: convergence bands
    std::ostringstream fi, fe;
    fi << "mode,algorithm,group,iteration,median,q1,q3\n";
    fe << "mode,algorithm,group,evaluations,median,q1,q3\n";
    auto band = [&](std::ostringstream& f, const std::string& config, const std::string& m, const std::string& a, int g,
                    std::size_t step) {
      const auto b = convergence(m, config, a, g);
      for (std::size_t i = 0; i < b.size(); ++i)
        f << fmt::format("{},{},{},{},{},{},{}\n", m, a, group_name(g), (i + 1) * step, csv_number(b[i].median),
                         csv_number(b[i].q1), csv_number(b[i].q3));
    };
    for (const auto& m : modes_)
      for (const auto& a : algs)
        for (int g : groups(m)) {
          band(fi, "50x50", m, a, g, 1);
          band(fe, "budget", m, a, g, kBudgetStep);
        }
    files.emplace_back("fig9_convergence_iterations.csv", fi.str());
    files.emplace_back("fig9_convergence_evaluations.csv", fe.str());
  }
  {  // significance
    std::ostringstream f;
    f << "mode,config,group,algorithm_a,algorithm_b,median_a,median_b,U,z,p_two_sided\n";
    for (const auto& s : significance_)
      f << fmt::format("{},{},{},{},{},{},{},{},{},{}\n", s.mode, s.config, s.group, s.a, s.b, csv_number(s.median_a),
                       csv_number(s.median_b), s.test.u, s.test.z, s.test.p);
    files.emplace_back("significance.csv", f.str());
  }
  {  // the other schemes beside the task's
    std::ostringstream f;
    f << "method,cycle,physical_bound,cycle_over_bound,jerk_limit\n";
    const std::string jerk = task_.smooth_jerk ? fmt::format("{}", *task_.smooth_jerk) : "none";
    const bool own_jerk = scheme::find_scheme(task_.method)->jerk_limited;
    f << fmt::format("{}_synchronized_optimum,{},{},{},{}\n", task_.method, csv_number(optimum(-1)), bound_,
                     csv_number(optimum(-1) / bound_), own_jerk ? jerk : "none");
    f << fmt::format("{}_per_joint_optimum,{},{},{},{}\n", task_.method, csv_number(per_joint_cycle_optimum()), bound_,
                     csv_number(per_joint_cycle_optimum() / bound_), own_jerk ? jerk : "none");
    for (const auto& s : schemes_)
      f << fmt::format("{},{},{},{},{}\n", s.method, csv_number(s.cycle), bound_, csv_number(s.cycle / bound_),
                       scheme::find_scheme(s.method)->jerk_limited ? jerk : "none");
    files.emplace_back("schemes.csv", f.str());
  }
  return files;
}

}  // namespace armtraj::experiment
