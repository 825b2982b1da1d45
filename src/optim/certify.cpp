#include "armtraj/optim/certify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "armtraj/trajectory/multipoint.hpp"
#include "certify_detail.hpp"
#include "detail.hpp"

namespace armtraj::optim {

namespace detail {
std::array<double, 5> hermite_basis(double s, int d) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  switch (d) {
    case 0:
      return {10 * s3 - 15 * s4 + 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5,
              -4 * s3 + 7 * s4 - 3 * s5, 0.5 * s3 - s4 + 0.5 * s5};
    case 1:
      return {30 * s2 - 60 * s3 + 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, s - 4.5 * s2 + 6 * s3 - 2.5 * s4,
              -12 * s2 + 28 * s3 - 15 * s4, 1.5 * s2 - 4 * s3 + 2.5 * s4};
    case 2:
      return {60 * s - 180 * s2 + 120 * s3, -36 * s + 96 * s2 - 60 * s3, 1 - 9 * s + 18 * s2 - 10 * s3,
              -24 * s + 84 * s2 - 60 * s3, 3 * s - 12 * s2 + 10 * s3};
    default:
      return {60 - 360 * s + 360 * s2, -36 + 192 * s - 180 * s2, -9 + 36 * s - 30 * s2, -24 + 168 * s - 180 * s2,
              3 - 24 * s + 30 * s2};
  }
}

double cell_knapsack_bound(std::size_t D, const double* lo_box, const double* hi_box, const double* c, const double* gl,
                           const double* gh, double beta) {
  double best = std::numeric_limits<double>::infinity();
  const unsigned cells = 1u << D;
  for (unsigned cell = 0; cell < cells; ++cell) {
    double lo[8], hi[8], sl[8], sum = 0, lhs = 0;
    for (std::size_t k = 0; k < D; ++k) {
      const bool upper_half = (cell >> k) & 1u;
      lo[k] = upper_half ? c[k] : lo_box[k];
      hi[k] = upper_half ? hi_box[k] : c[k];
      sl[k] = upper_half ? gl[k] : gh[k];
      sum += lo[k];
      lhs += sl[k] * (lo[k] - c[k]);
    }
    if (sum >= best) continue;
    double excess = lhs - beta;
    if (excess > 0) {
      // raise the coordinates with the most negative slopes first (insertion sort of ≤ 8 indices)
      std::size_t order[8];
      for (std::size_t k = 0; k < D; ++k) order[k] = k;
      for (std::size_t i1 = 1; i1 < D; ++i1)
        for (std::size_t i2 = i1; i2 > 0 && sl[order[i2]] < sl[order[i2 - 1]]; --i2)
          std::swap(order[i2], order[i2 - 1]);
      for (std::size_t oi = 0; oi < D && excess > 0; ++oi) {
        const std::size_t k = order[oi];
        if (sl[k] >= 0) break;
        const double step = std::min(hi[k] - lo[k], excess / -sl[k]);
        sum += step;
        excess += sl[k] * step;
      }
      if (excess > 1e-15 * (1 + std::abs(beta))) continue;  // cell infeasible
    }
    best = std::min(best, sum);
  }
  return best;
}

}  // namespace detail

const char* to_string(Certificate::Status s) {
  return util::name_of(s);
}

namespace {

struct Interval {
  double lo, hi;
};

/// x^e for a small integer e (|e| ≤ 4) by multiplication.
double ipow1(double x, int e) {
  const int m = e < 0 ? -e : e;
  double r = 1;
  for (int i = 0; i < m; ++i) r *= x;
  return e < 0 ? 1 / r : r;
}

Interval ipow(double l, double u, int e) {
  if (e == 0) return {1, 1};
  const double a = ipow1(l, e), b = ipow1(u, e);
  return e > 0 ? Interval{a, b} : Interval{b, a};
}

/// Per joint data of the quintic and its neighbours.
struct JointData {
  double q1, d1, d2, d3;  // q at quintic start; Δ of first cubic, quintic, last cubic
  trajectory::JointLimits lim;
  bool has_c1, has_c3;
};

using Box = detail::SearchBox;

class Solver {
 public:
  Solver(const trajectory::TimeObjective& obj, const CertifyOptions& opt) : obj_(obj), opt_(opt) {
    n_ = obj.waypoints();
    dim_ = obj.dimension();
    has_c1_ = n_ >= 3;
    has_c3_ = n_ == 4;
    iT_ = has_c1_ ? 1 : 0;
    for (std::size_t j = 0; j < obj.joints(); ++j) {
      const double* q = obj.joint_waypoints(j);
      JointData jd{};
      jd.lim = obj.limits()[j];
      jd.has_c1 = has_c1_;
      jd.has_c3 = has_c3_;
      if (n_ == 2) {
        jd.q1 = q[0];
        jd.d2 = q[1] - q[0];
      }
      if (n_ == 3) {
        jd.q1 = q[1];
        jd.d1 = q[1] - q[0];
        jd.d2 = q[2] - q[1];
      }
      if (n_ == 4) {
        jd.q1 = q[1];
        jd.d1 = q[1] - q[0];
        jd.d2 = q[2] - q[1];
        jd.d3 = q[3] - q[2];
      }
      joints_.push_back(jd);
    }
  }

