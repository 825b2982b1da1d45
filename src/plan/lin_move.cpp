#include "armtraj/plan/lin_move.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "armtraj/error.hpp"
#include "armtraj/trajectory/scurve.hpp"

namespace armtraj::plan {

void TcpLimits::validate() const {
  const std::pair<const char*, double> fields[] = {{"velocity", velocity},
                                                   {"acceleration", acceleration},
                                                   {"jerk", jerk},
                                                   {"angular_velocity", angular_velocity},
                                                   {"angular_acceleration", angular_acceleration},
                                                   {"angular_jerk", angular_jerk}};
  for (const auto& [name, v] : fields)
    if (!(std::isfinite(v) && v > 0))
      throw InputError(fmt::format("tcp_limits.{}: value {}, expected a finite number > 0", name, v),
                       std::string("tcp_limits.") + name);
}

namespace {
using robot::Frame;
using robot::JointVector;
constexpr int kPathSamples = 100;         // path samples for the derivative bounds
constexpr double kSingular = 1e-4;        // smallest |det J| relative to the arm's length scale³ that is not singular
constexpr double kDerivativeSlack = 1.1;  // bounds between path samples
constexpr double kPlanned = 0.99;         // TCP limits planned at this share (room for the certificate, §15.3)

/// The line: X(s) = (p0 + s·Δp, R0·exp(s·θ·u)), s ∈ [0, 1]; its twist X′ = (Δp, R0·u·θ) is constant.
struct Line {
  Eigen::Vector3d p0, dp;
  Eigen::Matrix3d R0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the start frame
  double angle = 0;
  Line(const Frame& a, const Frame& b) : p0(a.translation()), dp(b.translation() - a.translation()), R0(a.linear()) {
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(R0.transpose() * b.linear()));
    angle = aa.angle();
    if (angle > 1e-15) axis = aa.axis();
  }
  [[nodiscard]] Frame at(double s) const {
    Frame f = Frame::Identity();
    f.translation() = p0 + s * dp;
    f.linear() = R0 * Eigen::AngleAxisd(s * angle, axis).toRotationMatrix();
    return f;
  }
  [[nodiscard]] Eigen::Matrix<double, 6, 1> twist() const {
    Eigen::Matrix<double, 6, 1> t;
    t << dp, R0 * axis * angle;
    return t;
  }
};

/// Pose error (position; rotation vector) of FK(q) from `f`, in the base frame.
Eigen::Matrix<double, 6, 1> pose_residual(const Frame& f, const Frame& x) {
  Eigen::Matrix<double, 6, 1> e;
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(f.linear() * x.linear().transpose()));
  e << f.translation() - x.translation(), aa.axis() * aa.angle();
  return e;
}

/// J⁺ (square: J⁻¹; redundant: the minimum-norm right inverse) applied to b.
JointVector solve(const robot::Jacobian& J, const Eigen::Matrix<double, 6, 1>& b) {
  if (J.cols() == 6) return J.partialPivLu().solve(b);
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  return J.transpose() * JJt.partialPivLu().solve(b);
}

/// The path's joint state at s: q(s), q′(s), q″(s).
struct PathPoint {
  JointVector q, d1, d2;
};

class Follower {
 public:
  Follower(const robot::Kinematics& kin, const Line& line, const std::string& field)
      : kin_(kin), line_(line), field_(field) {}

  /// Newton from `guess` to the configuration on the path at s, with its derivatives; throws InputError when it
  /// does not converge, is singular or leaves a range.
  PathPoint at(double s, const JointVector& guess) const {
    const Frame target = line_.at(s);
    JointVector q = guess;
    const double tol = 1e-13 * std::max(1.0, kin_.length_scale());
    bool done = false;
    for (int it = 0; it < 50 && !done; ++it) {
      const auto e = pose_residual(target, kin_.forward(q));
      if (e.head<3>().norm() < tol && e.tail<3>().norm() < 1e-13) done = true;
      if (!done) q += solve(kin_.jacobian(q), e);
      if (!q.allFinite()) break;
    }
    if (!done) fail(s, "leaves the arm's reach (no joint configuration follows it)");
    const robot::Jacobian J = kin_.jacobian(q);
    const double scale = kin_.length_scale();
    const double det =
        J.cols() == 6 ? std::abs(J.determinant()) : std::sqrt(std::abs((J * J.transpose()).determinant()));
    if (!(det > kSingular * scale * scale * scale)) fail(s, "passes a singularity (the Jacobian loses rank)");
    if (!kin_.within_limits(q, 1e-12)) fail(s, "takes a joint out of its range");
    PathPoint p{q, solve(J, line_.twist()), {}};
    const double eps = 1e-5;
    const robot::Jacobian dJ = (kin_.jacobian(q + eps * p.d1) - kin_.jacobian(q - eps * p.d1)) / (2 * eps);
    p.d2 = -solve(J, dJ * p.d1);
    return p;
  }

