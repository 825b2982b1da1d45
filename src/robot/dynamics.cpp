#include "armtraj/robot/dynamics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <boost/numeric/interval.hpp>

namespace armtraj::robot {

namespace {
/// Interval arithmetic without switching the rounding mode (deterministic and fast); torque_bounds widens the result
/// by far more than the rounding of the few hundred operations (docs/method.md §16.4).
namespace bi = boost::numeric::interval_lib;
using Interval = boost::numeric::interval<
    double, bi::policies<bi::save_state_nothing<bi::rounded_transc_exact<double>>, bi::checking_base<double>>>;

template <class S>
struct V3 {
  S x, y, z;
};
template <class S>
V3<S> operator+(const V3<S>& a, const V3<S>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class S>
V3<S> cross(const Eigen::Vector3d& a, const V3<S>& b) {
  return {a.y() * b.z - a.z() * b.y, a.z() * b.x - a.x() * b.z, a.x() * b.y - a.y() * b.x};
}
template <class S>
V3<S> cross(const V3<S>& a, const Eigen::Vector3d& b) {
  return {a.y * b.z() - a.z * b.y(), a.z * b.x() - a.x * b.z(), a.x * b.y() - a.y * b.x()};
}
template <class S>
V3<S> times(const Eigen::Matrix3d& R, const V3<S>& v) {
  return {R(0, 0) * v.x + R(0, 1) * v.y + R(0, 2) * v.z, R(1, 0) * v.x + R(1, 1) * v.y + R(1, 2) * v.z,
          R(2, 0) * v.x + R(2, 1) * v.y + R(2, 2) * v.z};
}
template <class S>
V3<S> times_transposed(const Eigen::Matrix3d& R, const V3<S>& v) {
  return {R(0, 0) * v.x + R(1, 0) * v.y + R(2, 0) * v.z, R(0, 1) * v.x + R(1, 1) * v.y + R(2, 1) * v.z,
          R(0, 2) * v.x + R(1, 2) * v.y + R(2, 2) * v.z};
}
template <class S>
V3<S> scaled(double m, const V3<S>& v) {
  return {m * v.x, m * v.y, m * v.z};
}
template <class S>
V3<S> of(const Eigen::Vector3d& v) {
  return {S(v.x()), S(v.y()), S(v.z())};
}

/// The motion about z by an angle with cosine c and sine s: child → parent (rz) and parent → child (rz_t).
template <class S>
V3<S> rz(const S& c, const S& s, const V3<S>& v) {
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}
template <class S>
V3<S> rz_t(const S& c, const S& s, const V3<S>& v) {
  return {c * v.x + s * v.y, c * v.y - s * v.x, v.z};
}

double sign_of(double v) {
  return static_cast<double>((v > 0) - (v < 0));
}
Interval sign_of(const Interval& v) {
  if (v.lower() > 0) return Interval(1.0);
  if (v.upper() < 0) return Interval(-1.0);
  return Interval(v.lower() < 0 ? -1.0 : 0.0, v.upper() > 0 ? 1.0 : 0.0);
}
double cos_of(double v) {
  return std::cos(v);
}
double sin_of(double v) {
  return std::sin(v);
}
Interval cos_of(const Interval& v) {
  return boost::numeric::cos(v);
}
Interval sin_of(const Interval& v) {
  return boost::numeric::sin(v);
}

/// Per-joint scratch space on the stack for up to kStackJoints joints, on the heap beyond.
template <class T>
class Scratch {
 public:
  explicit Scratch(std::size_t n) {
    if (n > kStackJoints) heap_.resize(n);
    data_ = n > kStackJoints ? heap_.data() : stack_.data();
  }
  T& operator[](std::size_t i) { return data_[i]; }

 private:
  std::array<T, kStackJoints> stack_{};
  std::vector<T> heap_;
  T* data_;
};

Eigen::Vector3d finite_or_throw(const Eigen::Vector3d& g) {
  if (!g.allFinite()) throw std::invalid_argument("gravity: not finite, expected a vector [m/s^2]");
  return g;
}
}  // namespace

Dynamics::Dynamics(const Kinematics& kin, const Eigen::Vector3d& gravity, const Inertial& payload)
    : gravity_(finite_or_throw(gravity)) {
  payload.validate("payload");
  const Robot& r = kin.robot();
  for (std::size_t i = 0; i < r.dof(); ++i) {
    const auto& j = r.joints[i];
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = kin.turn(i);
    Inertial in = j.inertial.moved(turn);
    if (i + 1 == r.dof()) in = in.combined(payload.moved(kin.internal_tool()));
    Link l;
    l.R = kin.link(i).R;
    l.p = kin.link(i).p;
    l.prismatic = kin.link(i).prismatic;
    l.mass = in.mass;
    l.com = in.com;
    l.h = in.mass * in.com;
    l.inertia = in.inertia;
    l.inertia_o =
        in.inertia + in.mass * (in.com.squaredNorm() * Eigen::Matrix3d::Identity() - in.com * in.com.transpose());
    l.armature = j.armature;
    l.viscous = j.viscous;
    l.coulomb = j.coulomb;
    links_.push_back(l);
  }
}

/// Recursive Newton–Euler in the internal frames (joint axis z), eq. 16.1–16.4: velocities and accelerations out
/// from the base (which accelerates at −g, so gravity needs no separate term), forces and moments back in.
template <class S>
void Dynamics::rnea(const S* q, const S* qd, const S* qdd, const Eigen::Vector3d& gravity, bool with_friction,
                    S* tau) const {
  const std::size_t n = links_.size();
  Scratch<S> c(n), s(n);
  Scratch<V3<S>> f(n), m(n), pos(n);  // force, moment about the frame origin, origin in the parent frame
  V3<S> w{S(0.0), S(0.0), S(0.0)}, dw = w, a = of<S>(-gravity);
  for (std::size_t i = 0; i < n; ++i) {
    const Link& L = links_[i];
    c[i] = L.prismatic ? S(1.0) : cos_of(q[i]);
    s[i] = L.prismatic ? S(0.0) : sin_of(q[i]);
    pos[i] = of<S>(L.p);
    if (L.prismatic) pos[i] = pos[i] + scaled(1.0, V3<S>{q[i] * L.R(0, 2), q[i] * L.R(1, 2), q[i] * L.R(2, 2)});
    // a_i = Rᵀ(a + dw × p + w × (w × p)) (+ the prismatic terms), then w and dw of the child.
    const V3<S> ap = a + cross(dw, pos[i]) + cross(w, cross(w, pos[i]));
    a = rz_t(c[i], s[i], times_transposed(L.R, ap));
    const V3<S> w_in = rz_t(c[i], s[i], times_transposed(L.R, w));
    dw = rz_t(c[i], s[i], times_transposed(L.R, dw));
    if (L.prismatic) {
      w = w_in;
      const V3<S> vz{S(0.0), S(0.0), qd[i]};
      a = a + scaled(2.0, cross(w, vz)) + V3<S>{S(0.0), S(0.0), qdd[i]};
    } else {
      w = w_in + V3<S>{S(0.0), S(0.0), qd[i]};
      dw = dw + V3<S>{S(0.0), S(0.0), qdd[i]} + cross(w_in, V3<S>{S(0.0), S(0.0), qd[i]});
    }
    // F = m a + dw × h + w × (w × h); N_o = I_o dw + w × (I_o w) + h × a (about the frame origin).
    f[i] = scaled(L.mass, a) + cross(dw, L.h) + cross(w, cross(w, L.h));
    m[i] = times(L.inertia_o, dw) + cross(w, times(L.inertia_o, w)) + cross(L.h, a);
  }
  for (std::size_t k = n; k-- > 0;) {
    const Link& L = links_[k];
    if (k + 1 < n) {
      const Link& C = links_[k + 1];
      const V3<S> fc = times(C.R, rz(c[k + 1], s[k + 1], f[k + 1]));
      const V3<S> mc = times(C.R, rz(c[k + 1], s[k + 1], m[k + 1]));
      f[k] = f[k] + fc;
      m[k] = m[k] + mc + cross(pos[k + 1], fc);
    }
    S t = L.prismatic ? f[k].z : m[k].z;
    t = t + L.armature * qdd[k];
    if (with_friction) t = t + L.viscous * qd[k] + L.coulomb * sign_of(qd[k]);
    tau[k] = t;
  }
}

void Dynamics::inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) const {
  rnea(q, qd, qdd, gravity_, true, tau);
}

void Dynamics::path_torque(const double* q, const double* qs, const double* qss, double* a, double* b,
                           double* c) const {
  std::array<double, kStackJoints> zero_stack{};
  std::vector<double> zero_heap;
  const double* zero = zero_stack.data();
  if (dof() > kStackJoints) zero_heap.assign(dof(), 0.0), zero = zero_heap.data();
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  rnea(q, zero, qs, none, false, a);  // M q′ (the velocity terms vanish at q̇ = 0)
  rnea(q, qs, qss, none, false, b);   // M q″ + C(q, q′)q′
  rnea(q, zero, zero, gravity_, false, c);
}

Eigen::VectorXd Dynamics::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& qdd) const {
  const auto n = static_cast<Eigen::Index>(dof());
  if (q.size() != n || qd.size() != n || qdd.size() != n)
    throw std::invalid_argument(fmt::format("inverse_dynamics: vectors of {}, {}, {} entries, expected {}", q.size(),
                                            qd.size(), qdd.size(), n));
  Eigen::VectorXd tau(n);
  inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
  return tau;
}