  /// True when box b is proven infeasible; otherwise raises b.lb to the first-order bound.
  bool infeasible(Box& b) const {
    const double m = opt_.rounding_margin;
    const double l1 = has_c1_ ? b.lo[0] : 1, u1 = has_c1_ ? b.hi[0] : 1;
    const double lT = b.lo[iT_], uT = b.hi[iT_];
    const double l3 = has_c3_ ? b.lo[2] : 1, u3 = has_c3_ ? b.hi[2] : 1;
    // End cubics: peaks 3|Δ|/t, 6|Δ|/t², 6|Δ|/t³ decrease in t; violated at the upper end → everywhere.
    for (const auto& j : joints_) {
      auto cubic_bad = [&](double D, double u) {
        D = std::abs(D);
        return 3 * D > j.lim.max_velocity * (1 + m) * u || 6 * D > j.lim.max_acceleration * (1 + m) * u * u ||
               6 * D > j.lim.max_jerk * (1 + m) * u * u * u;
      };
      if (has_c1_ && cubic_bad(j.d1, u1)) return true;
      if (has_c3_ && cubic_bad(j.d3, u3)) return true;
    }
    // Virtual variables (t1, T, t3); absent ones are fixed at 1 (their terms have zero coefficient).
    const double vl[3] = {l1, lT, l3}, vu[3] = {u1, uT, u3};
    std::array<double, 3> c{};
    for (std::size_t k = 0; k < dim_; ++k) c[k] = 0.5 * (b.lo[k] + b.hi[k]);
    const double vc[3] = {has_c1_ ? c[0] : 1, c[iT_], has_c3_ ? c[2] : 1};
    const int vdim[3] = {has_c1_ ? 0 : -1, static_cast<int>(iT_), has_c3_ ? 2 : -1};
    double best_lb = b.lb;
    for (std::size_t jj = 0; jj < joints_.size(); ++jj) {
      const auto& j = joints_[jj];
      const int ord = std::isfinite(j.lim.max_jerk) ? 4 : 3;
      // Per order d and term t: exponents of (t1, T, t3), the monomial's range, its value at the
      // centre and the ranges of its three partial derivatives over the box.
      Interval mono[4][5], grad[4][5][3];
      double cval[4][5];
      for (int d = 0; d < ord; ++d) {
        const int ex[5][3] = {{0, -d, 0}, {-1, 1 - d, 0}, {-2, 2 - d, 0}, {0, 1 - d, -1}, {0, 2 - d, -2}};
        for (int t = 0; t < 5; ++t) {
          Interval v{1, 1};
          double cv = 1;
          for (int k = 0; k < 3; ++k) {
            const Interval f = ipow(vl[k], vu[k], ex[t][k]);
            v = {v.lo * f.lo, v.hi * f.hi};
            cv *= ipow1(vc[k], ex[t][k]);
          }
          mono[d][t] = v;
          cval[d][t] = cv;
          for (int g = 0; g < 3; ++g) {
            if (ex[t][g] == 0 || vdim[g] < 0) {
              grad[d][t][g] = {0, 0};
              continue;
            }
            Interval w{1, 1};
            for (int k = 0; k < 3; ++k) {
              const Interval f = ipow(vl[k], vu[k], ex[t][k] - (k == g ? 1 : 0));
              w = {w.lo * f.lo, w.hi * f.hi};
            }
            const double e = ex[t][g];
            grad[d][t][g] = e > 0 ? Interval{e * w.lo, e * w.hi} : Interval{e * w.hi, e * w.lo};
          }
        }
      }
      const double coef[5] = {j.d2, 3 * j.d1, 6 * j.d1, 3 * j.d3, -6 * j.d3};
      const trajectory::Segment seg = trajectory::multipoint_segment(obj_.joint_waypoints(jj), c.data(), n_, iT_);
      const double T = seg.duration;
      std::array<double, 12> ws{};
      int nw = 0;
      ws[nw++] = 0;
      ws[nw++] = 1;
      nw += trajectory::critical_times(seg, ws.data() + nw);
      for (int i = 2; i < nw; ++i) ws[i] /= T;
      if (seg.c[5] != 0) {
        const double ts = -seg.c[4] / (5 * seg.c[5]);
        if (ts > 0 && ts < T) ws[nw++] = ts / T;
      }
      const double lim_hi[4] = {j.lim.upper, j.lim.max_velocity, j.lim.max_acceleration, j.lim.max_jerk};
      const double lim_lo[4] = {j.lim.lower, -j.lim.max_velocity, -j.lim.max_acceleration, -j.lim.max_jerk};
      const double span = std::isfinite(j.lim.upper - j.lim.lower) ? j.lim.upper - j.lim.lower : 0.0;
      for (int w = 0; w < nw; ++w) {
        for (int d = 0; d < ord; ++d) {
          if (d == 0 && !std::isfinite(j.lim.lower) && !std::isfinite(j.lim.upper)) continue;
          const auto H = detail::hermite_basis(ws[w], d);
          double lo = d == 0 ? j.q1 : 0, hi = lo, gc = lo;
          Interval gr[3] = {{0, 0}, {0, 0}, {0, 0}};
          for (int t = 0; t < 5; ++t) {
            const double a = coef[t] * H[t];
            if (a == 0) continue;
            if (a > 0) {
              lo += a * mono[d][t].lo;
              hi += a * mono[d][t].hi;
            } else {
              lo += a * mono[d][t].hi;
              hi += a * mono[d][t].lo;
            }
            gc += a * cval[d][t];
            for (int g = 0; g < 3; ++g) {
              const Interval& q = grad[d][t][g];
              if (a > 0) {
                gr[g].lo += a * q.lo;
                gr[g].hi += a * q.hi;
              } else {
                gr[g].lo += a * q.hi;
                gr[g].hi += a * q.lo;
              }
            }
          }
          const double slack = d == 0 ? m * span + 1e-12 : m * lim_hi[d];
          if (lo > lim_hi[d] + slack || hi < lim_lo[d] - slack) return true;
          // First-order (mean-value) bound: g(x) ≥ g(c) + Σ_k min(gl_k y_k, gh_k y_k), y = x − c.
          // Upper side g ≤ L and lower side −g ≤ −L_lo each give a lower bound on Σx over the box.
          for (int side = 0; side < 2; ++side) {
            if (side == 0 && hi <= lim_hi[d] + slack) continue;
            if (side == 1 && lo >= lim_lo[d] - slack) continue;
            const double sg = side == 0 ? 1.0 : -1.0;
            const double beta = (side == 0 ? lim_hi[d] + slack : -(lim_lo[d] - slack)) - sg * gc;
            double gl[3], gh[3];
            for (int g = 0; g < 3; ++g) {
              gl[g] = side == 0 ? gr[g].lo : -gr[g].hi;
              gh[g] = side == 0 ? gr[g].hi : -gr[g].lo;
            }
            const double lbc = constrained_lower_bound(b, c, vdim, gl, gh, beta);
            if (!std::isfinite(lbc)) return true;
            best_lb = std::max(best_lb, lbc);
          }
        }
      }
    }
    b.lb = best_lb;
    return false;
  }