  [[noreturn]] void fail(double s, const char* what) const {
    const Eigen::Vector3d x = line_.at(s).translation();
    throw InputError(fmt::format("{}: lin: the line {} at s = {:.3g} of it (x = [{:.4g}, {:.4g}, {:.4g}] m)", field_,
                                 what, s, x.x(), x.y(), x.z()),
                     field_);
  }

 private:
  const robot::Kinematics& kin_;
  const Line& line_;
  const std::string& field_;
};

/// Path-parameter limits (ṡ, s̈, s⃛ bounds [1/s, 1/s², 1/s³]) that keep the TCP limits and, through the path
/// derivative bounds m1, m2, m3 per joint, every joint limit: |q̇| ≤ m1·ṡ, |q̈| ≤ m2·ṡ² + m1·s̈,
/// |q⃛| ≤ m3·ṡ³ + 3·m2·ṡ·s̈ + m1·s⃛ (eq. 15.2).
std::array<double, 3> path_limits(const Line& line, const JointVector& m1, const JointVector& m2, const JointVector& m3,
                                  const std::vector<trajectory::JointLimits>& L, const TcpLimits& tcp, double slow) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double len = line.dp.norm(), ang = line.angle;
  auto lim = [&](double lin, double rot) {
    double v = kInf;
    if (len > 0) v = std::min(v, kPlanned * lin / len);
    if (ang > 0) v = std::min(v, kPlanned * rot / ang);
    return v;
  };
  double V = lim(tcp.velocity, tcp.angular_velocity), A = lim(tcp.acceleration, tcp.angular_acceleration),
         Jk = lim(tcp.jerk, tcp.angular_jerk);
  for (std::size_t j = 0; j < L.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    if (m1[i] > 0) V = std::min(V, L[j].max_velocity / m1[i]);
    if (m2[i] > 0) V = std::min(V, std::sqrt(0.5 * L[j].max_acceleration / m2[i]));  // half the budget to curvature
    if (m3[i] > 0 && std::isfinite(L[j].max_jerk)) V = std::min(V, std::cbrt(0.25 * L[j].max_jerk / m3[i]));
  }
  V *= slow;
  for (std::size_t j = 0; j < L.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    if (m1[i] > 0) A = std::min(A, (L[j].max_acceleration - m2[i] * V * V) / m1[i]);
    if (m2[i] > 0 && std::isfinite(L[j].max_jerk)) A = std::min(A, 0.25 * L[j].max_jerk / (3 * m2[i] * V));
  }
  A *= slow;
  for (std::size_t j = 0; j < L.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    if (m1[i] > 0 && std::isfinite(L[j].max_jerk))
      Jk = std::min(Jk, (L[j].max_jerk - m3[i] * V * V * V - 3 * m2[i] * V * A) / m1[i]);
  }
  return {V, A, Jk * slow};
}

/// Quintic Hermite pieces through (q, q̇, q̈) of every joint at the knots.
trajectory::Trajectory hermite(const std::vector<double>& t, const std::vector<PathPoint>& path,
                               const std::vector<std::array<double, 3>>& s) {
  const std::size_t nj = static_cast<std::size_t>(path.front().q.size());
  std::vector<trajectory::JointTrack> tracks(nj);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double T = t[k + 1] - t[k];
    if (!(T > 0)) continue;
    for (std::size_t j = 0; j < nj; ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      const auto& a = path[k];
      const auto& b = path[k + 1];
      const double va = a.d1[i] * s[k][1], vb = b.d1[i] * s[k + 1][1];
      const double aa = a.d2[i] * s[k][1] * s[k][1] + a.d1[i] * s[k][2];
      const double ab = b.d2[i] * s[k + 1][1] * s[k + 1][1] + b.d1[i] * s[k + 1][2];
      tracks[j].segments.push_back(trajectory::quintic(a.q[i], b.q[i], va, vb, aa, ab, T));
    }
  }
  return trajectory::Trajectory(std::move(tracks));
}

