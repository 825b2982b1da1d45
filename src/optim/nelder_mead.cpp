#include "armtraj/optim/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace armtraj::optim {

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                             const NelderMeadOptions& opt) {
  const std::size_t n = x0.size();
  NelderMeadResult res;
  if (n == 0) {
    res.x = x0;
    res.f = f(x0);
    res.evaluations = 1;
    return res;
  }
  std::vector<std::vector<double>> S(n + 1, x0);
  std::vector<double> F(n + 1);
  for (std::size_t i = 0; i < n; ++i) S[i + 1][i] += opt.initial_step;
  int evals = 0;
  auto eval = [&](const std::vector<double>& x) {
    ++evals;
    const double v = f(x);
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  for (std::size_t i = 0; i <= n; ++i) F[i] = eval(S[i]);
  std::vector<std::size_t> idx(n + 1);
  std::vector<double> c(n), xr(n), xe(n), xc(n);
  while (evals < opt.max_evaluations) {
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return F[a] < F[b]; });
    const std::size_t best = idx[0], worst = idx[n], second = idx[n - 1];
    double size = 0;
    for (std::size_t i = 1; i <= n; ++i)
      for (std::size_t d = 0; d < n; ++d) size = std::max(size, std::abs(S[idx[i]][d] - S[best][d]));
    if (std::isfinite(F[worst]) && F[worst] - F[best] <= opt.f_tolerance && size <= opt.x_tolerance) break;
    if (size <= opt.x_tolerance * 1e-3) break;
    std::fill(c.begin(), c.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t d = 0; d < n; ++d) c[d] += S[idx[i]][d] / static_cast<double>(n);
    for (std::size_t d = 0; d < n; ++d) xr[d] = c[d] + (c[d] - S[worst][d]);
    const double fr = eval(xr);
    if (fr < F[best]) {
      for (std::size_t d = 0; d < n; ++d) xe[d] = c[d] + 2 * (c[d] - S[worst][d]);
      const double fe = eval(xe);
      if (fe < fr) {
        S[worst] = xe;
        F[worst] = fe;
      } else {
        S[worst] = xr;
        F[worst] = fr;
      }
      continue;
    }
    if (fr < F[second]) {
      S[worst] = xr;
      F[worst] = fr;
      continue;
    }
    const bool outside = fr < F[worst];
    for (std::size_t d = 0; d < n; ++d)
      xc[d] = outside ? c[d] + 0.5 * (xr[d] - c[d]) : c[d] + 0.5 * (S[worst][d] - c[d]);
    const double fc = eval(xc);
    if (fc < (outside ? fr : F[worst])) {
      S[worst] = xc;
      F[worst] = fc;
      continue;
    }
    for (std::size_t i = 1; i <= n; ++i) {  // shrink towards the best
      for (std::size_t d = 0; d < n; ++d) S[idx[i]][d] = S[best][d] + 0.5 * (S[idx[i]][d] - S[best][d]);
      F[idx[i]] = eval(S[idx[i]]);
    }
  }
  const std::size_t b = static_cast<std::size_t>(std::min_element(F.begin(), F.end()) - F.begin());
  res.x = S[b];
  res.f = F[b];
  res.evaluations = evals;
  return res;
}

}  // namespace armtraj::optim
