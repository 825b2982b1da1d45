#include "armtraj/optim/pso.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "detail.hpp"

namespace armtraj::optim {

PsoOptions PsoOptions::improved() {
  PsoOptions o;
  o.w_start = 0.9;
  o.w_end = 0.4;
  o.c1_start = 2.5;
  o.c1_end = 0.5;
  o.c2_start = 0.5;
  o.c2_end = 2.5;
  o.nonlinear = true;
  o.label = "ipso";
  return o;
}

Pso::Pso(Settings s, PsoOptions o) : Optimizer(s), opt_(std::move(o)) {
  if (!(opt_.velocity_clamp > 0))
    throw std::invalid_argument(fmt::format("PSO setting 'velocity_clamp' is {}, expected > 0", opt_.velocity_clamp));
}

Result Pso::run(const Problem& problem) const {
  problem.validate();
  detail::Stopwatch clock;
  const Settings& st = settings_;
  const std::size_t N = st.population, D = problem.dimension();
  const auto& lb = problem.lower();
  const auto& ub = problem.upper();
  detail::Rng rng(st.seed);
  Result res;
  res.algorithm = name();
  detail::Evaluator eval(problem, st, res);

  std::vector<double> X = detail::initial_population(problem, st, rng), V(N * D, 0.0), F(N);
  eval(X.data(), N, F.data());
  std::vector<double> P = X, PF = F, G(D);
  double gf = std::numeric_limits<double>::infinity();
  std::size_t gi = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (F[i] < gf) {
      gf = F[i];
      gi = i;
    }
  std::copy_n(&X[gi * D], D, G.begin());
  res.best_after_initialisation = gf;
  std::vector<double> vmax(D);
  for (std::size_t d = 0; d < D; ++d) vmax[d] = opt_.velocity_clamp * (ub[d] - lb[d]);

  const double K = static_cast<double>(st.iterations);
  for (std::size_t it = 1; it <= st.iterations && !eval.exhausted(); ++it) {
    const double frac = static_cast<double>(it - 1) / std::max(1.0, K - 1);
    const double shape = opt_.nonlinear ? std::sin(std::numbers::pi * frac / 2) : frac;
    const double w = opt_.w_start + (opt_.w_end - opt_.w_start) * frac;
    const double c1 = opt_.c1_start + (opt_.c1_end - opt_.c1_start) * shape;
    const double c2 = opt_.c2_start + (opt_.c2_end - opt_.c2_start) * shape;
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t d = 0; d < D; ++d) {
        const std::size_t k = i * D + d;
        double v = w * V[k] + c1 * rng.uniform() * (P[k] - X[k]) + c2 * rng.uniform() * (G[d] - X[k]);
        v = detail::clamp(v, -vmax[d], vmax[d]);
        double x = X[k] + v;
        if (x < lb[d] || x > ub[d]) {
          x = detail::clamp(x, lb[d], ub[d]);
          v = 0;
        }
        X[k] = x;
        V[k] = v;
      }
    eval(X.data(), N, F.data());
    for (std::size_t i = 0; i < N; ++i)
      if (F[i] < PF[i]) {
        PF[i] = F[i];
        std::copy_n(&X[i * D], D, &P[i * D]);
      }
    for (std::size_t i = 0; i < N; ++i)
      if (PF[i] < gf) {
        gf = PF[i];
        std::copy_n(&P[i * D], D, G.begin());
      }
    res.best_per_iteration.push_back(gf);
    res.evaluations_per_iteration.push_back(res.evaluations);
  }
  res.iterations = res.best_per_iteration.size();
  res.best_x = G;
  res.best_f = gf;
  res.wall_ms = clock.ms();
  return res;
}

}  // namespace armtraj::optim