bool within(const trajectory::Trajectory& traj, const std::vector<trajectory::JointLimits>& L) {
  for (std::size_t j = 0; j < traj.joints(); ++j)
    for (const auto& seg : traj.joint(j).segments)
      if (!trajectory::within_limits(seg, L[j])) return false;
  return true;
}

/// The s-profile's state (s, ṡ, s̈) at the knots: every phase end, each phase cut into pieces ≤ kLinKnot.
void knots_of(const std::vector<trajectory::Segment>& profile, std::vector<double>& t,
              std::vector<std::array<double, 3>>& s) {
  t = {0};
  s = {{0, 0, 0}};
  double t0 = 0;
  for (const auto& seg : profile) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.duration / kLinKnot)));
    for (int i = 1; i <= n; ++i) {
      const double tau = seg.duration * i / n;
      t.push_back(t0 + tau);
      s.push_back({seg.position(tau), seg.velocity(tau), seg.acceleration(tau)});
    }
    t0 += seg.duration;
  }
  s.back() = {1, 0, 0};  // the profile ends at rest on the target (rounding)
}
}  // namespace

LinMove plan_lin(const robot::Kinematics& kin, const std::vector<double>& q0v, const robot::Frame& target,
                 const std::vector<trajectory::JointLimits>& limits, const TcpLimits& tcp, const std::string& field) {
  const JointVector q0 = Eigen::Map<const Eigen::VectorXd>(q0v.data(), static_cast<Eigen::Index>(q0v.size()));
  const Line line(kin.forward(q0), target);
  const Follower follow(kin, line, field);
  LinMove out;
  out.length = line.dp.norm();
  out.angle = line.angle;
  if (kin.dof() < 6) follow.fail(0, "needs six joints or more (a pose has six coordinates)");
  // Path samples: the derivative bounds m1, m2, m3 per joint.
  const auto nj = static_cast<Eigen::Index>(kin.dof());
  JointVector m1 = JointVector::Zero(nj), m2 = JointVector::Zero(nj), m3 = JointVector::Zero(nj);
  std::vector<PathPoint> samples;
  JointVector guess = q0;
  for (int i = 0; i <= kPathSamples; ++i) {
    const double s = static_cast<double>(i) / kPathSamples;
    samples.push_back(follow.at(s, guess));
    const auto& p = samples.back();
    m1 = m1.cwiseMax(p.d1.cwiseAbs());
    m2 = m2.cwiseMax(p.d2.cwiseAbs());
    if (i > 0) m3 = m3.cwiseMax((p.d2 - samples[samples.size() - 2].d2).cwiseAbs() * kPathSamples);
    guess = p.q + p.d1 / kPathSamples;
  }
  m1 *= kDerivativeSlack;
  m2 *= kDerivativeSlack;
  m3 *= kDerivativeSlack;
  if (out.length == 0 && out.angle == 0) {  // no motion: a 1-ns hold
    out.end = q0v;
    std::vector<trajectory::JointTrack> tr(kin.dof());
    for (std::size_t j = 0; j < kin.dof(); ++j) tr[j].segments.push_back(trajectory::cubic(q0v[j], q0v[j], 0, 0, 1e-9));
    out.trajectory = trajectory::Trajectory(std::move(tr));
    return out;
  }
  {
    const double lin = out.length > 0 ? 1 / out.length : std::numeric_limits<double>::infinity();
    const double rot = out.angle > 0 ? 1 / out.angle : std::numeric_limits<double>::infinity();
    out.lower_bound = trajectory::rest_to_rest_time(1, std::min(tcp.velocity * lin, tcp.angular_velocity * rot),
                                                    std::min(tcp.acceleration * lin, tcp.angular_acceleration * rot),
                                                    std::min(tcp.jerk * lin, tcp.angular_jerk * rot));
  }
  double slow = 1;
  for (int attempt = 0; attempt < 12; ++attempt, slow *= 0.9) {
    const auto [V, A, J] = path_limits(line, m1, m2, m3, limits, tcp, slow);
    if (!(V > 0 && A > 0 && J > 0)) continue;
    const double T = trajectory::rest_to_rest_time(1, V, A, J);
    const auto profile = trajectory::rest_to_rest(0, 1, T, V, A, J);
    std::vector<double> t;
    std::vector<std::array<double, 3>> s;
    knots_of(profile, t, s);
    std::vector<PathPoint> path;
    guess = q0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      path.push_back(follow.at(s[k][0], guess));
      if (k + 1 < t.size()) guess = path.back().q + path.back().d1 * (s[k + 1][0] - s[k][0]);
    }
    auto traj = hermite(t, path, s);
    if (!within(traj, limits)) continue;
    out.trajectory = std::move(traj);
    out.knots = t.size() - 1;
    double peak = 0;
    for (const auto& x : s) peak = std::max(peak, x[1]);
    out.peak_speed = peak * out.length;
    out.end.assign(path.back().q.data(), path.back().q.data() + nj);
    return out;
  }
  throw InputError(fmt::format("{}: lin: no timing of the line keeps every joint limit (the joints' limits are too "
                               "tight for this line near a singularity)",
                               field),
                   field);
}

