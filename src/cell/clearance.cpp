#include "armtraj/cell/clearance.hpp"

#include <algorithm>
#include <cmath>

#include "armtraj/util/interrupt.hpp"

namespace armtraj::cell {

namespace {
/// The trajectory indexed for the advancement: per joint the segments' start times and exact speed peaks.
class Motion {
 public:
  explicit Motion(const trajectory::Trajectory& traj) : traj_(traj), start_(traj.joints()), peak_(traj.joints()) {
    for (std::size_t j = 0; j < traj.joints(); ++j) {
      double t = 0;
      for (const auto& s : traj.joint(j).segments) {
        start_[j].push_back(t);
        peak_[j].push_back(trajectory::extrema(s).v_abs);
        t += s.duration;
      }
      start_[j].push_back(t);  // the hold after the last segment: at rest
      peak_[j].push_back(0.0);
    }
  }
  [[nodiscard]] double duration() const { return traj_.duration(); }

  /// The positions at t into q.
  void positions(double t, robot::JointVector& q) const {
    for (std::size_t j = 0; j < start_.size(); ++j) {
      const auto& segs = traj_.joint(j).segments;
      const std::size_t k = index(j, t);
      q[static_cast<Eigen::Index>(j)] = k < segs.size() ? segs[k].position(t - start_[j][k])
                                        : segs.empty()  ? 0.0
                                                        : segs.back().position(segs.back().duration);
    }
  }

  /// Σ_j w_j · max |q̇_j| over [a, b]: every segment overlapping the interval counts with its exact peak.
  [[nodiscard]] double speed(const std::vector<double>& w, double a, double b) const {
    double v = 0;
    for (std::size_t j = 0; j < start_.size(); ++j) {
      if (w[j] == 0) continue;
      double peak = 0;
      for (std::size_t k = index(j, a); k < start_[j].size() && (k == index(j, a) || start_[j][k] <= b); ++k)
        peak = std::max(peak, peak_[j][k]);
      v += w[j] * peak;
    }
    return v;
  }

 private:
  /// The segment holding t (the last entry: the hold).
  [[nodiscard]] std::size_t index(std::size_t j, double t) const {
    const auto& s = start_[j];
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    return it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  }
  const trajectory::Trajectory& traj_;
  std::vector<std::vector<double>> start_, peak_;
};

/// What one pair's advancement found.
struct PairResult {
  ClearanceStatus status = ClearanceStatus::Free;
  double certified = std::numeric_limits<double>::infinity();
  double min_distance = std::numeric_limits<double>::infinity();
  double time = 0;
  bool exact = false;  ///< min_distance is an FCL distance (not only a bounding-sphere bound)
};

class Advancer {
 public:
  Advancer(const CollisionModel& model, const Motion& motion, const ClearanceOptions& o, ClearanceReport& report)
      : model_(model),
        motion_(motion),
        o_(o),
        report_(report),
        frames_(model.kinematics().dof() + 2),
        q_(static_cast<Eigen::Index>(model.kinematics().dof())) {}

  /// Conservative advancement of pair p over [0, duration] (docs/method.md §14).
  PairResult run(const Pair& p) {
    PairResult r;
    const double c = o_.clearance;
    const double T = p.held ? std::min(o_.held[1], motion_.duration()) : motion_.duration();
    const double start = p.held ? std::min(o_.held[0], T) : 0.0;
    double best_bound = std::numeric_limits<double>::infinity(), best_bound_t = start;
    for (double t = start;;) {
      const double d = distance(p, t, best_bound, best_bound_t, r);
      if (d < c) {  // a violation at an evaluated instant (within FCL's tolerance): evidence, not a bound
        r.status = d + geometry::kDistanceTolerance <= 0 ? ClearanceStatus::Colliding : ClearanceStatus::TooClose;
        r.min_distance = std::min(r.min_distance, d + geometry::kDistanceTolerance), r.time = t, r.exact = true;
        return r;
      }
      const double target = c + o_.keep * (d - c);
      double v = motion_.speed(p.weight, t, t);
      if (v > 0) v = motion_.speed(p.weight, t, std::min(T, t + (d - target) / v));  // the bound over the step
      r.certified = std::min(r.certified, target);
      if (v == 0 || t + (d - target) / v >= T) break;
      const double h = (d - target) / v;
      if (h < o_.min_step || report_.queries + report_.bound_queries >= o_.max_queries) {
        probe(p, t, T, r);  // the advancement stalls where the pair closes in: look ahead for the violation
        return r;
      }
      t += h;
    }
    if (!r.exact) {  // far all along: the exact distance where the bound was smallest
      motion_.positions(best_bound_t, q_);
      model_.kinematics().body_frames(q_, frames_);
      r.min_distance = model_.distance(p, frames_), r.time = best_bound_t;
      ++report_.queries;
    }
    return r;
  }

