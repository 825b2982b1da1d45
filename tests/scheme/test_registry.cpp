// The extension points: a fourth optimizer and a new scheme registered from this file (one registration line
// each) show up in the planner, task validation and the experiment with no other edit; the registries reject
// duplicate and malformed names.
#include <unistd.h>

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "armtraj/io/error.hpp"
#include "armtraj/io/experiment_folder.hpp"
#include "armtraj/optim/optimizer.hpp"
#include "armtraj/plan/planner.hpp"
#include "armtraj/scheme/spline353.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace armtraj;

namespace {
/// Pure random search: the simplest optimizer, deterministic per seed.
class RandomSearch final : public optim::Optimizer {
 public:
  using Optimizer::Optimizer;
  [[nodiscard]] std::string name() const override { return "random"; }
  [[nodiscard]] optim::Result run(const optim::Problem& p) const override {
    std::mt19937_64 g(settings_.seed);
    optim::Result r;
    r.algorithm = name();
    r.best_f = std::numeric_limits<double>::infinity();
    std::vector<double> x(p.dimension());
    const std::size_t budget = settings_.max_evaluations.value_or(settings_.population * settings_.iterations);
    for (std::size_t e = 0; e < budget; ++e) {
      for (std::size_t d = 0; d < x.size(); ++d)
        x[d] = std::uniform_real_distribution<double>(p.lower()[d], p.upper()[d])(g);
      double f = 0;
      p.evaluate(x.data(), 1, &f);
      ++r.evaluations;
      if (f < r.best_f) {
        r.best_f = f;
        r.best_x = x;
      }
      r.best_per_evaluation.push_back(r.best_f);
      if ((e + 1) % settings_.population == 0) {
        r.best_per_iteration.push_back(r.best_f);
        r.evaluations_per_iteration.push_back(r.evaluations);
      }
    }
    r.iterations = r.best_per_iteration.size();
    return r;
  }
};

/// A scheme from this file: 3-5-3 timed uniformly (one decision variable, the common segment duration).
class Uniform353 final : public scheme::Scheme {
 public:
  explicit Uniform353(const scheme::Input& in)
      : inner_(in),
        n_(in.points() - 1),
        problem_(
            [this](const double* x) {
              std::vector<double> d(n_, x[0]);
              double f = 0;
              inner_.problem()->evaluate(d.data(), 1, &f);
              return f;
            },
            {0.05}, {10.0}) {}
  [[nodiscard]] const optim::Problem* problem() const override { return &problem_; }
  [[nodiscard]] std::vector<double> durations(const double* x) const override { return std::vector<double>(n_, x[0]); }
  [[nodiscard]] trajectory::Trajectory build(const double* x) const override {
    const auto d = durations(x);
    return inner_.build(d.data());
  }

 private:
  scheme::Spline353 inner_;
  std::size_t n_;
  optim::FunctionProblem<std::function<double(const double*)>> problem_;
};

const bool kRegistered = [] {
  optim::add_optimizer(
      {"random", "Random search", [](const optim::Settings& s) { return std::make_unique<RandomSearch>(s); }});
  scheme::add_scheme({"uniform353", "uniform 3-5-3", "3-5-3 with equal segment durations", false, false, false,
                      [](scheme::Input in) { return std::make_unique<Uniform353>(in); }});
  return true;
}();

fs::path temp(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("armtraj_registry_" + std::to_string(::getpid())) / name;
  fs::create_directories(p.parent_path());
  return p;
}
}  // namespace

TEST(Registry, AFourthOptimizerPlansTheTask) {
  ASSERT_TRUE(kRegistered);
  auto t = plan::paper_task();
  t.optimizers = {"gkso", "random"};
  const auto out = plan::run_plan(t);
  ASSERT_EQ(out.results.size(), 2u);
  EXPECT_EQ(out.results[1].optimizer, "random");
  EXPECT_TRUE(out.results[1].within_limits);
  EXPECT_GE(out.results[1].total_time, out.results[1].optimum_lower) << "certificate applies to every optimizer";
  EXPECT_EQ(optim::optimizer_list(), "gkso, pso, ipso or random");
}

