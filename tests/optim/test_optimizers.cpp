// The optimizer interface: classic-function sanity suite, determinism, budgets, invalid settings.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "armtraj/optim/gkso.hpp"
#include "armtraj/optim/pso.hpp"
#include "support.hpp"

using namespace armtraj::optim;

namespace {
enum Fn { Sphere, Rosenbrock, Rastrigin, Ackley };
const char* fn_name(Fn f) {
  return f == Sphere ? "sphere" : f == Rosenbrock ? "rosenbrock" : f == Rastrigin ? "rastrigin" : "ackley";
}
double box_half_width(Fn f) {
  return f == Sphere ? 100 : f == Rosenbrock ? 5 : f == Rastrigin ? 5.12 : 32.768;
}

/// The function with its optimum shifted away from the origin (GKSO's moving stage pulls towards
/// x = 0, which would flatter it on origin-centred functions). Rosenbrock's optimum is at (1, …, 1).
struct Shifted {
  Fn f;
  std::size_t D;
  double operator()(const double* x0) const {
    double x[64];
    for (std::size_t i = 0; i < D; ++i)
      x[i] = x0[i] - (f == Rosenbrock ? 0.0 : 0.37 * box_half_width(f) * std::sin(1.0 + static_cast<double>(i)));
    double s = 0;
    switch (f) {
      case Sphere:
        for (std::size_t i = 0; i < D; ++i) s += x[i] * x[i];
        return s;
      case Rosenbrock:
        for (std::size_t i = 0; i + 1 < D; ++i) s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
        return s;
      case Rastrigin:
        s = 10.0 * static_cast<double>(D);
        for (std::size_t i = 0; i < D; ++i) s += x[i] * x[i] - 10 * std::cos(2 * std::numbers::pi * x[i]);
        return s;
      case Ackley: {
        double a = 0, b = 0;
        for (std::size_t i = 0; i < D; ++i) {
          a += x[i] * x[i];
          b += std::cos(2 * std::numbers::pi * x[i]);
        }
        const double d = static_cast<double>(D);
        return -20 * std::exp(-0.2 * std::sqrt(a / d)) - std::exp(b / d) + 20 + std::exp(1.0);
      }
    }
    return s;
  }
};

struct Case {
  Fn f;
  std::size_t D;
  const char* alg;
  std::size_t iterations;
  double tol;
};

// Stated tolerances (worst of 5 seeds, population 50). 2-D: default settings (50 iterations);
// 10-D and 30-D: 1000 iterations. The paper's basic PSO (w = 0.9 fixed) converges slowly: 2-D only.
const Case kCases[] = {
    {Sphere, 2, "gkso", 50, 1e-8},    {Rosenbrock, 2, "gkso", 50, 1e-3}, {Rastrigin, 2, "gkso", 50, 1e-6},
    {Ackley, 2, "gkso", 50, 1e-6},    {Sphere, 2, "ipso", 50, 1e-4},     {Rosenbrock, 2, "ipso", 50, 1e-2},
    {Rastrigin, 2, "ipso", 50, 1e-3}, {Ackley, 2, "ipso", 50, 1e-2},     {Sphere, 2, "pso", 50, 2.0},
    {Rosenbrock, 2, "pso", 50, 0.1},  {Rastrigin, 2, "pso", 50, 2.0},    {Ackley, 2, "pso", 50, 3.0},
    {Sphere, 10, "gkso", 1000, 1e-8}, {Ackley, 10, "gkso", 1000, 1e-8},  {Rosenbrock, 10, "gkso", 1000, 0.1},
    {Sphere, 10, "ipso", 1000, 1e-8}, {Ackley, 10, "ipso", 1000, 1e-8},  {Sphere, 30, "gkso", 1000, 1e-4},
    {Sphere, 30, "ipso", 1000, 1e-8},
};
}  // namespace

TEST(Optimizers, ClassicFunctionSanitySuite) {
  for (const auto& c : kCases) {
    const double h = box_half_width(c.f);
    FunctionProblem p(Shifted{c.f, c.D}, std::vector<double>(c.D, -h), std::vector<double>(c.D, h));
    double worst = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Settings s;
      s.seed = seed;
      s.iterations = c.iterations;
      worst = std::max(worst, make_optimizer(c.alg, s)->run(p).best_f);
    }
    EXPECT_LE(worst, c.tol) << c.alg << " on " << fn_name(c.f) << " D=" << c.D;
  }
}