 private:
  /// A certified lower bound of the pair's distance at t: the bounding spheres' when far, else FCL's minus its
  /// tolerance; FCL values update r's smallest distance.
  double distance(const Pair& p, double t, double& best_bound, double& best_bound_t, PairResult& r) {
    if ((++report_.bound_queries & 1023) == 0) util::interruption_point();
    motion_.positions(t, q_);
    model_.kinematics().body_frames(q_, frames_);
    const double lb = model_.distance(p, frames_, true);
    if (lb > o_.clearance + o_.far) {
      if (lb < best_bound) best_bound = lb, best_bound_t = t;
      return lb;
    }
    ++report_.queries;
    const double d = model_.distance(p, frames_);
    if (d < r.min_distance) r.min_distance = d, r.time = t, r.exact = true;
    return d - geometry::kDistanceTolerance;
  }

  /// Evaluates instants t + 1 µs·2^k up to the end: the first closer than the clearance is the violation (r updated);
  /// without one the pair stays Unproven at t.
  void probe(const Pair& p, double t, double T, PairResult& r) {
    r.status = ClearanceStatus::Unproven, r.time = t;
    for (double dt = 1e-6; t + dt <= T + dt / 2; dt *= 2) {
      const double at = std::min(t + dt, T);
      motion_.positions(at, q_);
      model_.kinematics().body_frames(q_, frames_);
      ++report_.queries;
      const double d = model_.distance(p, frames_);
      if (d - geometry::kDistanceTolerance < o_.clearance) {
        r.status = d <= 0 ? ClearanceStatus::Colliding : ClearanceStatus::TooClose;
        r.min_distance = d, r.time = at, r.exact = true;
        return;
      }
    }
  }

  const CollisionModel& model_;
  const Motion& motion_;
  const ClearanceOptions& o_;
  ClearanceReport& report_;
  std::vector<robot::Frame> frames_;
  robot::JointVector q_;
};

/// Which of two pair outcomes the report shows: a violation before none, then the earlier one; else unproven
/// before free; among equals the smaller distance.
bool worse(const PairResult& x, const PairResult& y) {
  const auto rank = [](ClearanceStatus s) {
    return s == ClearanceStatus::Colliding  ? 0
           : s == ClearanceStatus::TooClose ? 1
           : s == ClearanceStatus::Unproven ? 2
                                            : 3;
  };
  if (rank(x.status) != rank(y.status)) return rank(x.status) < rank(y.status);
  if (x.status == ClearanceStatus::Colliding || x.status == ClearanceStatus::TooClose) return x.time < y.time;
  return x.min_distance < y.min_distance;
}
}  // namespace

ClearanceReport certify_clearance(const CollisionModel& model, const trajectory::Trajectory& traj,
                                  const ClearanceOptions& options) {
  ClearanceReport report;
  report.clearance = options.clearance;
  report.pairs = model.pairs().size();
  const Motion motion(traj);
  Advancer advancer(model, motion, options, report);
  PairResult worst;
  worst.min_distance = std::numeric_limits<double>::infinity();
  double certified = std::numeric_limits<double>::infinity();
  const Pair* where = nullptr;
  for (const Pair& p : model.pairs()) {
    const PairResult r = advancer.run(p);
    certified = std::min(certified, r.certified);
    if (!where || worse(r, worst)) worst = r, where = &p;
  }
  report.status = worst.status;
  if (!where) return report;
  const auto names = model.names(*where);
  report.a = names[0], report.b = names[1];
  report.min_distance = worst.min_distance, report.time = worst.time;
  if (report.free()) report.certified = certified;
  return report;
}

}  // namespace armtraj::cell