TEST(Registry, AFourthOptimizerAppearsInTheExperimentReport) {
  auto t = plan::paper_task();
  t.optimizers = {"gkso", "pso", "ipso", "random"};
  experiment::Options o;
  o.seeds = 1;
  o.plots = false;
  const auto out = temp("experiment");
  const auto recs = io::run_experiment(t, o, out.string());
  std::size_t mine = 0;
  for (const auto& r : recs) mine += r.algorithm == "random";
  EXPECT_GT(mine, 0u);
  const auto report = test::slurp(out / "report.md");
  EXPECT_NE(report.find("Random search ours"), std::string::npos);
  EXPECT_NE(test::slurp(out / "table5_final_times.csv").find(",random,joint6,"), std::string::npos);
  EXPECT_NE(report.find("uniform 3-5-3 (`uniform353`)"), std::string::npos) << "the scheme registered here too";
}

TEST(Registry, ANewSchemeIsAMethodOfThePlanner) {
  auto t = plan::paper_task();
  t.method = "uniform353";
  t.optimizers = {"gkso"};
  const auto out = plan::run_plan(t);
  const auto& r = out.results.front();
  EXPECT_EQ(r.method, "uniform353");
  EXPECT_TRUE(r.within_limits);
  for (std::size_t k = 1; k < r.joints[0].segment_times.size(); ++k)
    EXPECT_EQ(r.joints[0].segment_times[k], r.joints[0].segment_times[0]);
  EXPECT_TRUE(std::isnan(r.optimum)) << "not certifiable";
  auto s = plan::paper_task();
  s.optimizers = {"gkso"};
  EXPECT_GE(r.total_time, plan::run_plan(s).results.front().optimum_lower) << "a subfamily of 3-5-3";
}

// Robustness class 17: an entry found before others are added stays valid (the registries used to be vectors that
// reallocate on growth, so a pointer from find_scheme / find_optimizer dangled; ASan reported the read).
TEST(Registry, EntriesFoundStayValidWhileTheRegistriesGrow) {
  // In a child process (a death test), so that the 64 extra entries do not reach the other tests of this binary.
  EXPECT_EXIT(
      {
        const scheme::Entry* spline = scheme::find_scheme("spline353");
        const optim::OptimizerInfo* gkso = optim::find_optimizer("gkso");
        const auto make_scheme = [](scheme::Input in) { return std::make_unique<Uniform353>(in); };
        const auto make_opt = [](const optim::Settings& s) { return std::make_unique<RandomSearch>(s); };
        for (int i = 0; i < 64; ++i) {
          scheme::add_scheme({fmt::format("grow{}", i), "", "", false, false, false, make_scheme});
          optim::add_optimizer({fmt::format("grow{}", i), "", make_opt});
        }
        const bool ok = spline && gkso && spline->name == "spline353" && spline == scheme::find_scheme("spline353") &&
                        gkso->name == "gkso" && gkso == optim::find_optimizer("gkso");
        std::exit(ok ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(Registry, RejectsDuplicateAndMalformedNames) {
  const auto make = [](const optim::Settings& s) { return std::make_unique<RandomSearch>(s); };
  EXPECT_THROW(optim::add_optimizer({"gkso", "", make}), std::invalid_argument);
  EXPECT_THROW(optim::add_optimizer({"Bad Name", "", make}), std::invalid_argument);
  EXPECT_THROW(optim::add_optimizer({"noname", "", nullptr}), std::invalid_argument);
  EXPECT_THROW(scheme::add_scheme({"spline353", "", "", false, false, false, nullptr}), std::invalid_argument);
  EXPECT_EQ(scheme::find_scheme("nope"), nullptr);
  auto t = plan::paper_task();
  t.method = "nope";
  try {
    t.validate();
    FAIL() << "an unknown method must be an input error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("method: value 'nope' is not a method, expected spline353, smooth, bspline"),
              std::string::npos)
        << e.what();
  }
}