namespace {
/// Bounds of the TCP's linear [m/s²] and angular [rad/s²] acceleration from the joints' speed and acceleration peaks
/// and lever arms ρ_j (R the largest): Σ_j ρ_j·a_j + 2R(Σ_j v_j)² and Σ_j a_j + (Σ_j v_j)² (eq. 15.4).
std::array<double, 2> tcp_acceleration_bound(const robot::Robot& robot, const std::vector<trajectory::Extrema>& peaks) {
  const auto rho = tcp_levers(robot);
  double lever_acc = 0, acc = 0, speed = 0, R = 1;
  for (std::size_t j = 0; j < rho.size(); ++j) {
    R = std::max(R, rho[j]);
    lever_acc += rho[j] * peaks[j].a_abs;
    acc += peaks[j].a_abs;
    speed += peaks[j].v_abs;
  }
  return {lever_acc + 2 * R * speed * speed, acc + speed * speed};
}
}  // namespace

LinDeviation lin_deviation(const robot::Kinematics& kin, const trajectory::Trajectory& traj, const robot::Frame& from,
                           const robot::Frame& to, double resolution, double speed_resolution) {
  const Line line(from, to);
  const double len = line.dp.norm();
  const auto [acc, ang_acc] = tcp_acceleration_bound(kin.robot(), trajectory::exact_peaks(traj));
  // h²/8·Ā ≤ resolution: a distance's excess between samples (eq. 15.5);
  // h/2·Ā ≤ speed_resolution for the speed.
  const double h = std::min(std::sqrt(8 * resolution / std::max({acc, ang_acc, 1e-12})),
                            2 * speed_resolution / std::max(acc, 1e-12));
  LinDeviation d;
  const std::size_t nj = traj.joints();
  JointVector q(static_cast<Eigen::Index>(nj)), qd(q.size());
  double step = 0;  // the largest sample spacing used [s]
  const auto& pieces = traj.joint(0).segments;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double T = pieces[i].duration;
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(T / h)));
    step = std::max(step, T / static_cast<double>(n));
    for (std::size_t m = (i == 0 ? 0 : 1); m <= n; ++m) {  // a piece's start is the previous piece's end
      const double tau = T * static_cast<double>(m) / static_cast<double>(n);
      for (std::size_t j = 0; j < nj; ++j) {
        const auto& seg = traj.joint(j).segments[i];
        q[static_cast<Eigen::Index>(j)] = seg.position(tau);
        qd[static_cast<Eigen::Index>(j)] = seg.velocity(tau);
      }
      const Frame x = kin.forward(q);
      const Eigen::Vector3d r = x.translation() - line.p0;
      // The nearest line point (by position; by the rotation about the slerp axis for a pure reorientation).
      double along = 0;
      if (len > 0) {
        along = std::clamp(r.dot(line.dp) / (len * len), 0.0, 1.0);
      } else if (line.angle > 0) {
        const Eigen::AngleAxisd rel(Eigen::Matrix3d(line.R0.transpose() * x.linear()));
        along = std::clamp(rel.angle() * rel.axis().dot(line.axis) / line.angle, 0.0, 1.0);
      }
      d.sampled_position = std::max(d.sampled_position, (r - along * line.dp).norm());
      const Eigen::AngleAxisd rot(Eigen::Matrix3d(line.at(along).linear().transpose() * x.linear()));
      d.orientation = std::max(d.orientation, std::abs(rot.angle()));
      d.peak_speed = std::max(d.peak_speed, (kin.jacobian(q).topRows<3>() * qd).norm());
      ++d.samples;
    }
  }
  d.position = d.sampled_position + step * step / 8 * acc;
  d.orientation += step * step / 8 * ang_acc;
  d.peak_speed += step / 2 * acc;
  return d;
}

}  // namespace armtraj::plan