  /// The first-order bound of detail::cell_knapsack_bound, with the virtual variables (t1, T, t3)
  /// mapped onto the box dimensions.
  double constrained_lower_bound(const Box& b, const std::array<double, 3>& c, const int* vdim, const double* gl,
                                 const double* gh, double beta) const {
    double l[3] = {0, 0, 0}, h[3] = {0, 0, 0};
    for (int g = 0; g < 3; ++g)
      if (vdim[g] >= 0) {
        l[vdim[g]] = gl[g];
        h[vdim[g]] = gh[g];
      }
    return detail::cell_knapsack_bound(dim_, b.lo.data(), b.hi.data(), c.data(), l, h, beta);
  }

  Certificate run(const std::vector<double>& lower, const std::vector<double>& upper, const std::vector<double>& hint) {
    return detail::branch_and_bound(obj_, lower, upper, opt_, hint, [this](Box& b) { return infeasible(b); });
  }

 private:
  const trajectory::TimeObjective& obj_;
  CertifyOptions opt_;
  std::size_t n_ = 0, dim_ = 0, iT_ = 0;
  bool has_c1_ = false, has_c3_ = false;
  std::vector<JointData> joints_;
};

}  // namespace

Certificate certify_optimum(const trajectory::TimeObjective& obj, const std::vector<double>& lower,
                            const std::vector<double>& upper, const CertifyOptions& opt,
                            const std::vector<double>& hint) {
  if (obj.waypoints() >= 5 && obj.waypoints() <= 9) {
    if (lower.size() != obj.dimension() || upper.size() != obj.dimension())
      throw std::invalid_argument("certify: bounds do not match the objective's dimension");
    for (std::size_t k = 0; k < lower.size(); ++k)
      if (!(lower[k] > 0) || !(upper[k] > lower[k]) || !std::isfinite(upper[k]))
        throw std::invalid_argument("certify: bounds must satisfy 0 < lower < upper < inf");
    return detail::certify_general(obj, lower, upper, opt, hint);
  }
  if (obj.waypoints() < 2 || obj.waypoints() > 4) {
    Certificate c;
    c.status = Certificate::Status::Unsupported;
    return c;
  }
  if (lower.size() != obj.dimension() || upper.size() != obj.dimension())
    throw std::invalid_argument("certify: bounds do not match the objective's dimension");
  for (std::size_t k = 0; k < lower.size(); ++k)
    if (!(lower[k] > 0) || !(upper[k] > lower[k]) || !std::isfinite(upper[k]))
      throw std::invalid_argument("certify: bounds must satisfy 0 < lower < upper < inf");
  if (!(opt.tolerance > 0)) throw std::invalid_argument("certify: tolerance must be > 0");
  Solver s(obj, opt);
  return s.run(lower, upper, hint);
}

}  // namespace armtraj::optim