Eigen::VectorXd Dynamics::gravity(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dof()));
  if (q.size() != zero.size()) throw std::invalid_argument("gravity: wrong number of joint values");
  Eigen::VectorXd tau(zero.size());
  rnea(q.data(), zero.data(), zero.data(), gravity_, false, tau.data());
  return tau;
}

Eigen::VectorXd Dynamics::coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dof()));
  if (q.size() != zero.size() || qd.size() != zero.size())
    throw std::invalid_argument("coriolis: wrong number of joint values");
  Eigen::VectorXd tau(zero.size());
  rnea(q.data(), qd.data(), zero.data(), Eigen::Vector3d::Zero(), false, tau.data());
  return tau;
}

Eigen::VectorXd Dynamics::friction(const Eigen::VectorXd& qd) const {
  if (qd.size() != static_cast<Eigen::Index>(dof())) throw std::invalid_argument("friction: wrong number of values");
  Eigen::VectorXd tau(qd.size());
  for (Eigen::Index i = 0; i < qd.size(); ++i) {
    const Link& L = links_[static_cast<std::size_t>(i)];
    tau[i] = L.viscous * qd[i] + L.coulomb * sign_of(qd[i]);
  }
  return tau;
}

/// Composite rigid bodies (eq. 16.5): the bodies from joint i outwards as one body in frame i (mass, first moment,
/// inertia about the origin); column i is the wrench a unit q̈_i needs, carried inwards to every joint j ≤ i.
void Dynamics::mass_matrix(const double* q, Eigen::Ref<Eigen::MatrixXd> M) const {
  const std::size_t n = links_.size();
  if (static_cast<std::size_t>(M.rows()) != n || static_cast<std::size_t>(M.cols()) != n)
    throw std::invalid_argument("mass_matrix: output of the wrong size");
  Scratch<Eigen::Matrix3d> rot(n), io(n);  // parent → child rotation (child coordinates into the parent's)
  Scratch<Eigen::Vector3d> pos(n), h(n);
  Scratch<double> mass(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Link& L = links_[i];
    rot[i] = L.R;
    pos[i] = L.p;
    if (L.prismatic) {
      pos[i] += q[i] * L.R.col(2);
    } else {
      const double c = std::cos(q[i]), s = std::sin(q[i]);
      const Eigen::Vector3d x = rot[i].col(0);
      rot[i].col(0) = c * x + s * rot[i].col(1);
      rot[i].col(1) = c * rot[i].col(1) - s * x;
    }
  }
  for (std::size_t i = n; i-- > 0;) {
    const Link& L = links_[i];
    mass[i] = L.mass;
    h[i] = L.h;
    io[i] = L.inertia_o;
    if (i + 1 < n) {  // the composite of i + 1, moved into frame i
      const Eigen::Vector3d& p = pos[i + 1];
      const Eigen::Vector3d hr = rot[i + 1] * h[i + 1];
      mass[i] += mass[i + 1];
      h[i] += mass[i + 1] * p + hr;
      io[i] += rot[i + 1] * io[i + 1] * rot[i + 1].transpose() +
               mass[i + 1] * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose()) +
               2 * p.dot(hr) * Eigen::Matrix3d::Identity() - p * hr.transpose() - hr * p.transpose();
    }
  }
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d f = links_[i].prismatic ? Eigen::Vector3d(mass[i] * z) : Eigen::Vector3d(z.cross(h[i]));
    Eigen::Vector3d m = links_[i].prismatic ? Eigen::Vector3d(h[i].cross(z)) : Eigen::Vector3d(io[i] * z);
    const auto col = static_cast<Eigen::Index>(i);
    M(col, col) = (links_[i].prismatic ? f.z() : m.z()) + links_[i].armature;
    for (std::size_t j = i; j-- > 0;) {
      f = rot[j + 1] * f;
      m = rot[j + 1] * m + pos[j + 1].cross(f);
      const auto row = static_cast<Eigen::Index>(j);
      M(row, col) = M(col, row) = links_[j].prismatic ? f.z() : m.z();
    }
  }
}

Eigen::MatrixXd Dynamics::mass_matrix(const Eigen::VectorXd& q) const {
  if (q.size() != static_cast<Eigen::Index>(dof())) throw std::invalid_argument("mass_matrix: wrong number of values");
  Eigen::MatrixXd M(q.size(), q.size());
  mass_matrix(q.data(), M);
  return M;
}

void Dynamics::torque_bounds(JointBox q, JointBox qd, JointBox qdd, double* lo, double* hi) const {
  const std::size_t n = dof();
  Scratch<Interval> iq(n), iqd(n), iqdd(n), tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    iq[i] = Interval(q.lo[i], q.hi[i]);
    iqd[i] = Interval(qd.lo[i], qd.hi[i]);
    iqdd[i] = Interval(qdd.lo[i], qdd.hi[i]);
  }
  rnea(&iq[0], &iqd[0], &iqdd[0], gravity_, true, &tau[0]);
  for (std::size_t i = 0; i < n; ++i) {
    const double pad = 1e-9 * std::max({1.0, std::abs(tau[i].lower()), std::abs(tau[i].upper())});
    lo[i] = tau[i].lower() - pad;
    hi[i] = tau[i].upper() + pad;
  }
}

}  // namespace armtraj::robot