TEST(Optimizers, SameSeedBitIdenticalDifferentSeedDifferent) {
  FunctionProblem p(Shifted{Rastrigin, 3}, std::vector<double>(3, -5.12), std::vector<double>(3, 5.12));
  for (const auto& name : optimizer_names()) {
    for (auto init : {Initialisation::Uniform, Initialisation::Chaotic}) {
      Settings s;
      s.seed = 99;
      s.init = init;
      const auto a = make_optimizer(name, s)->run(p), b = make_optimizer(name, s)->run(p);
      EXPECT_EQ(a.best_x, b.best_x) << name;
      EXPECT_EQ(a.best_per_iteration, b.best_per_iteration) << name;
      EXPECT_EQ(a.best_per_evaluation, b.best_per_evaluation) << name;
      EXPECT_EQ(a.evaluations, b.evaluations) << name;
      s.seed = 100;
      const auto c = make_optimizer(name, s)->run(p);
      EXPECT_NE(a.best_per_evaluation, c.best_per_evaluation) << name;
    }
  }
}

TEST(Optimizers, LogIsMonotoneAndCountsEvaluations) {
  FunctionProblem p(Shifted{Ackley, 4}, std::vector<double>(4, -32.768), std::vector<double>(4, 32.768));
  for (const auto& name : optimizer_names()) {
    Settings s;
    const auto r = make_optimizer(name, s)->run(p);
    ASSERT_EQ(r.best_per_iteration.size(), s.iterations);
    ASSERT_EQ(r.best_per_evaluation.size(), r.evaluations);
    for (std::size_t k = 1; k < r.best_per_evaluation.size(); ++k)
      ASSERT_LE(r.best_per_evaluation[k], r.best_per_evaluation[k - 1]);
    EXPECT_EQ(r.best_per_iteration.back(), r.best_f);
    EXPECT_EQ(r.best_per_evaluation.back(), r.best_f);
    EXPECT_EQ((Shifted{Ackley, 4}(r.best_x.data())), r.best_f);
    if (name == "gkso") {
      EXPECT_LE(r.evaluations, s.population * (1 + 4 * s.iterations));
      EXPECT_GT(r.evaluations, s.population * (1 + 2 * s.iterations));
    } else {
      EXPECT_EQ(r.evaluations, s.population * (1 + s.iterations));
    }
  }
}

TEST(Optimizers, EqualBudgetStopsAtTheBudget) {
  FunctionProblem p(Shifted{Sphere, 3}, std::vector<double>(3, -100), std::vector<double>(3, 100));
  for (const auto& name : optimizer_names()) {
    Settings s;
    s.iterations = 1000;
    s.max_evaluations = 3333;
    const auto r = make_optimizer(name, s)->run(p);
    EXPECT_EQ(r.evaluations, 3333u) << name;
    EXPECT_EQ(r.best_per_evaluation.size(), 3333u);
  }
}

TEST(Optimizers, StaysFiniteWhenEveryFitnessIsInfinite) {
  auto f = [](const double* x) { return x[0] > 0.9 ? x[0] + x[1] : std::numeric_limits<double>::infinity(); };
  FunctionProblem p(f, {0, 0}, {1, 1});
  for (const auto& name : optimizer_names()) {
    Settings s;
    const auto r = make_optimizer(name, s)->run(p);
    for (double x : r.best_x) ASSERT_TRUE(std::isfinite(x)) << name;
    EXPECT_TRUE(std::isfinite(r.best_f)) << name;
    EXPECT_GT(r.best_x[0], 0.9);
  }
}

TEST(Optimizers, InvalidSettingsThrowNamingTheSetting) {
  auto msg = [](Settings s) {
    try {
      Gkso g(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Settings s;
  s.population = 1;
  EXPECT_NE(msg(s).find("'population' is 1, expected 2 to 100000"), std::string::npos);
  s = {};
  s.iterations = 0;
  EXPECT_NE(msg(s).find("'iterations' is 0, expected 1 to 1000000"), std::string::npos);
  s = {};
  s.max_evaluations = 10;
  EXPECT_NE(msg(s).find("max_evaluations"), std::string::npos);
  auto f = [](const double* x) { return x[0]; };
  try {
    FunctionProblem p(f, {1.0}, {1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lower 1 >= upper 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FunctionProblem(f, {std::nan("")}, {1.0}), std::invalid_argument);
  EXPECT_THROW((void)make_optimizer("sa", Settings{}), std::invalid_argument);
}

TEST(Gkso, PaperTextVariantIsAValidDifferentAlgorithm) {
  FunctionProblem p(Shifted{Sphere, 2}, std::vector<double>(2, -100), std::vector<double>(2, 100));
  Settings s;
  s.seed = 3;
  GksoOptions paper;
  paper.paper_text = true;
  const auto a = Gkso(s).run(p), b = Gkso(s, paper).run(p);
  EXPECT_NE(a.best_per_evaluation, b.best_per_evaluation);
  EXPECT_LE(b.best_f, 1e-2);  // still converges on a shifted sphere
  GksoOptions bad;
  bad.m = 0;
  EXPECT_THROW(Gkso(s, bad), std::invalid_argument);
}
