#include "armtraj/optim/gkso.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "detail.hpp"

namespace armtraj::optim {

Gkso::Gkso(Settings s, GksoOptions o) : Optimizer(s), opt_(o) {
  if (opt_.paper_text) opt_.beta_max = 1.0;
  if (!(opt_.m > 0)) throw std::invalid_argument(fmt::format("GKSO setting 'm' is {}, expected > 0", opt_.m));
  if (!(opt_.beta_min >= 0 && opt_.beta_min <= opt_.beta_max))
    throw std::invalid_argument(fmt::format(
        "GKSO settings beta_min {} / beta_max {}: expected 0 <= beta_min <= beta_max", opt_.beta_min, opt_.beta_max));
}

Result Gkso::run(const Problem& problem) const {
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
  constexpr double inf = std::numeric_limits<double>::infinity();

  std::vector<double> X = detail::initial_population(problem, st, rng), F(N);
  eval(X.data(), N, F.data());
  std::vector<double> best(D);
  double best_f = inf;
  std::size_t bi = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (F[i] <= best_f) {
      best_f = F[i];
      bi = i;
    }
  std::copy_n(&X[bi * D], D, best.begin());
  res.best_after_initialisation = best_f;

  std::vector<double> C(N * D), FC(N), Xs(N * D);  // candidates, their fitness, stage-start copy
  std::vector<char> evaluated(N);
  auto greedy = [&]() {
    for (std::size_t i = 0; i < N; ++i)
      if (evaluated[i] && FC[i] < F[i]) {
        F[i] = FC[i];
        std::copy_n(&C[i * D], D, &X[i * D]);
      }
  };
  // Evaluate only the candidates flagged in `evaluated`, packed into one batch.
  std::vector<double> packed(N * D), fpacked(N);
  std::vector<std::size_t> idx(N);
  auto evaluate_flagged = [&]() {
    std::size_t n = 0;
    for (std::size_t i = 0; i < N; ++i)
      if (evaluated[i]) {
        std::copy_n(&C[i * D], D, &packed[n * D]);
        idx[n++] = i;
      }
    eval(packed.data(), n, fpacked.data());
    for (std::size_t k = 0; k < n; ++k) FC[idx[k]] = fpacked[k];
  };

  double omega = opt_.omega0;
  const double T = static_cast<double>(st.iterations);
  std::size_t it = 1;
  bool partial = false;
  for (; it <= st.iterations && !eval.exhausted(); ++it) {
    const double tt = static_cast<double>(it) / T;
    omega = 1 - 2 * std::pow(omega, 4);  // eq. 19
    const double p = opt_.paper_text
                         ? 2 * (1 - std::pow(tt, 4) + std::abs(omega) * (std::pow(tt, 4) - std::pow(tt, 3)))
                         : 2 * (1 - std::pow(tt, 0.25)) + std::abs(omega) * (std::pow(tt, 0.25) - std::pow(tt, 3));
    const double beta = opt_.beta_min + (opt_.beta_max - opt_.beta_min) * std::pow(1 - std::pow(tt, 3), 2);  // eq. 23
    const double alpha =
        std::abs(beta * std::sin(3 * std::numbers::pi / 2 + std::sin(3 * std::numbers::pi / 2 * beta)));  // eq. 22

    // 1. hunting (eq. 13)
    for (std::size_t i = 0; i < N; ++i) {
      const double r = rng.uniform();
      for (std::size_t d = 0; d < D; ++d)
        C[i * D + d] =
            detail::clamp(X[i * D + d] + (lb[d] + r * (ub[d] - lb[d])) / static_cast<double>(it), lb[d], ub[d]);
      evaluated[i] = 1;
    }
    evaluate_flagged();
    greedy();
    if (eval.exhausted()) {
      partial = true;
      break;
    }

    // 2. moving (eq. 14–16)
    double worst_finite = -inf;
    for (double f : F)
      if (std::isfinite(f)) worst_finite = std::max(worst_finite, f);
    const double stand_in = std::isfinite(worst_finite) ? worst_finite : 1.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double I = std::isfinite(F[i]) ? F[i] : stand_in;
      const double r = rng.uniform();
      const double s = I >= 0 ? opt_.m * std::pow(I, r) : opt_.m * std::pow(-I, r) * std::cos(std::numbers::pi * r);
      bool inside = true;
      for (std::size_t d = 0; d < D; ++d) {
        const double step = (best[d] - X[i * D + d]) * s;
        C[i * D + d] = i == 0 ? step : (step + C[(i - 1) * D + d]) / 2;
        inside = inside && C[i * D + d] >= lb[d] && C[i * D + d] <= ub[d];
      }
      evaluated[i] = inside;
    }
    evaluate_flagged();
    greedy();
    if (eval.exhausted()) {
      partial = true;
      break;
    }

    // 3. foraging (eq. 17)
    for (std::size_t i = 0; i < N; ++i) {
      const double lambda = rng.coin() ? 1.0 : -1.0;
      for (std::size_t d = 0; d < D; ++d) {
        const double diff = best[d] - X[i * D + d];
        C[i * D + d] = detail::clamp(best[d] + rng.uniform() * diff + lambda * p * p * diff, lb[d], ub[d]);
      }
      evaluated[i] = 1;
    }
    evaluate_flagged();
    greedy();
    if (eval.exhausted()) {
      partial = true;
      break;
    }

    // 4. self-protection (eq. 20–27), on the stage-3 candidates
    Xs = X;
    for (std::size_t i = 0; i < N; ++i) {
      evaluated[i] = 0;
      if (!rng.coin()) continue;
      const std::size_t k = rng.index(N);
      const double f1 = rng.uniform(-1, 1), f2 = rng.uniform(-1, 1);
      const double ro = alpha * (2 * rng.uniform() - 1);
      const bool L1 = rng.coin();
      const double u1 = L1 ? 2 * rng.uniform() : 1.0;
      const double u2 = L1 ? rng.uniform() : 1.0;
      const double u3 = L1 ? rng.uniform() : 1.0;
      const bool L2 = rng.coin();
      const std::size_t r1 = rng.index(N), r2 = rng.index(N);
      for (std::size_t d = 0; d < D; ++d) {
        const double xk = rng.uniform(lb[d], ub[d]);
        const double xp = L2 ? xk : Xs[k * D + d];
        const double p1 = rng.uniform(lb[d], ub[d]), p2 = rng.uniform(lb[d], ub[d]);
        const double base = u1 < 0.5 ? C[i * D + d] : best[d];
        const double x = base + f1 * (u1 * best[d] - u2 * xp) +
                         f2 * ro * (u3 * (p2 - p1) + u2 * (Xs[r1 * D + d] - Xs[r2 * D + d])) / 2;
        C[i * D + d] = detail::clamp(x, lb[d], ub[d]);
      }
      evaluated[i] = 1;
    }
    evaluate_flagged();
    greedy();

    for (std::size_t i = 0; i < N; ++i)
      if (F[i] < best_f) {
        best_f = F[i];
        std::copy_n(&X[i * D], D, best.begin());
      }
    res.best_per_iteration.push_back(best_f);
    res.evaluations_per_iteration.push_back(res.evaluations);
  }
  // A stage cut short by the budget still counts: fold its accepted candidates into the best.
  for (std::size_t i = 0; i < N; ++i)
    if (F[i] < best_f) {
      best_f = F[i];
      std::copy_n(&X[i * D], D, best.begin());
    }
  if (partial) {
    res.best_per_iteration.push_back(best_f);
    res.evaluations_per_iteration.push_back(res.evaluations);
  }
  res.iterations = res.best_per_iteration.size();
  res.best_x = best;
  res.best_f = best_f;
  res.wall_ms = clock.ms();
  return res;
}

}  // namespace armtraj::optim
