#include "armtraj/robot/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace armtraj::robot {

namespace {
constexpr double kPi = std::numbers::pi;

double wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

/// The arm rewritten in Craig's modified form: T = B · Π_i Rx(α_i)Tx(a_i)Rz(θ_i)Tz(d_i) · Tool with θ_i = q_i +
/// offset_i and α_1 = a_1 = d_1 = 0 (1-based). Derived from the joint axes at q = 0, whatever the description (DH or
/// URDF): frame i sits on axis i at the foot of the common normal to axis i+1, x_i along that normal
/// (docs/method.md §1).
struct Canonical {
  double alpha[7]{}, a[7]{}, d[7]{}, offset[7]{};  // 1-based
  Frame base = Frame::Identity(), tool = Frame::Identity();
};

/// Common normal from the line (o1, z1) to (o2, z2): its foot on line 1, its foot on line 2 and its unit direction.
/// For parallel lines the normal through `hint` (a point on line 1) is taken; for coincident lines any perpendicular.
struct Normal {
  Eigen::Vector3d foot1, foot2, x;
};
Normal common_normal(const Eigen::Vector3d& o1, const Eigen::Vector3d& z1, const Eigen::Vector3d& o2,
                     const Eigen::Vector3d& z2, const Eigen::Vector3d& hint, double tol) {
  const Eigen::Vector3d cr = z1.cross(z2);
  Normal n;
  if (cr.norm() > 1e-12) {
    const Eigen::Vector3d w = o1 - o2;
    const double b = z1.dot(z2), d = z1.dot(w), e = z2.dot(w), den = 1 - b * b;
    n.foot1 = o1 + ((b * e - d) / den) * z1;
    n.foot2 = o2 + ((e - b * d) / den) * z2;
  } else {
    n.foot1 = hint;
    n.foot2 = o2 + (hint - o2).dot(z2) * z2;
  }
  const Eigen::Vector3d g = n.foot2 - n.foot1;
  if (g.norm() > tol)
    n.x = g.normalized();
  else
    n.x = cr.norm() > 1e-12 ? Eigen::Vector3d(cr.normalized()) : Eigen::Vector3d(z1.unitOrthogonal());
  return n;
}

Frame frame_of(const Eigen::Vector3d& x, const Eigen::Vector3d& z, const Eigen::Vector3d& o) {
  Frame f = Frame::Identity();
  f.linear().col(0) = x;
  f.linear().col(1) = z.cross(x);
  f.linear().col(2) = z;
  f.translation() = o;
  return f;
}

Canonical canonical(const Kinematics& kin) {
  const auto F = kin.frames(JointVector::Zero(static_cast<Eigen::Index>(kin.dof())));
  const double tol = 1e-12 * kin.length_scale();
  const auto z = [&](int i) -> Eigen::Vector3d { return F[static_cast<std::size_t>(i)].linear().col(2); };
  const auto o = [&](int i) -> Eigen::Vector3d { return F[static_cast<std::size_t>(i)].translation(); };
  Frame D[7];
  Eigen::Vector3d hint = o(1), x_prev = Eigen::Vector3d::Zero();
  for (int i = 1; i <= 5; ++i) {
    const Normal n = common_normal(o(i), z(i), o(i + 1), z(i + 1), hint, tol);
    D[i] = frame_of(n.x, z(i), n.foot1);
    hint = n.foot2;
    x_prev = n.x;
  }
  D[6] = frame_of(x_prev, z(6), hint);
  Canonical c;
  c.base = D[1];
  for (int i = 2; i <= 6; ++i) {
    const Frame M = D[i - 1].inverse() * D[i];  // = Rx(α)Tx(a)Rz(θ)Tz(d) by construction
    const Eigen::Matrix3d& R = M.linear();
    c.alpha[i] = std::atan2(-R(1, 2), R(2, 2));
    c.offset[i] = std::atan2(-R(0, 1), R(0, 0));
    c.a[i] = M.translation().x();
    c.d[i] = -std::sin(c.alpha[i]) * M.translation().y() + std::cos(c.alpha[i]) * M.translation().z();
  }
  c.tool = D[6].inverse() * F.back();
  return c;
}

/// Real roots in (−π, π] of the trigonometric polynomial of degree ≤ 2 given by f, found from the
/// companion matrix of z²·f(z) on the unit circle, then polished by Newton's method on f.
template <class F>
std::vector<double> trig_roots(F&& f, double scale) {
  // Exact coefficients from 5 equispaced samples (no aliasing for degree ≤ 2).
  double s[5];
  for (int k = 0; k < 5; ++k) s[k] = f(2 * kPi * k / 5);
  double e[5]{};  // e0 + e1 cos + e2 sin + e3 cos2 + e4 sin2
  for (int k = 0; k < 5; ++k) {
    const double t = 2 * kPi * k / 5;
    e[0] += s[k] / 5;
    e[1] += 2 * s[k] * std::cos(t) / 5;
    e[2] += 2 * s[k] * std::sin(t) / 5;
    e[3] += 2 * s[k] * std::cos(2 * t) / 5;
    e[4] += 2 * s[k] * std::sin(2 * t) / 5;
  }
  using C = std::complex<double>;
  C coef[5] = {C(e[3], e[4]) / 2.0, C(e[1], e[2]) / 2.0, C(e[0], 0), C(e[1], -e[2]) / 2.0, C(e[3], -e[4]) / 2.0};
  double cmax = 0;
  for (auto& x : coef) cmax = std::max(cmax, std::abs(x));
  std::vector<double> roots;
  if (cmax <= 1e-300) return roots;
  int lo = 0, hi = 4;  // strip symmetric tiny leading/trailing coefficients
  while (hi - lo > 0 && std::abs(coef[hi]) < 1e-13 * cmax && std::abs(coef[lo]) < 1e-13 * cmax) {
    ++lo;
    --hi;
  }
  const int deg = hi - lo;
  if (deg <= 0) return roots;
  Eigen::MatrixXcd M = Eigen::MatrixXcd::Zero(deg, deg);
  for (int i = 0; i < deg; ++i) M(0, i) = -coef[hi - 1 - i] / coef[hi];
  for (int i = 1; i < deg; ++i) M(i, i - 1) = 1.0;
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(M, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const C z = es.eigenvalues()[i];
    if (std::abs(std::abs(z) - 1.0) > 2e-2) continue;
    double t = std::arg(z);
    for (int it = 0; it < 30; ++it) {  // Newton polish with a numeric derivative
      const double h = 1e-7;
      const double v = f(t), dv = (f(t + h) - f(t - h)) / (2 * h);
      if (dv == 0) break;
      const double step = v / dv;
      t -= std::clamp(step, -0.1, 0.1);
      if (std::abs(step) < 1e-15) break;
    }
    if (std::abs(f(t)) > 1e-7 * scale) continue;
    t = wrap(t);
    bool dup = false;
    for (double r : roots) dup |= std::abs(wrap(r - t)) < 1e-9;
    if (!dup) roots.push_back(t);
  }
  return roots;
}

/// Solutions θ of A cos θ + B sin θ = C (two, one, or none).
std::vector<double> solve_acbs(double A, double B, double C) {
  const double R = std::hypot(A, B);
  if (R < 1e-300) return {};
  const double x = C / R;
  if (x > 1 + 1e-9 || x < -1 - 1e-9) return {};
  const double phi = std::atan2(B, A), dlt = std::acos(std::clamp(x, -1.0, 1.0));
  if (dlt < 1e-12) return {wrap(phi)};
  return {wrap(phi + dlt), wrap(phi - dlt)};
}

Eigen::Matrix3d Rx(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d Rz(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d rot_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& Rt) {
  const Eigen::AngleAxisd aa(Rt * R.transpose());
  return aa.axis() * aa.angle();
}

/// The representative q + 2πk of a rotating joint's value inside its range closest to `ref` (the value closest to
/// `ref` when no representative is inside).
double nearest_twin(const Joint& j, double q, double ref) {
  if (!j.rotates()) return q;
  const double k0 = std::round((ref - q) / (2 * kPi));
  double best = q + 2 * kPi * k0, best_cost = 1e300;
  for (int dk = -3; dk <= 3; ++dk) {
    const double c = q + 2 * kPi * (k0 + dk);
    const bool inside = c >= j.lower - 1e-12 && c <= j.upper + 1e-12;
    const double cost = (inside ? 0.0 : 1e6) + std::abs(c - ref);
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  return best;
}

/// Shift every rotating joint's value by a multiple of 2π into its range, nearest to `ref`.
void fit_into_range(const Robot& r, JointVector& q, const JointVector& ref) {
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = nearest_twin(r.joints[static_cast<std::size_t>(i)], q[i], ref[i]);
}

/// Distance between two configurations with rotating joints compared modulo 2π.
double twin_distance(const Robot& r, const JointVector& a, const JointVector& b) {
  double d = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    d = std::max(d,
                 r.joints[static_cast<std::size_t>(i)].rotates() ? std::abs(wrap(a[i] - b[i])) : std::abs(a[i] - b[i]));
  return d;
}

/// Appends `q` unless a solution equal to it modulo 2π is already there.
void add_distinct(const Kinematics& kin, std::vector<IkSolution>& out, JointVector q, const JointVector& ref) {
  fit_into_range(kin.robot(), q, ref);
  for (const auto& s : out)
    if (twin_distance(kin.robot(), s.q, q) < 1e-7) return;
  out.push_back({q, kin.within_limits(q)});
}
}  // namespace

namespace {
/// The Craig parameters when the arm is 6R with a spherical wrist (a4 = a5 = d5 = 0, axes 4–6 not parallel).
std::optional<Canonical> spherical_wrist(const Kinematics& kin) {
  const Robot& r = kin.robot();
  if (r.dof() != 6) return std::nullopt;
  for (const auto& j : r.joints)
    if (!j.rotates()) return std::nullopt;
  const Canonical c = canonical(kin);
  const double tol = 1e-9 * kin.length_scale();
  if (std::abs(c.a[5]) < tol && std::abs(c.a[6]) < tol && std::abs(c.d[5]) < tol &&
      std::abs(std::sin(c.alpha[5]) * std::sin(c.alpha[6])) > 1e-9)
    return c;
  return std::nullopt;
}
}  // namespace

bool has_spherical_wrist(const Kinematics& kin) {
  return spherical_wrist(kin).has_value();
}

std::pair<double, double> pose_error(const Kinematics& kin, const JointVector& q, const Frame& target) {
  const Frame T = kin.forward(q);
  const double dp = (T.translation() - target.translation()).norm();
  const double dr = Eigen::AngleAxisd(T.linear() * target.linear().transpose()).angle();
  return {dp, std::abs(dr)};
}

std::vector<IkSolution> analytic_ik(const Kinematics& kin, const Frame& target) {
  const auto wrist = spherical_wrist(kin);  // the Craig parameters, derived once
  if (!wrist)
    throw std::invalid_argument(
        "analytic IK needs a 6R arm with a spherical wrist (a4 = a5 = d5 = 0 in modified form)");
  const Canonical& c = *wrist;
  const double L = kin.length_scale();
  const JointVector zero = JointVector::Zero(6);
  const Frame T06 = c.base.inverse() * target * c.tool.inverse();
  const Eigen::Vector3d p = T06.translation() - c.d[6] * T06.linear().col(2);  // wrist centre

  // Pieper (Craig §4.7) with α1≡alpha[2], a1≡a[2], α2≡alpha[3], a2≡a[3], α3≡alpha[4], a3≡a[4].
  const double sa1 = std::sin(c.alpha[2]), ca1 = std::cos(c.alpha[2]), a1 = c.a[2];
  const double sa2 = std::sin(c.alpha[3]), ca2 = std::cos(c.alpha[3]), a2 = c.a[3];
  const double sa3 = std::sin(c.alpha[4]), ca3 = std::cos(c.alpha[4]), a3 = c.a[4];
  const double d2 = c.d[2], d3 = c.d[3], d4 = c.d[4], d1 = c.d[1];
  auto fvec = [&](double t3) {
    const double c3 = std::cos(t3), s3 = std::sin(t3);
    const Eigen::Vector3d w(c3 * a3 + s3 * sa3 * d4, s3 * a3 - c3 * sa3 * d4, ca3 * d4 + d3);
    return Eigen::Vector3d(a2 + w.x(), ca2 * w.y() - sa2 * w.z(), sa2 * w.y() + ca2 * w.z());
  };
  const double r = p.x() * p.x() + p.y() * p.y() + (p.z() - d1) * (p.z() - d1);
  const double zp = p.z() - d1;
  const bool a1_zero = std::abs(a1) < 1e-9 * L, sa1_zero = std::abs(sa1) < 1e-12;
  if (a1_zero && sa1_zero) throw std::invalid_argument("analytic IK: joints 1 and 2 are coaxial; use numeric IK");

  auto E = [&](double t3) {
    const Eigen::Vector3d f = fvec(t3);
    const double F3 = f.z() + d2;
    const double k3 = f.x() * f.x() + f.y() * f.y() + F3 * F3 + a1 * a1, k4 = ca1 * F3;
    if (a1_zero) return (k3 - r) / (L * L);
    if (sa1_zero) return (k4 - zp) / L;
    const double u = r - k3, v = zp - k4;
    return (sa1 * sa1 * u * u + 4 * a1 * a1 * v * v - 4 * a1 * a1 * sa1 * sa1 * (f.x() * f.x() + f.y() * f.y())) /
           (L * L * L * L);
  };

  std::vector<IkSolution> out;
  for (double t3 : trig_roots(E, 1.0)) {
    const Eigen::Vector3d f = fvec(t3);
    const double F3 = f.z() + d2, k3 = f.squaredNorm() + 2 * d2 * f.z() + d2 * d2 + a1 * a1, k4 = ca1 * F3;
    std::vector<double> t2s;
    if (a1_zero) {
      t2s = solve_acbs(sa1 * f.y(), sa1 * f.x(), zp - k4);
    } else if (sa1_zero) {
      t2s = solve_acbs(2 * a1 * f.x(), -2 * a1 * f.y(), r - k3);
    } else {
      const double R = (r - k3) / (2 * a1), Z = (zp - k4) / sa1, n = f.x() * f.x() + f.y() * f.y();
      if (n < 1e-300) continue;
      t2s = {std::atan2((-f.y() * R + f.x() * Z) / n, (f.x() * R + f.y() * Z) / n)};
    }
    for (double t2 : t2s) {
      const double c2 = std::cos(t2), s2 = std::sin(t2);
      const Eigen::Vector3d F(f.x(), f.y(), F3);
      const Eigen::Vector3d R2F(c2 * F.x() - s2 * F.y(), s2 * F.x() + c2 * F.y(), F.z());
      const Eigen::Vector3d g(a1 + R2F.x(), ca1 * R2F.y() - sa1 * R2F.z(), sa1 * R2F.y() + ca1 * R2F.z());
      const double t1 =
          std::hypot(g.x(), g.y()) < 1e-12 * L ? 0.0 : std::atan2(p.y(), p.x()) - std::atan2(g.y(), g.x());
      // Wrist: R' = Rx(α4)^T R03^T R06 = Rz(θ4)Rx(α5')Rz(θ5)Rx(α6')Rz(θ6) with α5' = alpha[5], α6' = alpha[6].
      const Eigen::Matrix3d R03 = Rz(t1) * Rx(c.alpha[2]) * Rz(t2) * Rx(c.alpha[3]) * Rz(t3);
      const Eigen::Matrix3d Rp = Rx(c.alpha[4]).transpose() * R03.transpose() * T06.linear();
      const double sa4 = std::sin(c.alpha[5]), ca4 = std::cos(c.alpha[5]), sa5 = std::sin(c.alpha[6]),
                   ca5 = std::cos(c.alpha[6]);
      const Eigen::Vector3d w = Rp.col(2);
      const double c5 = std::clamp((ca4 * ca5 - w.z()) / (sa4 * sa5), -1.0, 1.0);
      const double base5 = std::acos(c5);
      for (double t5 : {base5, -base5}) {
        const double s5 = std::sin(t5);
        const Eigen::Vector2d v(sa5 * s5, -ca4 * sa5 * c5 - sa4 * ca5);
        const double t4 = (v.norm() < 1e-12 || std::hypot(w.x(), w.y()) < 1e-12)
                              ? 0.0
                              : std::atan2(w.y(), w.x()) - std::atan2(v.y(), v.x());
        const Eigen::Matrix3d M = (Rz(t4) * Rx(c.alpha[5]) * Rz(t5) * Rx(c.alpha[6])).transpose() * Rp;
        const double t6 = std::atan2(M(1, 0), M(0, 0));
        const double th[6] = {t1, t2, t3, t4, t5, t6};
        JointVector q(6);
        for (int i = 0; i < 6; ++i) q[i] = wrap(th[i] - c.offset[i + 1]);
        // Newton polish on the full pose (guards the 1e-9 accuracy near degenerate roots).
        for (int it = 0; it < 3; ++it) {
          const Frame T = kin.forward(q);
          Eigen::Matrix<double, 6, 1> e;
          e.head<3>() = target.translation() - T.translation();
          e.tail<3>() = rot_error(T.linear(), target.linear());
          if (e.head<3>().norm() < 2.5e-14 * L && e.tail<3>().norm() < 1e-13) break;
          const Jacobian J = kin.jacobian(q);
          Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(J.leftCols<6>());
          if (lu.rank() < 6) break;
          q += lu.solve(e);
        }
        const auto [ep, er] = pose_error(kin, q, target);
        if (ep > 1e-6 * L || er > 1e-6) continue;
        add_distinct(kin, out, q, zero);
      }
    }
  }
  return out;
}

namespace {
/// One damped-least-squares (Levenberg–Marquardt) descent from q; true when it converged to the target.
bool descend(const Kinematics& kin, const Frame& target, JointVector& q, const NumericIkOptions& opt) {
  const auto n = static_cast<Eigen::Index>(kin.dof());
  const double w = 1.0 / kin.length_scale();  // position error weight [1/m]
  auto residual = [&](const JointVector& x) {
    const Frame T = kin.forward(x);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = w * (target.translation() - T.translation());
    e.tail<3>() = rot_error(T.linear(), target.linear());
    return e;
  };
  double lambda = 1e-3;
  Eigen::Matrix<double, 6, 1> e = residual(q);
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (e.head<3>().norm() / w < opt.position_tol && e.tail<3>().norm() < opt.rotation_tol) break;
    Jacobian J = kin.jacobian(q);
    J.topRows<3>() *= w;
    const Eigen::MatrixXd A = J.transpose() * J + lambda * Eigen::MatrixXd::Identity(n, n);
    const JointVector qn = q + A.ldlt().solve(J.transpose() * e);
    const auto en = residual(qn);
    if (en.squaredNorm() < e.squaredNorm()) {
      q = qn;
      e = en;
      lambda = std::max(lambda / 10, 1e-12);
    } else {
      lambda = std::min(lambda * 10, 1e6);
      if (lambda >= 1e6) break;  // stuck in a local minimum of the residual
    }
  }
  const auto [ep, er] = pose_error(kin, q, target);
  return ep < 1e-9 * kin.length_scale() && er < 1e-10;
}

/// A seeded random configuration inside the ranges ([−π, π] for continuous joints).
JointVector random_configuration(const Robot& rb, std::mt19937_64& rng) {
  JointVector q(static_cast<Eigen::Index>(rb.dof()));
  for (std::size_t i = 0; i < rb.dof(); ++i) {
    const auto [lo, hi] = rb.joints[i].sampling_range();
    q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}
}  // namespace

std::vector<IkSolution> numeric_ik(const Kinematics& kin, const Frame& target, const JointVector& start,
                                   const NumericIkOptions& opt) {
  std::mt19937_64 rng(opt.seed);
  std::vector<IkSolution> out;
  int since_new = 0;
  for (int s = 0; s <= opt.restarts && since_new < opt.patience; ++s) {
    JointVector q = s == 0 ? start : random_configuration(kin.robot(), rng);
    const std::size_t before = out.size();
    if (descend(kin, target, q, opt)) add_distinct(kin, out, q, start);
    since_new = out.size() > before ? 0 : since_new + 1;
  }
  return out;
}

std::vector<IkSolution> inverse_kinematics(const Kinematics& kin, const Frame& target, const JointVector& near,
                                           const NumericIkOptions& opt) {
  std::vector<IkSolution> sols =
      has_spherical_wrist(kin) ? analytic_ik(kin, target) : numeric_ik(kin, target, near, opt);
  for (auto& s : sols) {
    fit_into_range(kin.robot(), s.q, near);
    s.within_limits = kin.within_limits(s.q);
  }
  std::stable_sort(sols.begin(), sols.end(), [&](const IkSolution& a, const IkSolution& b) {
    if (a.within_limits != b.within_limits) return a.within_limits;
    return (a.q - near).norm() < (b.q - near).norm();
  });
  return sols;
}

std::optional<JointVector> select_solution(const std::vector<IkSolution>& solutions, const JointVector& previous) {
  std::optional<JointVector> best;
  double best_d = 1e300;
  for (const auto& s : solutions) {
    if (!s.within_limits) continue;
    const double d = (s.q - previous).norm();
    if (d < best_d) {
      best_d = d;
      best = s.q;
    }
  }
  return best;
}

}  // namespace armtraj::robot
